// The built-in solvers on 3-D dense and tiled grids of double (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid3d>> builtinFactories<engine::DenseGrid3d>();
template std::vector<SolverFactory<engine::TiledGrid3d>> builtinFactories<engine::TiledGrid3d>();

}  // namespace eikon::solvers
