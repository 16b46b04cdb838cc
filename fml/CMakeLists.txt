# fml uses solvers only through their interface and registry, never a concrete solver.
eikon_add_library(fml
  SOURCES src/experience.cpp src/workspace.cpp src/velocity_map.cpp src/fml_model.cpp src/synthetic.cpp src/metrics.cpp src/speed_profile.cpp src/fm2.cpp
    src/shape_evaluation.cpp src/ds_opt_protocol.cpp src/direction_field.cpp src/parameter_search.cpp src/learn_options.cpp
  PUBLIC_LINK eikon::solvers)
