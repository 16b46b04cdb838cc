# The benchmark scenarios, the runner that times solvers on them, and the one
# JSON form of a SolveReport: library logic shared by `eikon bench`, `eikon
# solve --json` and the benchmark programs (OMPL's tools::Benchmark is a
# library too). The synthetic speed fields the scenarios use are the engine's.
find_package(nlohmann_json 3 REQUIRED)

eikon_add_library(scenarios
  SOURCES src/scenario.cpp src/runner.cpp src/report_json.cpp
  PUBLIC_LINK eikon::solvers nlohmann_json::nlohmann_json)
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE _eikon_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _eikon_revision)
  set(_eikon_revision "unknown")
endif()
set_source_files_properties(src/runner.cpp PROPERTIES COMPILE_DEFINITIONS "EIKON_GIT_REVISION=\"${_eikon_revision}\"")
