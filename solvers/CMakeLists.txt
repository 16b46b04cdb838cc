eikon_add_library(solvers
  SOURCES src/param_set.cpp src/registry.cpp src/builtin_solvers.cpp
  PUBLIC_LINK eikon::engine Boost::headers OpenMP::OpenMP_CXX)
