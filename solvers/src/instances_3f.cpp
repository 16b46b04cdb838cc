// The built-in solvers on 3-D dense and tiled grids of float (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid3f>> builtinFactories<engine::DenseGrid3f>();
template std::vector<SolverFactory<engine::TiledGrid3f>> builtinFactories<engine::TiledGrid3f>();

}  // namespace eikon::solvers
