# fml uses solvers only through their interface and registry, never a concrete solver.
eikon_add_library(fml
  SOURCES src/experience.cpp
  PUBLIC_LINK eikon::solvers)
