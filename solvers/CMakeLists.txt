eikon_add_library(solvers
  SOURCES src/param_set.cpp src/registry.cpp src/builtin_solvers.cpp src/instances_2d.cpp src/instances_3d.cpp
          src/instances_4d.cpp
  PUBLIC_LINK eikon::engine Boost::headers OpenMP::OpenMP_CXX)
# The benchmark-only heap variants (see src/builtin_instances.hpp).
option(EIKON_HEAP_VARIANTS "Build and register the Boost heap variants of fmm that the heap benchmark compares" ON)
target_compile_definitions(eikon_solvers PRIVATE EIKON_HEAP_VARIANTS=$<BOOL:${EIKON_HEAP_VARIANTS}>)
