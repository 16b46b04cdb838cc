find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(xtensor REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

# The subcommands live in an internal library so that the test suite can
# exercise the file formats and value parsers directly. It is not installed.
add_library(eikon_cli STATIC
  cmd_solvers.cpp cmd_solve.cpp cmd_bench.cpp cli_parse.cpp speed_spec.cpp npy_io.cpp png_image.cpp staged_outputs.cpp input_file.cpp
  figure.cpp demo_io.cpp fml_io.cpp cmd_fml.cpp cmd_lasa.cpp planar_arm.cpp cmd_arm.cpp)
target_include_directories(eikon_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eikon_cli
  PUBLIC eikon::solvers eikon::fml eikon::scenarios
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG xtensor PkgConfig::MATIO)
eikon_target_options(eikon_cli)

add_executable(eikon main.cpp)
target_link_libraries(eikon PRIVATE eikon_cli CLI11::CLI11)
eikon_target_options(eikon)
if(EIKON_INSTALL)
  install(TARGETS eikon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
