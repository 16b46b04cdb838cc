cmake_minimum_required(VERSION 3.25)
project(eikon
  VERSION 0.1.0
  DESCRIPTION "Eikonal solvers and Fast Marching Learning"
  LANGUAGES CXX)

# Options default to ON only when eikon is the top-level project, so that
# add_subdirectory(eikon) in a planner builds just the libraries.
if(PROJECT_IS_TOP_LEVEL)
  set(_eikon_top ON)
else()
  set(_eikon_top OFF)
endif()
option(EIKON_BUILD_APPS "Build the eikon command line" ${_eikon_top})
option(EIKON_BUILD_TESTS "Build the Catch2 test suite" ${_eikon_top})
option(EIKON_BUILD_BENCHMARKS "Build the benchmark programs" ${_eikon_top})
option(EIKON_INSTALL "Generate install and export rules" ${_eikon_top})
option(EIKON_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# libFuzzer targets for the file and string parsers (clang only; scripts/fuzz
# configures build-fuzz with it). Off by default: they need clang's runtime.
option(EIKON_BUILD_FUZZERS "Build the libFuzzer parser targets (tests/fuzz, needs clang)" OFF)
set(EIKON_SANITIZE "" CACHE STRING "Sanitizers for eikon's own targets, e.g. address,undefined")
# The Python package (apps/python): built when Python's development files and
# pybind11 are found, for Debian's /usr/bin/python3 unless Python_EXECUTABLE says otherwise.
option(EIKON_BUILD_PYTHON "Build the Python package eikon (needs python3-dev, pybind11-dev, python3-numpy)" ${_eikon_top})
# Solvers on float grids beside double ones (single-precision fields). OFF
# builds the double instances only, for the sanitizer builds of scripts/test
# and scripts/fuzz: the float instances are the same templates, checked by the
# plain build's tests, and cost each build three of its longest translation
# units. The command line, the benchmarks and the Python package solve on
# float grids and need it ON.
option(EIKON_FLOAT_FIELDS "Register every solver for float grids too" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# Before any target: the install include directory of every library comes from it.
include(GNUInstallDirs)
include(EikonTargetOptions)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
include(EikonPython)  # sets EIKON_WITH_PYTHON; before the libraries, which it makes position-independent
if(NOT EIKON_FLOAT_FIELDS AND EIKON_WITH_PYTHON)
  message(FATAL_ERROR "The Python package needs EIKON_FLOAT_FIELDS (it solves float32 arrays on float grids); "
                      "configure with -DEIKON_BUILD_PYTHON=OFF to build without float fields")
endif()

add_subdirectory(engine)
add_subdirectory(solvers)
add_subdirectory(fml)
add_subdirectory(fml_io)  # model, demonstration and .npy files

# The scenarios and benchmark runner (needs nlohmann_json): for `eikon bench`
# and `eikon solve --json`, and for the benchmark programs' users.
if(EIKON_BUILD_APPS OR EIKON_BUILD_BENCHMARKS OR EIKON_WITH_PYTHON)
  set(EIKON_WITH_SCENARIOS ON)
  add_subdirectory(scenarios)
else()
  set(EIKON_WITH_SCENARIOS OFF)
endif()
if(EIKON_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)  # the benchmark programs only
endif()
if(EIKON_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(EIKON_WITH_PYTHON)
  add_subdirectory(apps/python)  # the Python front end, beside the command line
endif()
if(EIKON_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(EIKON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(EIKON_INSTALL)
  include(CMakePackageConfigHelpers)
  install(EXPORT eikonTargets
    NAMESPACE eikon::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eikon)
  configure_package_config_file(cmake/eikonConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/eikonConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eikon)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/eikonConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/eikonConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/eikonConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eikon)
endif()
