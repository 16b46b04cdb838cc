# Benchmark programs, not tests: nothing here runs under ctest except the smoke
# case in tests/. The scenarios and the runner they share with `eikon bench`
# are the eikon::scenarios library (scenarios/).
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

# The C++ reference of the Python overhead benchmark (benchmarks/python/overhead.py).
add_executable(solve_call solve_call.cpp)
target_link_libraries(solve_call PRIVATE eikon::solvers eikon::fml_io)
eikon_target_options(solve_call)
