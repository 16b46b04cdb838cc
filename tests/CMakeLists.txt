find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2 and the solver interface parse in about as long as a test file's own
# code: the test executables share them as one precompiled header (CI time).
# main.cpp defines CATCH_CONFIG_MAIN before it includes Catch2, so it cannot
# use the header; it only holds Catch2's runner, compiled without optimisation.
function(eikon_test_headers target)
  target_precompile_headers(${target} PRIVATE
    <catch2/catch.hpp> <algorithm> <cmath> <filesystem> <random> <string> <vector>
    "${PROJECT_SOURCE_DIR}/engine/include/eikon/error.hpp"
    "${PROJECT_SOURCE_DIR}/engine/include/eikon/engine/tiled_grid.hpp"
    "${PROJECT_SOURCE_DIR}/solvers/include/eikon/solvers/registry.hpp"
    "${PROJECT_SOURCE_DIR}/solvers/include/eikon/solvers/solve.hpp")
endfunction()
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -O0)

add_executable(eikon_tests
  main.cpp
  engine/test_grid_geometry.cpp
  engine/test_dense_grid.cpp
  engine/test_median.cpp
  engine/test_stopwatch.cpp
  engine/test_memory.cpp
  engine/test_grid_convert.cpp
  engine/test_with_dims.cpp
  engine/test_field_error.cpp
  solvers/test_local_update.cpp
  solvers/test_param_set.cpp
  solvers/test_registry.cpp
  solvers/test_observer.cpp
  solvers/test_fmm.cpp
  solvers/test_solver_harness.cpp
  solvers/test_periodic.cpp
  solvers/test_extension.cpp
  solvers/test_solver_params.cpp
  solvers/test_metric_stencil.cpp
  solvers/test_metric_decomposition_4d.cpp
  solvers/test_metric_solvers.cpp
  solvers/test_auto_solver.cpp
  $<$<BOOL:${EIKON_FLOAT_FIELDS}>:solvers/test_float_fields.cpp>
  fml/test_experience.cpp
  fml/test_fml_model.cpp
  fml/test_fml_periodic.cpp
  fml/test_metrics.cpp
  fml/test_fm2_speed.cpp
  fml/test_lasa.cpp
  fml/test_ds_opt.cpp
  fml/test_fml_anisotropic.cpp
  fml/test_parameter_search.cpp
  fml_io/test_demonstrations_io.cpp
  fml_io/test_npy_io.cpp
  fml_io/test_model_io.cpp
  fml/test_rasterise_obstacles.cpp
  apps/test_planar_arm.cpp
  engine/test_distance_transform.cpp
  engine/test_tiled_grid.cpp
  solvers/test_tiled_solvers.cpp
  solvers/test_sweeping.cpp
  solvers/test_split_ufmm.cpp
  solvers/test_races.cpp
  apps/test_cli_support.cpp
  apps/test_metric_cli.cpp
  apps/test_figure.cpp
  scenarios/test_scenarios.cpp)
target_link_libraries(eikon_tests PRIVATE eikon::solvers eikon::fml eikon::fml_io eikon::scenarios eikon_cli Catch2::Catch2)
eikon_target_options(eikon_tests)
eikon_test_headers(eikon_tests)
# Under the sanitizers the resolution studies ([study]: the same solver code
# as the other tests, at up to 1024² and 25⁴, a quarter of the instrumented
# run) are left to the plain run; [.] keeps the hidden cases out, as the default does.
if(EIKON_SANITIZE)
  catch_discover_tests(eikon_tests TEST_SPEC "~[study]~[.]" TEST_PREFIX "unit: ")
else()
  catch_discover_tests(eikon_tests TEST_PREFIX "unit: ")
endif()

# --- Race checking: scripts/test --tsan ----------------------------------------
# Under ThreadSanitizer only the tests of parallel code, in an executable of
# their own, so that the race build compiles these files, eikon::solvers and
# eikon::fml (the parameter search), not the whole suite (the command line,
# the benchmarks). OpenMP must be
# LLVM's libomp, with its Archer tool loaded through OMP_TOOL_LIBRARIES: TSan
# sees libomp's barriers, locks and reductions only through Archer. Threads=0
# in a test means OMP_NUM_THREADS, here 4: more threads than CI has cores.
if(EIKON_SANITIZE MATCHES "thread")
  add_executable(eikon_race_tests
    main.cpp
    solvers/test_races.cpp
    solvers/test_registry.cpp
    solvers/test_observer.cpp
    solvers/test_sweeping.cpp
    solvers/test_split_ufmm.cpp
    solvers/test_solver_harness.cpp
    $<$<BOOL:${EIKON_FLOAT_FIELDS}>:solvers/test_float_fields.cpp>
    solvers/test_periodic.cpp
    solvers/test_extension.cpp
    solvers/test_tiled_solvers.cpp
    solvers/test_metric_solvers.cpp
    engine/test_tiled_grid.cpp
    engine/test_distance_transform.cpp
    fml/test_parameter_search.cpp)  # the search's folds run in parallel
  target_link_libraries(eikon_race_tests PRIVATE eikon::solvers eikon::fml Catch2::Catch2)
  eikon_target_options(eikon_race_tests)
  eikon_test_headers(eikon_race_tests)

  get_filename_component(_omp_dir "${OpenMP_omp_LIBRARY}" DIRECTORY)
  find_library(EIKON_ARCHER_LIBRARY archer HINTS "${_omp_dir}" /usr/lib/llvm-14/lib NO_DEFAULT_PATH)
  if(NOT OpenMP_omp_LIBRARY OR NOT EIKON_ARCHER_LIBRARY)
    message(FATAL_ERROR "EIKON_SANITIZE=thread needs LLVM's libomp and its Archer tool (libarcher.so, Debian's "
      "libomp-14-dev) and clang: TSan does not understand GCC's libgomp. OpenMP library: '${OpenMP_CXX_LIB_NAMES}'")
  endif()
  # Sanitizer options separated by ':' (no spaces: the list travels through
  # catch_discover_tests). Every run of the executable, the test listing
  # included, goes through `cmake -E env` with them.
  set(_race_env
    "OMP_TOOL_LIBRARIES=${EIKON_ARCHER_LIBRARY}"
    "OMP_NUM_THREADS=4"
    "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:history_size=4")
  set_target_properties(eikon_race_tests PROPERTIES CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;${_race_env}")
  # Left out: the cases only serial solvers run (second order, stop conditions:
  # no parallel solver has either; the metric tests of fmm alone), half the
  # instrumented run time.
  catch_discover_tests(eikon_race_tests TEST_SPEC "~[order]~[stop]~[serial]~[.]" TEST_PREFIX "race: " PROPERTIES LABELS race)
  # Archer greets only when it attaches: without it the run above would be
  # full of false reports, so its absence is a failure of its own.
  add_test(NAME "race: Archer supplies OpenMP's synchronisation to ThreadSanitizer" COMMAND eikon_race_tests "[.archer]")
  set_tests_properties("race: Archer supplies OpenMP's synchronisation to ThreadSanitizer" PROPERTIES
    LABELS race ENVIRONMENT "${_race_env};ARCHER_OPTIONS=verbose=1"
    PASS_REGULAR_EXPRESSION "Archer detected OpenMP application with TSan")
endif()

# The real LASA handwriting data is never in the repository (its licence
# forbids redistribution): the test reads it from beside the checkout, or from
# -DEIKON_LASA_DIR, and is skipped with a message when it is absent.
set(EIKON_LASA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/lasa" CACHE PATH "Folder of the LASA handwriting .mat files")
add_test(NAME "lasa: every reproduction reaches the goal on all 30 shapes (and SEDS, KUKA 3-D)" COMMAND eikon_tests "[.lasa]")
set_tests_properties("lasa: every reproduction reaches the goal on all 30 shapes (and SEDS, KUKA 3-D)" PROPERTIES
  ENVIRONMENT "EIKON_LASA_DIR=${EIKON_LASA_DIR}" SKIP_REGULAR_EXPRESSION "LASA data not found")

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
eikon_cli_test("solve on a tiled grid reports its tiles and stays within the first-order bound"
  ARGS solve --tiled --grid 301x257 --source 150,100 --json
  JSON_KEYS allocated_tiles total_tiles peak_bytes grid_bytes MAX_ERR_BELOW 1.9)
eikon_cli_test("solve on a tiled 4-D grid with lsm"
  ARGS solve --tiled --solver lsm --threads 2 --grid 20x18x22x17 --source 3,4,5,6 --json
  STDOUT_REGEX "\"dims\":4.*\"status\":\"converged\"")
# Riemannian metrics (--metric). On 256², ratio 10 at 30°, the largest exact
# distance from the centre is 1744.1 (a corner): 3 % of it is 52.3.
eikon_cli_test("solve with a constant metric is within 3 % of the exact metric distance"
  ARGS solve --grid 256x256 --source 128,128 --metric const:10:30 --json
  JSON_KEYS metric max_err mean_err status MAX_ERR_BELOW 52.3 STDOUT_REGEX "\"status\":\"converged\"")
eikon_cli_test("solve with a constant metric in 3-D on a tiled grid"
  ARGS solve --tiled --solver fim --threads 2 --grid 32x32x32 --source 16,16,16 --metric const:10:1,2,3 --json
  STDOUT_REGEX "\"max_err\":.*\"metric\":\"const:10:1,2,3\".*\"speed_allocated_tiles\":0,.*\"status\":\"converged\"")
eikon_cli_test("solve with the spiral metric prints it"
  ARGS solve --grid 64x64 --source 32,16 --metric spiral:10 STDOUT_REGEX "metric +spiral:10\n.*status +converged")
eikon_cli_test("solvers --json shows which solve a Riemannian metric"
  ARGS solvers --json JSON_KEYS metric
  STDOUT_REGEX "\"metric\": \\[\n +\"isotropic\",\n +\"riemannian\"\n +\\],\n +\"metric_scheme\": \"adaptive-stencils\",\n +\"name\": \"fmm\"")
eikon_cli_test("solve --solver auto names the solver it chose and why: a queue for a rough speed"
  ARGS solve --grid 300x300 --source 150,150 --speed random:1:10:1 --solver auto --json
  STDOUT_REGEX "\"choice\":\"rough speed \\(roughness 0\\.[0-9]+\\)[^\"]*ufmm[^\"]*\".*\"solved_by\":\"ufmm\",.*\"solver\":\"auto\"")
eikon_cli_test("solve --solver auto: lsm for a smooth speed"
  ARGS solve --grid 300x300 --source 150,150 --speed sine --solver auto --json
  STDOUT_REGEX "\"choice\":\"smooth speed[^\"]*lsm[^\"]*\".*\"solved_by\":\"lsm\"")
eikon_cli_test("solve --solver auto --param exact=1 never takes an untidy queue"
  ARGS solve --grid 300x300 --source 150,150 --speed random:1:10:1 --solver auto --param exact=1 --json
  STDOUT_REGEX "\"solved_by\":\"fmm\"")
eikon_cli_test("solve --solver auto: a stop target goes to a marching solver"
  ARGS solve --grid 300x300 --source 150,150 --speed sine --stop-at 10,10 --solver auto --json
  STDOUT_REGEX "\"choice\":\"a stop condition[^\"]*\".*\"solved_by\":\"ufmm\",.*\"status\":\"stopped_early\"")
eikon_cli_test("solve --solver auto prints its choice"
  ARGS solve --grid 64x64 --source 3,3 --solver auto
  STDOUT_REGEX "chose +smooth speed \\(roughness 0\\): lsm, locking sweeps")
eikon_cli_test("error: auto's exact parameter is 0 or 1"
  ARGS solve --grid 9x9 --source 4,4 --solver auto --param exact=2 EXPECT_CODE 2 STDERR_REGEX "exact")
eikon_cli_test("solvers table shows the metric column" ARGS solvers
  STDOUT_REGEX "ufmm +no +no +1 +yes +isotropic .*lsm +yes +yes +1 +no +isotropic,riemannian\\(<=2-D\\) .*fim +yes +yes +1 +no +isotropic,riemannian ")
eikon_cli_test("bench aniso-const rows: time, exact error, ratio and angle"
  ARGS bench --scenario aniso-const:20:45 --dims 2 --sizes 64 --solvers fim --threads 1 --reps 1
  JSON_KEYS scenario solver seconds max_err mean_err ratio angle_deg reference MAX_ERR_BELOW 30)
eikon_cli_test("bench aniso-spiral runs every metric-capable solver of those named"
  ARGS bench --scenario aniso-spiral --dims 2 --sizes 64 --solvers all --threads 1 --reps 1
  STDOUT_REGEX "^{[^\n]*\"reference\":\"fmm\"[^\n]*\"scenario\":\"aniso-spiral\"[^\n]*\"solver\":\"fmm\"[^\n]*}\n{[^\n]*\"solver\":\"fmm-binary\"[^\n]*}\n{[^\n]*\"solver\":\"fsm\"[^\n]*}\n{[^\n]*\"solver\":\"lsm\"[^\n]*}\n{[^\n]*\"solver\":\"fim\"[^\n]*}\n{[^\n]*\"solved_by\":\"fmm\"[^\n]*\"solver\":\"auto\"[^\n]*}\n$")
# Periodic axes (--periodic): the error is against the nearest image's distance.
eikon_cli_test("solve on a torus is within the first-order bound of the nearest image's distance"
  ARGS solve --grid 300x240 --periodic all --source 2,235 --json
  JSON_KEYS periodic max_err mean_err STDOUT_REGEX "\"periodic\":\\[true,true\\].*\"status\":\"converged\"" MAX_ERR_BELOW 2.2)
eikon_cli_test("solve with one periodic axis, tiled, lsm on 2 threads"
  ARGS solve --tiled --solver lsm --threads 2 --grid 40x30x20 --periodic 1 --source 20,0,10 --json
  STDOUT_REGEX "\"periodic\":\\[false,true,false\\].*\"status\":\"converged\"" MAX_ERR_BELOW 2.2)
add_test(NAME "cli: metric files for the error tests" COMMAND eikon_tests "[.metric-files]")
set_tests_properties("cli: metric files for the error tests" PROPERTIES
  ENVIRONMENT "EIKON_METRIC_FILES=${_cli_out}/metric" FIXTURES_SETUP metric_npy)
eikon_cli_test("solve reads a metric file"
  ARGS solve --grid 32x32 --source 16,16 --metric ${_cli_out}/metric/const.npy --out ${_cli_out}/metric/t.npy
  STDOUT_REGEX "metric +.*const.npy\n.*status +converged" PRESENT_FILE ${_cli_out}/metric/t.npy)
set_tests_properties("cli: solve reads a metric file" PROPERTIES FIXTURES_REQUIRED metric_npy)
eikon_cli_test("solve stops at a target"
  ARGS solve --grid 200x200 --source 10,10 --stop-at 20,20 --json
  STDOUT_REGEX "\"status\":\"stopped_early\".*\"stop_reason\":\"target_reached\"")
eikon_cli_test("bench smoke: one row with every field"
  ARGS bench --scenario checker --dims 2 --sizes 32 --solvers fmm --threads 1 --reps 1
  JSON_KEYS scenario solver dims grid cells threads seconds seconds_min seconds_max iterations max_err mean_err
            peak_bytes params cpu cores compiler revision)
eikon_cli_test("bench --param reaches the solver and the row"
  ARGS bench --scenario empty --dims 3 --sizes 24 --solvers lsm --threads 1 --reps 1 --param block=4
  STDOUT_REGEX "\"params\":{\"block\":\"4\"}")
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
eikon_cli_test("demo learns from generated demonstrations and every reproduction reaches the goal"
  ARGS demo --out ${_cli_out}/demo PRESENT_FILE ${_cli_out}/demo/fml_obstacle.png
  STDOUT_REGEX "reached the goal 10 of 10 reproductions")
eikon_cli_test("solver demo writes its picture"
  ARGS demo --solver-demo --out ${_cli_out}/solver-demo PRESENT_FILE ${_cli_out}/solver-demo/arrival.png
  STDOUT_REGEX "status +converged")

# --- Fast Marching Learning and FM2 ------------------------------------------
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
eikon_cli_test("learn 2-D from CSV writes the model and its figure"
  ARGS learn --demos ${_data}/demos_2d.csv --grid 120x100 --aoi 10 --out ${_cli_out}/model2 --json
  JSON_KEYS seconds cells goal tube_cells status PRESENT_FILE ${_cli_out}/model2/figure.png)
eikon_cli_test("reproduce from a starts file, time-parametrised, reaches the goal from every start"
  ARGS reproduce --model ${_cli_out}/model2 --starts ${_data}/starts_2d.csv --dt 0.05 --out ${_cli_out}/model2/paths.csv
       --json
  STDOUT_REGEX "\"reached\":3" PRESENT_FILE ${_cli_out}/model2/paths.csv)
eikon_cli_test("reproduce with an added obstacle still reaches the goal"
  ARGS reproduce --model ${_cli_out}/model2 --from 20,20 --ball 10,12:3 --json STDOUT_REGEX "\"reached\":1,")
eikon_cli_test("learn with a PNG obstacle map"
  ARGS learn --demos ${_data}/demos_2d.csv --grid 120x100 --aoi 10 --obstacles ${_data}/map_wall.png --first-wave exact
       --out ${_cli_out}/model2o --json
  STDOUT_REGEX "\"status\":\"converged\"")
eikon_cli_test("learn 4-D from CSV" ARGS learn --demos ${_data}/demos_4d.csv --grid 16x16x16x16 --aoi 3 --metric isotropic --solver lsm
  --threads 2 --out ${_cli_out}/model4 --json STDOUT_REGEX "\"dims\":4")
eikon_cli_test("reproduce in 4-D reaches the goal"
  ARGS reproduce --model ${_cli_out}/model4 --from 1,-0.5,0.4,0.5 --json STDOUT_REGEX "\"reached\":1,")
eikon_cli_test("learn --tiled in 4-D stores F in the tube's tiles and writes the fields as tiles"
  ARGS learn --tiled --demos ${_data}/demos_4d.csv --grid 24x24x24x24 --aoi 3 --out ${_cli_out}/model4t --json
  JSON_KEYS f_allocated_tiles t_allocated_tiles total_tiles PRESENT_FILE ${_cli_out}/model4t/T.tiles.npy)
eikon_cli_test("reproduce from a tiled 4-D model reaches the goal"
  ARGS reproduce --model ${_cli_out}/model4t --from 1,-0.5,0.4,0.5 --json STDOUT_REGEX "\"reached\":1,")
eikon_cli_test("error: --dt on a tiled model" ARGS reproduce --model ${_cli_out}/model4t --from 1,-0.5,0.4,0.5 --dt 0.1
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: --dt needs a learned speed")
set_tests_properties("cli: learn --tiled in 4-D stores F in the tube's tiles and writes the fields as tiles"
  PROPERTIES FIXTURES_SETUP model4t)
set_tests_properties("cli: reproduce from a tiled 4-D model reaches the goal" "cli: error: --dt on a tiled model"
  PROPERTIES FIXTURES_REQUIRED model4t)
set_tests_properties("cli: learn 2-D from CSV writes the model and its figure" PROPERTIES FIXTURES_SETUP model2)
set_tests_properties("cli: learn 4-D from CSV" PROPERTIES FIXTURES_SETUP model4)
set_tests_properties("cli: reproduce from a starts file, time-parametrised, reaches the goal from every start"
  "cli: reproduce with an added obstacle still reaches the goal" PROPERTIES FIXTURES_REQUIRED model2)
set_tests_properties("cli: reproduce in 4-D reaches the goal" PROPERTIES FIXTURES_REQUIRED model4)
eikon_cli_test("arm: 4-D joint-space FML on a tiled grid, every new start reaches the goal without collision"
  ARGS arm --grid 20 --starts 12 --storage tiled --out ${_cli_out}/arm --json
  STDOUT_REGEX "\"collision_free\":12,.*\"reached\":12,.*\"tiled\":true" PRESENT_FILE ${_cli_out}/arm/arm.png)
eikon_cli_test("arm: the default (dense up to 64^4, auto) reaches the goal without collision from every start"
  ARGS arm --grid 20 --starts 12 --json
  STDOUT_REGEX "\"collision_free\":12,.*\"reached\":12,.*\"second_wave_solver\":\"(lsm|pufmm|ufmm|fmm|fim|fsm)\",.*\"solver\":\"auto\".*\"tiled\":false")
eikon_cli_test("arm: the same with per-query early-stopped waves (auto; no full wave)"
  ARGS arm --grid 20 --starts 6 --per-query --json
  STDOUT_REGEX "\"collision_free\":6,.*\"reached\":6,.*\"second_wave_solver\":\"\",.*\"solver\":\"auto\"")
eikon_cli_test("arm: revolute joints wrap; the demonstrations cross +-pi and their starts reach the goal the short way"
  ARGS arm --grid 24 --starts 12 --json
  STDOUT_REGEX "\"collision_free\":12,\"demo_length_ratio_max\":(0\\.[0-9]+|1\\.[0-4][0-9]*),\"demo_starts_reached\":5,.*\"periodic\":true,.*\"reached\":12,")
eikon_cli_test("arm: --joint-limits keeps the joints within limits"
  ARGS arm --grid 20 --starts 6 --joint-limits --json
  STDOUT_REGEX "\"collision_free\":6,.*\"demo_starts_reached\":5,.*\"periodic\":false,.*\"reached\":6,")
eikon_cli_test("arm: tiled storage with pufmm"
  ARGS arm --grid 20 --starts 6 --storage tiled --solver pufmm --json
  STDOUT_REGEX "\"collision_free\":6,.*\"reached\":6,.*\"solver\":\"pufmm\".*\"tiled\":true")
eikon_cli_test("arm: --metric anisotropic learns the direction-aware metric in 4-D (fmm) and every start reaches the goal without collision"
  ARGS arm --grid 20 --starts 8 --metric anisotropic --json
  STDOUT_REGEX "\"collision_free\":8,.*\"demo_starts_reached\":5,.*\"metric\":\"anisotropic\",.*\"reached\":8,.*\"second_wave_solver\":\"fmm\",.*\"solver\":\"auto\"")
eikon_cli_test("error: arm --metric anisotropic with a solver that is not riemannian"
  ARGS arm --grid 20 --metric anisotropic --solver pufmm EXPECT_CODE 2 STDERR_REGEX "'pufmm' solves isotropic problems only")
eikon_cli_test("plan: FM2 through the gap of a wall"
  ARGS plan --map ${_data}/map_wall.png --start 5,5 --goal 60,10 --out ${_cli_out}/plan --json
  STDOUT_REGEX "\"reached\":true" PRESENT_FILE ${_cli_out}/plan/figure.png)
eikon_cli_test("lasa on two shapes: tables, figures, every start reaches the goal"
  ARGS lasa --data ${EIKON_LASA_DIR} --shapes Angle,Multi_Models_1 --out ${_cli_out}/lasa --json
  JSON_KEYS frechet_mean dtw_sum_mean dtw_per_point_mean sea_mean learn_seconds_median reproduce_seconds_median
  PRESENT_FILE ${_cli_out}/lasa/Angle.png)
set_tests_properties("cli: lasa on two shapes: tables, figures, every start reaches the goal" PROPERTIES
  SKIP_REGULAR_EXPRESSION "LASA[ \t\r\n]+data[ \t\r\n]+folder[ \t\r\n]+.*[ \t\r\n]+not[ \t\r\n]+found")

macro(eikon_cli_model_error name regex)
  string(MAKE_C_IDENTIFIER "${name}" _id)
  set(_bad ${_cli_out}/bad-${_id})
  eikon_cli_test("error: ${name}" ARGS ${ARGN} --out ${_bad}
    EXPECT_CODE 2 STDERR_REGEX "^eikon: error: .*${regex}" ABSENT_FILE ${_bad}/model.json)
endmacro()
eikon_cli_model_error("demonstrations file missing" "cannot open /nonexistent/demos.csv"
  learn --demos /nonexistent/demos.csv)
eikon_cli_model_error("malformed demonstrations" "header must be demo,t" learn --demos ${_data}/starts_2d.csv)
eikon_cli_model_error("unknown solver for learn" "unknown solver 'nope'" learn --demos ${_data}/demos_2d.csv
  --grid 60x50 --aoi 5 --solver nope)
eikon_cli_model_error("sat out of range" "--sat is 1.5; it must lie in .1e-06, 1." learn --demos ${_data}/demos_2d.csv --sat 1.5)
eikon_cli_model_error("sat below the supported range" "--sat is 1e-300; it must lie in .1e-06, 1."
  learn --demos ${_data}/demos_2d.csv --sat 1e-300)
eikon_cli_model_error("grid of the wrong dimension" "has 3 axes; the demonstrations are 2-D"
  learn --demos ${_data}/demos_2d.csv --grid 10x10x10)
eikon_cli_model_error("aoi covering the workspace" "covers the whole workspace"
  learn --demos ${_data}/demos_2d.csv --grid 40x30 --aoi 100)
eikon_cli_model_error("obstacle file of an unknown kind" "must be a .png or an .npy"
  learn --demos ${_data}/demos_2d.csv --grid 40x30 --aoi 3 --obstacles ${_data}/demos_2d.csv)
eikon_cli_test("error: reproduce without a model" ARGS reproduce --model /nonexistent/model --from 1,2
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: cannot open /nonexistent/model/model.json")
eikon_cli_test("error: reproduce without a start" ARGS reproduce --model ${_cli_out}/model2
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: give a start with --from")
eikon_cli_test("error: reproduce start of the wrong dimension" ARGS reproduce --model ${_cli_out}/model2 --from 1,2,3
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: --from 1,2,3 has 3 coordinates; the model is 2-D")
set_tests_properties("cli: error: reproduce without a start" "cli: error: reproduce start of the wrong dimension"
  PROPERTIES FIXTURES_REQUIRED model2)
eikon_cli_test("error: lasa without its data folder" ARGS lasa --data /nonexistent/lasa --out ${_cli_out}/bad-lasa
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: LASA data folder /nonexistent/lasa not found"
  ABSENT_FILE ${_cli_out}/bad-lasa/summary.csv)
eikon_cli_test("error: arm storage unknown" ARGS arm --grid 20 --storage sparse
  EXPECT_CODE 2 STDERR_REGEX "--storage: sparse not in")
eikon_cli_test("error: arm grid out of range" ARGS arm --grid 4
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: --grid .cells per joint. is 4; it must lie in .8, 256.")
eikon_cli_model_error("unknown variant" "--variant must be 'paper' or 'authors'"
  learn --demos ${_data}/demos_2d.csv --grid 60x50 --aoi 5 --variant foo)
eikon_cli_model_error("the authors' variant on a tiled grid" "needs a dense grid"
  learn --tiled --demos ${_data}/demos_2d.csv --grid 60x50 --aoi 5 --variant authors --ball 10,10:2)
eikon_cli_model_error("malformed obstacle box" "obstacle box '1,2' needs the form A:B"
  learn --demos ${_data}/demos_2d.csv --grid 60x50 --aoi 5 --box 1,2)
eikon_cli_test("error: plan with the goal in a wall"
  ARGS plan --map ${_data}/map_wall.png --start 5,5 --goal 31,30 --out ${_cli_out}/bad-plan
  EXPECT_CODE 2 STDERR_REGEX "^eikon: error: goal .31, 30. lies in an obstacle" ABSENT_FILE ${_cli_out}/bad-plan/path.csv)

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
eikon_cli_error("bench with a parameter a solver does not declare" "solver 'fmm' has no parameter 'block'"
  bench --scenario empty --sizes 32 --solvers lsm,fmm --param block=8)
eikon_cli_error("bench with a parameter out of range" "block=1 is outside"
  bench --scenario empty --sizes 32 --solvers lsm --param block=1)
eikon_cli_error("speed file of the wrong shape" "has shape 64x48 but the grid is 10x10"
  solve --grid 10x10 --source 1,1 --speed ${_cli_out}/t.npy)
eikon_cli_error("missing speed file" "cannot open" solve --grid 10x10 --source 1,1 --speed ${_cli_out}/none.npy)
eikon_cli_error("bad grid" "2 to 4 extents" solve --grid 10 --source 1)
eikon_cli_error("bad number" "'1x' is not an integer" solve --grid 10x10 --source 1x,1)
eikon_cli_error("grid too large for memory" "needs .* but only .* of memory is available"
  solve --grid 3000000x3000000 --source 1,1)
eikon_cli_error("metric ratio below 1" "--metric 'const:0.5:30' ratio is 0.5; it must lie in .1, 10000."
  solve --grid 10x10 --source 1,1 --metric const:0.5:30)
eikon_cli_error("metric without its angle" "--metric 'const:10' must be of the form const:RATIO:ANGLE_DEG"
  solve --grid 10x10 --source 1,1 --metric const:10)
eikon_cli_error("metric spiral ratio not a number" "--metric 'spiral:x' ratio: 'x' is not a number"
  solve --grid 10x10 --source 1,1 --metric spiral:x)
eikon_cli_error("metric angle not finite" "--metric 'const:10:nan' has the angle nan; it must be finite"
  solve --grid 10x10 --source 1,1 --metric const:10:nan)
eikon_cli_error("metric direction of the wrong dimension" "a direction of 2 components; the grid is 3-D"
  solve --grid 10x10x10 --source 1,1,1 --metric const:10:1,1)
eikon_cli_error("metric for a solver without the riemannian trait"
  "solver 'ufmm' solves isotropic problems only; solvers for a Riemannian metric in 2-D: fmm, fmm-binary, .*lsm"
  solve --solver ufmm --grid 10x10 --source 1,1 --metric const:10:30)
eikon_cli_error("metric for a solver that solves one in 2-D only"
  "solver 'lsm' solves Riemannian problems in up to 2 dimensions; solvers for a Riemannian metric in 3-D: fmm, fmm-binary, fim"
  solve --solver lsm --grid 10x10x10 --source 1,1,1 --metric const:10:1,1,1)
eikon_cli_error("metric file of the wrong shape" "metric file '.*const.npy' has shape 32x32x3 but the 32x31 grid needs 32x31x3"
  solve --grid 32x31 --source 1,1 --metric ${_cli_out}/metric/const.npy)
eikon_cli_error("metric file without the entries axis" "metric file '.*flat.npy' has shape 32x96 but the 32x32 grid needs 32x32x3"
  solve --grid 32x32 --source 1,1 --metric ${_cli_out}/metric/flat.npy)
eikon_cli_error("metric file with NaN" "metric file '.*nan.npy': metric at cell .5, 7. entry m01 is nan"
  solve --grid 32x32 --source 1,1 --metric ${_cli_out}/metric/nan.npy)
eikon_cli_error("metric file not positive definite"
  "metric file '.*indefinite.npy': metric at cell .5, 7. is not positive definite .*Cholesky pivot 1 is -1.25"
  solve --grid 32x32 --source 1,1 --metric ${_cli_out}/metric/indefinite.npy)
set_tests_properties("cli: error: metric file of the wrong shape" "cli: error: metric file without the entries axis"
  "cli: error: metric file with NaN" "cli: error: metric file not positive definite" PROPERTIES FIXTURES_REQUIRED metric_npy)
eikon_cli_error("bench of a metric scenario without a metric-capable solver"
  "scenario 'aniso-const' has a Riemannian metric, which none of the solvers given solves in 3-D; solvers that do: fmm, fmm-binary, fim"
  bench --scenario aniso-const --dims 3 --sizes 16 --solvers lsm,fsm)
eikon_cli_error("bench with a bad anisotropy ratio" "scenario 'aniso-spiral:0.5' ratio is 0.5; it must lie in .1, 10000."
  bench --scenario aniso-spiral:0.5 --sizes 32 --solvers fmm)
eikon_cli_error("--extend without --out-extension" "--extend VALUES.npy and --out-extension E.npy go together"
  solve --grid 10x10 --source 1,1 --extend ${_data}/none.npy)
eikon_cli_error("--extend file missing" "none.npy"
  solve --grid 10x10 --source 1,1 --extend ${_data}/none.npy --out-extension ${_cli_out}/ext-missing.npy)
eikon_cli_error("--extend with a metric" "extension velocities are computed for isotropic problems"
  solve --grid 10x10 --source 1,1 --metric const:10:30 --extend ${_data}/none.npy --out-extension ${_cli_out}/ext-metric.npy)
eikon_cli_error("periodic axis beyond the grid" "--periodic '0,2' names axis 2; the grid's axes are 0 to 1"
  solve --grid 10x10 --source 1,1 --periodic 0,2)
eikon_cli_error("periodic axis given twice" "--periodic '1,1' names axis 1 twice" solve --grid 10x10 --source 1,1 --periodic 1,1)
eikon_cli_error("periodic axis of 2 cells" "grid extent along periodic axis 0 is 2; a periodic axis needs at least 3 cells"
  solve --grid 2x10 --source 1,1 --periodic all)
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
eikon_cli_error("order contradicting a parameter" "order 1 contradicts the parameter order=2"
  solve --grid 10x10 --source 1,1 --order 1 --param order=2)
eikon_cli_error("stop condition for a sweeping solver" "solver 'fsm' does not support stop conditions"
  solve --solver fsm --grid 10x10 --source 1,1 --stop-at 5,5)

# --- Faults and hostile input: all-or-nothing outputs, interrupts, limits ------
foreach(_case rename-failure-keeps-earlier-outputs full-disk-leaves-the-old-model full-disk-reproduce-writes-nothing
        interrupt-removes-staged-outputs no-foreign-file-replaced relearn-keeps-user-files inputs-must-be-regular-files
        corrupted-model-is-refused corrupted-tiled-model-is-refused unbounded-work-is-refused values-are-not-ignored
        extreme-values-are-refused progress-only-on-a-terminal)
  add_test(NAME "cli: hardening: ${_case}"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/hardening.sh $<TARGET_FILE:eikon> ${_data} ${_cli_out} ${_case})
  set_tests_properties("cli: hardening: ${_case}" PROPERTIES TIMEOUT 300)
endforeach()

# --- The main workflow on real data, through the files ------------------------
# learn with the defaults, then reproduce in a new process from every
# demonstration's start: LASA (30 shapes), SEDS (24), KUKA 3-D (8); dense and
# tiled models, both variants. Skipped with a message without ../shared/data.
set(EIKON_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the real demonstration data sets")
foreach(_set lasa seds kuka)
  foreach(_storage dense tiled)
    foreach(_variant paper authors)
      set(_name "round trip: ${_set} ${_storage} ${_variant}: learn, write, read back, every demonstration start reaches the goal")
      add_test(NAME "${_name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/round_trip.sh $<TARGET_FILE:eikon>
        ${_cli_out} ${EIKON_DATA_DIR} ${_set} ${_storage} ${_variant})
      set_tests_properties("${_name}" PROPERTIES SKIP_REGULAR_EXPRESSION "real data not found" LABELS data TIMEOUT 900)
    endforeach()
  endforeach()
endforeach()
# Direction-aware models: the metric is written and read back (LASA dense and tiled; KUKA 3-D
# takes 14 s a file on its 96³ grid, so 3-D is left to the synthetic unit tests).
foreach(_case "lasa;dense" "lasa;tiled")
  list(GET _case 0 _set)
  list(GET _case 1 _storage)
  set(_name "round trip: ${_set} ${_storage} anisotropic: learn, write, read back, every demonstration start reaches the goal")
  add_test(NAME "${_name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/round_trip.sh $<TARGET_FILE:eikon>
    ${_cli_out} ${EIKON_DATA_DIR} ${_set} ${_storage} paper anisotropic)
  set_tests_properties("${_name}" PROPERTIES SKIP_REGULAR_EXPRESSION "real data not found" LABELS data TIMEOUT 900)
endforeach()

# --- The Python package (pytest, one ctest per test file) ------------------
if(EIKON_WITH_PYTHON AND EIKON_BUILD_APPS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _eikon_pytest OUTPUT_QUIET ERROR_QUIET)
  file(GLOB _eikon_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_file IN LISTS _eikon_py_tests)
    get_filename_component(_stem ${_file} NAME_WE)
    set(_name "python: ${_stem}")
    if(_eikon_pytest EQUAL 0)
      add_test(NAME "${_name}" COMMAND ${Python_EXECUTABLE} -m pytest ${_file} -q -rs -p no:cacheprovider
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties("${_name}" PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;EIKON_CLI=$<TARGET_FILE:eikon>;EIKON_DATA_DIR=${EIKON_DATA_DIR}")
    else()
      # The README's test command must not pass silently without the Python tests.
      add_test(NAME "${_name}" COMMAND ${CMAKE_COMMAND} -E echo "pytest is missing: scripts/install-deps installs python3-pytest")
      set_tests_properties("${_name}" PROPERTIES LABELS python WILL_FAIL ON)
    endif()
  endforeach()
endif()

# --- Consuming eikon as a package ------------------------------------------
if(EIKON_INSTALL)
  set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/package)
  add_test(NAME "package: install" COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_pkg}/prefix)
  add_test(NAME "package: find_package(eikon) in a consumer project" COMMAND ${CMAKE_COMMAND}
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer -DBINARY=${_pkg}/consumer -DPREFIX=${_pkg}/prefix
    -DSCENARIOS=${EIKON_WITH_SCENARIOS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)
  set_tests_properties("package: install" PROPERTIES FIXTURES_SETUP eikon_installed LABELS package)
  set_tests_properties("package: find_package(eikon) in a consumer project" PROPERTIES
    FIXTURES_REQUIRED eikon_installed FIXTURES_SETUP eikon_consumer LABELS package)
  # eikon::fml_io without the command line: one process learns from a LASA
  # file and saves the model, a second loads it and reproduces.
  set(_name "package: a find_package consumer learns from LASA Angle.mat, saves; a second process loads, every start reaches the goal")
  add_test(NAME "${_name}" COMMAND ${CMAKE_COMMAND} -DBINARY=${_pkg}/consumer -DDEMOS=${EIKON_LASA_DIR}/Angle.mat
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_fml_io.cmake)
  set_tests_properties("${_name}" PROPERTIES FIXTURES_REQUIRED eikon_consumer LABELS package
    SKIP_REGULAR_EXPRESSION "real data not found")
  if(EIKON_WITH_PYTHON)
    # The installed Python package, in a fresh process, from the prefix alone.
    set(_name "package: the installed Python package imports and solves from the prefix")
    add_test(NAME "${_name}" COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${_pkg}/prefix/${EIKON_PYTHON_INSTALL_DIR}
      ${Python_EXECUTABLE} -c "import numpy, eikon, eikon.skfmm, eikon.fml; assert eikon.__file__.startswith('${_pkg}/prefix'), eikon.__file__; T, r = eikon.solve(numpy.ones((9, 9)), (4, 4)); assert r['status'] == 'converged' and T[4, 8] == 4.0; print('ok', eikon.__file__)")
    set_tests_properties("${_name}" PROPERTIES FIXTURES_REQUIRED eikon_installed LABELS package PASS_REGULAR_EXPRESSION "^ok ")
  endif()
endif()
set(_name "package: add_subdirectory(eikon) in a consumer project: it configures, the consumers compile against every target, the engine consumer runs")
add_test(NAME "${_name}" COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package/subdir -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/package/subdir
  -DEIKON_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DSUBDIR=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/package/build_and_run.cmake)
set_tests_properties("${_name}" PROPERTIES LABELS package)
