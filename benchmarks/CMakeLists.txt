# Benchmarks are programs and a library for them, not tests: nothing here runs
# under ctest except the smoke case in tests/.
find_package(nlohmann_json 3 REQUIRED)

# Scenarios and the runner, shared by `eikon bench` and the benchmark programs.
add_library(eikon_benchmarks STATIC src/speed_fields.cpp src/scenario.cpp src/runner.cpp)
add_library(eikon::benchmarks ALIAS eikon_benchmarks)
target_include_directories(eikon_benchmarks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(eikon_benchmarks PUBLIC eikon::solvers nlohmann_json::nlohmann_json)
eikon_target_options(eikon_benchmarks)
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE _eikon_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _eikon_revision)
  set(_eikon_revision "unknown")
endif()
set_source_files_properties(src/runner.cpp PROPERTIES COMPILE_DEFINITIONS "EIKON_GIT_REVISION=\"${_eikon_revision}\"")

if(EIKON_BUILD_BENCHMARKS)
  add_executable(fmm_heaps fmm_heaps.cpp)
  target_link_libraries(fmm_heaps PRIVATE eikon::solvers)
  eikon_target_options(fmm_heaps)

  add_executable(tiled_overhead tiled_overhead.cpp)
  target_link_libraries(tiled_overhead PRIVATE eikon::solvers)
  eikon_target_options(tiled_overhead)

  add_executable(fml_learn fml_learn.cpp)
  target_link_libraries(fml_learn PRIVATE eikon::fml)
  eikon_target_options(fml_learn)

  find_package(Catch2 2 REQUIRED)
  add_executable(eikon_kernels kernels.cpp)
  target_link_libraries(eikon_kernels PRIVATE eikon::solvers Catch2::Catch2)
  eikon_target_options(eikon_kernels)
endif()
