eikon_add_library(engine
  SOURCES src/memory.cpp src/median.cpp src/speed_fields.cpp
  PUBLIC_LINK Eigen3::Eigen OpenMP::OpenMP_CXX)
