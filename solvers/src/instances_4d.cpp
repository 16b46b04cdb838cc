// The built-in solvers on 4-D dense and tiled grids of double (see builtin_solvers.hpp).
#include "builtin_solvers.hpp"

namespace eikon::solvers {

template std::vector<SolverFactory<engine::DenseGrid4d>> builtinFactories<engine::DenseGrid4d>();
template std::vector<SolverFactory<engine::TiledGrid4d>> builtinFactories<engine::TiledGrid4d>();

}  // namespace eikon::solvers
