eikon_add_library(solvers
  SOURCES src/param_set.cpp src/registry.cpp src/builtin_solvers.cpp src/instances_2d.cpp src/instances_3d.cpp
          src/instances_4d.cpp src/instances_2f.cpp src/instances_3f.cpp src/instances_4f.cpp
          src/metric_stencil.cpp
          src/metric_decomposition_4d.cpp src/auto_choice.cpp
  PUBLIC_LINK eikon::engine Boost::headers OpenMP::OpenMP_CXX)
