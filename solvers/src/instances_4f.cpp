// The built-in solvers on 4-D dense and tiled grids of float (see builtin_solvers.hpp):
// a translation unit of their own, so that they compile beside the double ones.
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template <class GridT>
std::vector<SolverFactory<GridT>> builtinFactories() {
  return kindFactories<GridT>(BuiltinKinds{});
}

template std::vector<SolverFactory<engine::DenseGrid4f>> builtinFactories<engine::DenseGrid4f>();
template std::vector<SolverFactory<engine::TiledGrid4f>> builtinFactories<engine::TiledGrid4f>();

}  // namespace eikon::solvers
