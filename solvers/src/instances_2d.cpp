// The built-in solvers on 2-D dense and tiled grids (see builtin_instances.hpp).
#include "builtin_instances.hpp"

namespace eikon::solvers {
EIKON_BUILTIN_SOLVERS_FOR_DIMS(EIKON_INSTANTIATE_SOLVER, 2)
}  // namespace eikon::solvers
