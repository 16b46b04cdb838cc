// The built-in solvers on 2-D dense and tiled grids of float (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid2f>> builtinFactories<engine::DenseGrid2f>();
template std::vector<SolverFactory<engine::TiledGrid2f>> builtinFactories<engine::TiledGrid2f>();

}  // namespace eikon::solvers
