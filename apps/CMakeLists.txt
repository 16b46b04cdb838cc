find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

# The subcommands live in an internal library so that the test suite can
# exercise the value parsers and figures directly. It is not installed; the
# file formats are eikon::fml_io's.
add_library(eikon_cli STATIC
  cmd_solvers.cpp cmd_solve.cpp cmd_bench.cpp cli_parse.cpp speed_spec.cpp metric_spec.cpp png_image.cpp staged_outputs.cpp
  figure.cpp progress_line.cpp fml_cli.cpp cmd_learn.cpp cmd_reproduce.cpp cmd_plan.cpp cmd_fml_demo.cpp cmd_lasa.cpp cmd_lasa_ds_opt.cpp planar_arm.cpp cmd_arm.cpp)
target_include_directories(eikon_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eikon_cli
  PUBLIC eikon::solvers eikon::fml eikon::fml_io eikon::scenarios
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
eikon_target_options(eikon_cli)

add_executable(eikon main.cpp)
target_link_libraries(eikon PRIVATE eikon_cli CLI11::CLI11)
eikon_target_options(eikon)
if(EIKON_INSTALL)
  install(TARGETS eikon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
