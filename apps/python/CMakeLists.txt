# The Python package eikon: the extension module eikon._eikon (pybind11) and
# the pure-Python modules beside it, assembled in build/python/eikon so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import eikon"` works after a
# build; `cmake --install` puts the package in EIKON_PYTHON_INSTALL_DIR.
# NO_EXTRAS: no link-time optimisation. The time of a call is spent in the libraries it links,
# which are not LTO objects, and a serial LTO link of the bindings costs a minute of build.
pybind11_add_module(eikon_python MODULE NO_EXTRAS
  src/module.cpp src/py_common.cpp src/solve_bindings.cpp
  src/fml_bindings.cpp src/fml_common.cpp src/fml_model_binding.cpp)
set(EIKON_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/eikon)
set_target_properties(eikon_python PROPERTIES
  OUTPUT_NAME _eikon
  LIBRARY_OUTPUT_DIRECTORY ${EIKON_PYTHON_PACKAGE_DIR})
target_compile_definitions(eikon_python PRIVATE EIKON_VERSION="${PROJECT_VERSION}")
target_link_libraries(eikon_python PRIVATE eikon::solvers eikon::fml eikon::fml_io eikon::scenarios)
eikon_target_options(eikon_python)

# The Python sources, copied whenever they change.
file(GLOB_RECURSE _eikon_py_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/eikon
  ${CMAKE_CURRENT_SOURCE_DIR}/eikon/*.py ${CMAKE_CURRENT_SOURCE_DIR}/eikon/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/eikon/py.typed)
set(_eikon_py_outputs)
foreach(_f IN LISTS _eikon_py_sources)
  add_custom_command(OUTPUT ${EIKON_PYTHON_PACKAGE_DIR}/${_f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/eikon/${_f} ${EIKON_PYTHON_PACKAGE_DIR}/${_f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eikon/${_f}
    COMMENT "" VERBATIM)
  list(APPEND _eikon_py_outputs ${EIKON_PYTHON_PACKAGE_DIR}/${_f})
endforeach()
add_custom_target(eikon_python_files ALL DEPENDS ${_eikon_py_outputs})
add_dependencies(eikon_python eikon_python_files)

if(EIKON_INSTALL)
  install(TARGETS eikon_python LIBRARY DESTINATION ${EIKON_PYTHON_INSTALL_DIR}/eikon)
  install(DIRECTORY eikon/ DESTINATION ${EIKON_PYTHON_INSTALL_DIR}/eikon
    FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
endif()
