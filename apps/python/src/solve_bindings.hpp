#pragma once
// eikon.solvers, eikon.solve, eikon.Solver.

#include <pybind11/pybind11.h>

namespace eikon::python {

void bindSolve(pybind11::module_& m);

}  // namespace eikon::python
