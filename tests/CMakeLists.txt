find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(eikon_tests
  main.cpp
  engine/test_grid_geometry.cpp
  engine/test_dense_grid.cpp
  solvers/test_local_update.cpp
  solvers/test_param_set.cpp
  solvers/test_registry.cpp
  solvers/test_fmm.cpp
  solvers/test_solver_harness.cpp
  solvers/test_solver_params.cpp
  fml/test_experience.cpp
  fml/test_fml_model.cpp
  fml/test_metrics.cpp
  engine/test_distance_transform.cpp
  apps/test_cli_support.cpp
  apps/test_figure.cpp
  benchmarks/test_scenarios.cpp)
target_link_libraries(eikon_tests PRIVATE eikon::solvers eikon::fml eikon::benchmarks eikon_cli Catch2::Catch2)
eikon_target_options(eikon_tests)
catch_discover_tests(eikon_tests TEST_PREFIX "unit: ")

# --- The command line, end to end ------------------------------------------
set(_cli_script ${CMAKE_CURRENT_SOURCE_DIR}/apps/run_cli.cmake)
set(_cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
file(MAKE_DIRECTORY ${_cli_out})
function(eikon_cli_test name)
  cmake_parse_arguments(T "" "EXPECT_CODE;STDERR_REGEX;STDOUT_REGEX;ABSENT_FILE;PRESENT_FILE;MAX_ERR_BELOW"
    "ARGS;JSON_KEYS" ${ARGN})
  # Lists travel to the script '|'-separated: ctest would split them on ';'.
  string(REPLACE ";" "|" _args "${T_ARGS}")
  string(REPLACE ";" "|" _keys "${T_JSON_KEYS}")
  add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND}
    -DEIKON=$<TARGET_FILE:eikon> "-DARGS=${_args}" "-DEXPECT_CODE=${T_EXPECT_CODE}"
    "-DSTDERR_REGEX=${T_STDERR_REGEX}" "-DSTDOUT_REGEX=${T_STDOUT_REGEX}" "-DJSON_KEYS=${_keys}"
    "-DABSENT_FILE=${T_ABSENT_FILE}" "-DPRESENT_FILE=${T_PRESENT_FILE}" "-DMAX_ERR_BELOW=${T_MAX_ERR_BELOW}"
    -P ${_cli_script})
endfunction()

eikon_cli_test("solvers --json lists name, traits and parameters"
  ARGS solvers --json JSON_KEYS name parallel exact order early_stop params)
eikon_cli_test("solvers prints a table" ARGS solvers STDOUT_REGEX "fmm +no +yes +2")
eikon_cli_test("solve 1001x1001 is within the first-order bound"
  ARGS solve --solver fmm --grid 1001x1001 --source 500,500 --json
  JSON_KEYS solver dims grid cells threads order status accepted seconds peak_bytes max_err mean_err
  MAX_ERR_BELOW 2.2)
eikon_cli_test("solve in 3-D 64^3 converges"
  ARGS solve --grid 64x64x64 --source 32,32,32 --json STDOUT_REGEX "\"status\":\"converged\"")
eikon_cli_test("solve in 4-D 24^4 converges with anisotropic spacing"
  ARGS solve --grid 24x24x24x24 --spacing 1,1,0.5,2 --source 3,4,5,6 --json
  STDOUT_REGEX "\"dims\":4.*\"status\":\"converged\"")
eikon_cli_test("solve second order on a checkerboard writes .npy and .png"
  ARGS solve --grid 64x48 --order 2 --speed checker:8:1:10 --source 5,5 --out ${_cli_out}/t.npy
       --png ${_cli_out}/t.png
  STDOUT_REGEX "status +converged" PRESENT_FILE ${_cli_out}/t.png)
eikon_cli_test("solve stops at a target"
  ARGS solve --grid 200x200 --source 10,10 --stop-at 20,20 --json
  STDOUT_REGEX "\"status\":\"stopped_early\".*\"stop_reason\":\"target_reached\"")
eikon_cli_test("bench smoke: one row with every field"
  ARGS bench --scenario checker --dims 2 --sizes 32 --solvers fmm --threads 1 --reps 1
  JSON_KEYS scenario solver dims grid cells threads seconds seconds_min seconds_max sweeps max_err mean_err
            peak_bytes cpu cores compiler revision)
# plot.py needs Debian's python3-matplotlib (scripts/install-deps --bench), which
# belongs to the system interpreter; the test is skipped without it.
find_program(EIKON_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EIKON_SYSTEM_PYTHON)
  find_program(EIKON_SYSTEM_PYTHON python3)
endif()
if(EIKON_SYSTEM_PYTHON)
  add_test(NAME "bench: plot.py turns rows into figures" COMMAND ${CMAKE_COMMAND}
    -DEIKON=$<TARGET_FILE:eikon> -DPYTHON=${EIKON_SYSTEM_PYTHON} -DPLOT=${PROJECT_SOURCE_DIR}/benchmarks/plot.py
    -DOUT=${_cli_out}/plots -P ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/run_plot.cmake)
  set_tests_properties("bench: plot.py turns rows into figures" PROPERTIES
    SKIP_REGULAR_EXPRESSION "matplotlib is not installed: skipped")
endif()
eikon_cli_test("demo writes its picture"
  ARGS demo --out ${_cli_out}/demo PRESENT_FILE ${_cli_out}/demo/arrival.png STDOUT_REGEX "status +converged")

# Every bad input: one line on stderr, exit code 2, no output file. Each test
# has its own output path: ctest runs them in parallel.
macro(eikon_cli_error name regex)
  string(MAKE_C_IDENTIFIER "${name}" _id)
  set(_bad ${_cli_out}/bad-${_id}.npy)
  eikon_cli_test("error: ${name}" ARGS ${ARGN} --out ${_bad}
    EXPECT_CODE 2 STDERR_REGEX "^eikon: error: .*${regex}" ABSENT_FILE ${_bad})
endmacro()
eikon_cli_error("unknown solver" "unknown solver 'nope'; known solvers: fmm" solve --solver nope --grid 10x10 --source 1,1)
eikon_cli_error("source outside the grid" "source .10, 1. is outside the 10x10 grid" solve --grid 10x10 --source 10,1)
eikon_cli_error("source with the wrong dimension" "has 3 coordinates; the grid has 2" solve --grid 10x10 --source 1,1,1)
eikon_cli_error("negative speed" "speed at cell .0, 0. is negative" solve --grid 10x10 --source 1,1 --speed uniform:-1)
eikon_cli_error("NaN speed" "speed at cell .0, 0. is NaN" solve --grid 10x10 --source 1,1 --speed uniform:nan)
eikon_cli_error("non-finite checker speed" "checker speeds must be finite" solve --grid 10x10 --source 1,1 --speed checker:2:nan:1)
eikon_cli_error("bench with an unknown scenario" "unknown scenario 'nope'" bench --scenario nope --sizes 32)
eikon_cli_error("speed file of the wrong shape" "has shape 64x48 but the grid is 10x10"
  solve --grid 10x10 --source 1,1 --speed ${_cli_out}/t.npy)
eikon_cli_error("missing speed file" "cannot open" solve --grid 10x10 --source 1,1 --speed ${_cli_out}/none.npy)
eikon_cli_error("bad grid" "2 to 4 extents" solve --grid 10 --source 1)
eikon_cli_error("bad number" "'1x' is not an integer" solve --grid 10x10 --source 1x,1)
eikon_cli_error("grid too large for memory" "needs .* but only .* of memory is available"
  solve --grid 3000000x3000000 --source 1,1)
eikon_cli_error("order the solver lacks" "offers order 1 to 2, not 3" solve --grid 10x10 --source 1,1 --order 3)
eikon_cli_error("unknown solver parameter" "has no parameter 'buckets'" solve --grid 10x10 --source 1,1 --param buckets=3)
eikon_cli_error("unknown flag" "--bogus" solve --grid 10x10 --bogus)
set_tests_properties("cli: solve second order on a checkerboard writes .npy and .png" PROPERTIES
  FIXTURES_SETUP checker_npy)
set_tests_properties("cli: error: speed file of the wrong shape" PROPERTIES FIXTURES_REQUIRED checker_npy)
eikon_cli_error("picture beyond PNG limits" "beyond PNG's limits" solve --grid 1000001x2 --source 0,0 --png ${_cli_out}/big.png)
# An error after the solve, once the .npy is written, must not leave it behind.
eikon_cli_test("error: a failing picture leaves no .npy either"
  ARGS solve --grid 20x20 --source 1,1 --out ${_cli_out}/staged.npy --png ${_cli_out}/no/such/dir/t.png
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: cannot write .*t.png" ABSENT_FILE ${_cli_out}/staged.npy)
eikon_cli_error("bad time budget" "time budget must be a positive number of seconds" solve --grid 10x10 --source 1,1 --time-budget -1)
eikon_cli_error("order contradicting a parameter" "--order 1 contradicts --param order=2"
  solve --grid 10x10 --source 1,1 --order 1 --param order=2)
eikon_cli_error("stop condition for a sweeping solver" "solver 'fsm' does not support stop conditions"
  solve --solver fsm --grid 10x10 --source 1,1 --stop-at 5,5)

# --- Consuming eikon as a package ------------------------------------------
if(EIKON_INSTALL)
  set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/package)
  add_test(NAME "package: install" COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_pkg}/prefix)
  add_test(NAME "package: find_package(eikon) in a consumer project" COMMAND ${CMAKE_COMMAND}
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer -DBINARY=${_pkg}/consumer -DPREFIX=${_pkg}/prefix
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)
  set_tests_properties("package: install" PROPERTIES FIXTURES_SETUP eikon_installed LABELS package)
  set_tests_properties("package: find_package(eikon) in a consumer project" PROPERTIES
    FIXTURES_REQUIRED eikon_installed LABELS package)
endif()
add_test(NAME "package: add_subdirectory(eikon) in a consumer project" COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/subdir -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/package/subdir
  -DEIKON_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)
set_tests_properties("package: add_subdirectory(eikon) in a consumer project" PROPERTIES LABELS package)
