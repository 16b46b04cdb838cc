# Finds what the Python package needs (EIKON_BUILD_PYTHON): the interpreter
# and its development files, pybind11 and NumPy. Sets EIKON_WITH_PYTHON. When
# something is missing the package is skipped with a message, not an error: the
# C++ libraries and the command line do not need Python.
set(EIKON_WITH_PYTHON OFF)
if(NOT EIKON_BUILD_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter (and its python3-numpy), not whichever python3 is first on PATH.
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _eikon_numpy OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND OR NOT _eikon_numpy EQUAL 0)
  message(STATUS "eikon: the Python package is skipped (needs python3-dev, pybind11-dev and python3-numpy: scripts/install-deps)")
  return()
endif()
set(EIKON_WITH_PYTHON ON)
# The extension module links the static libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(EIKON_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package eikon, relative to the prefix")
