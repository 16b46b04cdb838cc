# Runs the fml_io consumer built by the find_package test twice, in separate
# processes: `learn DEMOS MODEL` then `load DEMOS MODEL`. BINARY is the
# consumer's build folder, DEMOS a LASA .mat file (skipped when it is absent).
if(NOT EXISTS "${DEMOS}")
  message(STATUS "real data not found (${DEMOS}): skipped")
  return()
endif()
set(model "${BINARY}/model")
file(REMOVE_RECURSE "${model}")
foreach(step IN ITEMS learn load)
  execute_process(COMMAND "${BINARY}/consumer_fml_io" ${step} "${DEMOS}" "${model}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${step}: ${out}")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "consumer_fml_io ${step} failed (${code}):\n${out}\n${err}")
  endif()
endforeach()
