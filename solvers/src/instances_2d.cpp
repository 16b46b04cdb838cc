// The built-in solvers on 2-D dense and tiled grids of double (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid2d>> builtinFactories<engine::DenseGrid2d>();
template std::vector<SolverFactory<engine::TiledGrid2d>> builtinFactories<engine::TiledGrid2d>();

}  // namespace eikon::solvers
