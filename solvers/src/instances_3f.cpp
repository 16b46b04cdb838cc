// The built-in solvers on 3-D dense and tiled grids of float (see builtin_solvers.hpp):
// a translation unit of their own, so that they compile beside the double ones.
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template <class GridT>
std::vector<SolverFactory<GridT>> builtinFactories() {
  return kindFactories<GridT>(BuiltinKinds{});
}

template std::vector<SolverFactory<engine::DenseGrid3f>> builtinFactories<engine::DenseGrid3f>();
template std::vector<SolverFactory<engine::TiledGrid3f>> builtinFactories<engine::TiledGrid3f>();

}  // namespace eikon::solvers
