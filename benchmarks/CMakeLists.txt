# Benchmarks are programs, not tests: nothing here runs under ctest.
add_executable(fmm_heaps fmm_heaps.cpp)
target_link_libraries(fmm_heaps PRIVATE eikon::solvers)
eikon_target_options(fmm_heaps)
