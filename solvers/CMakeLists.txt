set(_float_instances)
if(EIKON_FLOAT_FIELDS)
  set(_float_instances src/instances_2f.cpp src/instances_3f.cpp src/instances_4f.cpp)
endif()
eikon_add_library(solvers
  SOURCES src/param_set.cpp src/registry.cpp src/builtin_solvers.cpp src/instances_2d.cpp src/instances_3d.cpp
          src/instances_4d.cpp ${_float_instances}
          src/metric_stencil.cpp
          src/metric_decomposition_4d.cpp src/auto_choice.cpp
  PUBLIC_LINK eikon::engine Boost::headers OpenMP::OpenMP_CXX)
# Public: SupportedGrids (registry.hpp) reads it, in eikon and in its consumers.
target_compile_definitions(eikon_solvers PUBLIC EIKON_FLOAT_FIELDS=$<BOOL:${EIKON_FLOAT_FIELDS}>)
