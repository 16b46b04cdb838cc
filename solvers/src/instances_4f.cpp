// The built-in solvers on 4-D dense and tiled grids of float (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid4f>> builtinFactories<engine::DenseGrid4f>();
template std::vector<SolverFactory<engine::TiledGrid4f>> builtinFactories<engine::TiledGrid4f>();

}  // namespace eikon::solvers
