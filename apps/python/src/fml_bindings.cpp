// eikon.fml: Fast Marching Learning from Python.

#include "fml_bindings.hpp"
#include "py_common.hpp"

namespace eikon::python {

void bindFml(py::module_& /*m*/) {}

}  // namespace eikon::python
