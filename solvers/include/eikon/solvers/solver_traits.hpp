#pragma once
/// @file
/// @brief What a solver is: name, capabilities, parameters.

#include "eikon/solvers/param_set.hpp"

#include <string>
#include <vector>

namespace eikon::solvers {

/// @brief Capabilities a caller can select on.
struct SolverTraits {
  bool parallel = false;  ///< uses more than one thread when SolveOptions::threads allows
  bool exact = true;      ///< converges to the exact solution of the discrete upwind scheme
                          ///< (false: an approximation of it, such as an untidy queue)
  int order = 1;          ///< highest order of accuracy it offers
  bool earlyStop = true;  ///< honours target cells, time budgets and arrival limits
  bool riemannian = false;  ///< also solves problems with a metric (Problem::setMetric), at first order
  bool periodic = false;    ///< honours periodic axes of the grid's geometry (GridGeometry::periodic)
  /// Scratch the solver allocates per cell of a dense grid (padded copies,
  /// queues, state bytes), beyond the speed and arrival grids: an upper
  /// estimate from the peak the allocation tally measures, for the memory guard.
  double scratchBytesPerCell = 0.0;
};

/// @brief The registered solvers with @p trait set, as "fmm, fim" (for
/// messages; "(none)" if none); defined with the global registry.
std::string solverNamesWith(bool SolverTraits::*trait);

/// @brief A registered solver: what `eikon solvers` lists.
struct SolverInfo {
  std::string name;
  std::string summary;   ///< one line: the method and the paper it comes from
  SolverTraits traits;
  std::vector<ParamSpec> params;
};

}  // namespace eikon::solvers
