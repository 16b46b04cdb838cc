# Runs a tiny benchmark and plot.py on it; without matplotlib it prints the
# line the test's SKIP_REGULAR_EXPRESSION matches.
execute_process(COMMAND "${PYTHON}" -c "import matplotlib" RESULT_VARIABLE has_mpl OUTPUT_QUIET ERROR_QUIET)
if(NOT has_mpl EQUAL 0)
  message(FATAL_ERROR "matplotlib is not installed: skipped")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${EIKON}" bench --scenario empty,random --dims 2 --sizes 32,48 --solvers fmm,fsm
  --threads 1,2 --reps 1 --out "${OUT}/rows.jsonl" RESULT_VARIABLE code ERROR_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "eikon bench failed (${code})")
endif()
execute_process(COMMAND "${PYTHON}" "${PLOT}" "${OUT}/rows.jsonl" --out "${OUT}" RESULT_VARIABLE code
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "plot.py failed (${code}):\n${out}\n${err}")
endif()
foreach(f time_empty_2d.png time_random_2d.png speedup_random_2d.png error_vs_time.png summary.md)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "plot.py did not write ${f}")
  endif()
endforeach()
file(READ "${OUT}/summary.md" summary)
if(NOT summary MATCHES "\\| empty \\| 2 \\| 48x48 \\| fmm \\|[^\n]*\\| 2304 \\|")
  message(FATAL_ERROR "summary.md lacks fmm's iterations (2304 heap pops on 48x48):\n${summary}")
endif()

# Rows written before `iterations` was the report's one JSON name (as in
# results/full.jsonl) call it `sweeps`: they still load, under the new name.
set(old "${OUT}/old")
file(REMOVE_RECURSE "${old}")
file(MAKE_DIRECTORY "${old}")
file(WRITE "${old}/old.jsonl" "{\"accepted\":256,\"cells\":256,\"dims\":2,\"grid\":[16,16],\"max_err\":0.5,\"scenario\":\"empty\",\"seconds\":0.001,\"solver\":\"fsm\",\"status\":\"converged\",\"sweeps\":7,\"threads\":1}\n")
execute_process(COMMAND "${PYTHON}" "${PLOT}" "${old}/old.jsonl" --out "${old}" RESULT_VARIABLE code
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "plot.py failed on a row with the old key 'sweeps' (${code}):\n${out}\n${err}")
endif()
file(READ "${old}/summary.md" summary)
if(NOT summary MATCHES "\\| fsm \\|[^\n]*\\| 7 \\|")
  message(FATAL_ERROR "plot.py did not read 'sweeps' as the iterations:\n${summary}")
endif()

# Riemannian rows: aniso_error.png, the error against the anisotropy ratio.
set(aniso "${OUT}/aniso")
file(REMOVE_RECURSE "${aniso}")
file(MAKE_DIRECTORY "${aniso}")
execute_process(COMMAND "${EIKON}" bench --scenario aniso-const:1,aniso-const:10,aniso-spiral --dims 2 --sizes 32
  --solvers fmm,fim,ufmm --threads 1 --reps 1 --out "${aniso}/rows.jsonl" RESULT_VARIABLE code ERROR_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "eikon bench of the Riemannian scenarios failed (${code})")
endif()
execute_process(COMMAND "${PYTHON}" "${PLOT}" "${aniso}/rows.jsonl" --out "${aniso}" RESULT_VARIABLE code
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS "${aniso}/aniso_error.png")
  message(FATAL_ERROR "plot.py did not write aniso_error.png (${code}):\n${out}\n${err}")
endif()
file(READ "${aniso}/summary.md" summary)
if(summary MATCHES "\\| ufmm \\|" OR NOT summary MATCHES "\\| aniso-const:10 \\| 2 \\| 32x32 \\| fim \\|")
  message(FATAL_ERROR "the Riemannian rows are not fmm's and fim's alone:\n${summary}")
endif()
