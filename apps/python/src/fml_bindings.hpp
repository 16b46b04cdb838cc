#pragma once
// eikon.fml: learning from demonstrations, reproductions, model files.

#include <pybind11/pybind11.h>

namespace eikon::python {

/// Fills the submodule eikon._eikon.fml (re-exported as eikon.fml).
void bindFml(pybind11::module_& m);

}  // namespace eikon::python
