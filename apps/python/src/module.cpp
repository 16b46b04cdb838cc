// The extension module eikon._eikon; the package eikon (apps/python/eikon)
// re-exports it with Python-level helpers.

#include "fml_bindings.hpp"
#include "py_common.hpp"
#include "solve_bindings.hpp"

PYBIND11_MODULE(_eikon, m) {
  // Docstrings carry their own Python signatures (the .pyi stubs carry the types).
  pybind11::options options;
  options.disable_function_signatures();
  m.doc() = "eikon's compiled core: the solver registry, solves and Fast Marching Learning.";
  m.attr("__version__") = EIKON_VERSION;
  eikon::python::registerErrors(m);
  eikon::python::bindSolve(m);
  auto fml = m.def_submodule("fml", "Fast Marching Learning (Gomez et al. 2017): the compiled part of eikon.fml.");
  eikon::python::bindFml(fml);
}
