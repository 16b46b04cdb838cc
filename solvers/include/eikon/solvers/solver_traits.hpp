#pragma once
/// @file
/// @brief What a solver is: name, capabilities, parameters.

#include "eikon/solvers/param_set.hpp"

#include <string>
#include <vector>

namespace eikon::solvers {

/// @brief How a Riemannian solver discretises a metric (SolverTraits::metricScheme).
enum class MetricSchemeKind {
  AdaptiveStencils,  ///< Selling's / Voronoi's stencils (metric_scheme.hpp): fmm, fmm-binary, fim
  HopfLaxRing,       ///< Hopf–Lax on the eight neighbours (ring_scheme.hpp): fsm, lsm
};

/// "adaptive-stencils" or "hopf-lax-ring", as `eikon solvers --json` shows it.
inline const char* toString(MetricSchemeKind kind) {
  return kind == MetricSchemeKind::AdaptiveStencils ? "adaptive-stencils" : "hopf-lax-ring";
}

/// @brief Capabilities a caller can select on.
struct SolverTraits {
  bool parallel = false;  ///< uses more than one thread when SolveOptions::threads allows
  bool exact = true;      ///< converges to the exact solution of the discrete upwind scheme
                          ///< (false: an approximation of it, such as an untidy queue)
  int order = 1;          ///< highest order of accuracy it offers
  bool earlyStop = true;  ///< honours target cells, time budgets and arrival limits
  bool riemannian = false;  ///< also solves problems with a metric (Problem::setMetric), at first order
  int riemannianDims = 4;   ///< with `riemannian`: the most dimensions it solves a metric problem in
  /// With `riemannian`: its scheme. Solvers of one scheme converge to the same
  /// field; the two schemes agree to the first order of the grid.
  MetricSchemeKind metricScheme = MetricSchemeKind::AdaptiveStencils;
  bool periodic = false;    ///< honours periodic axes of the grid's geometry (GridGeometry::periodic)
  /// Scratch the solver allocates per cell of a dense grid (padded copies,
  /// queues, state bytes), beyond the speed and arrival grids: an upper
  /// estimate from the peak the allocation tally measures, for the memory guard.
  double scratchBytesPerCell = 0.0;
};

/// @brief The registered solvers with @p trait set, as "fmm, fim" (for
/// messages; "(none)" if none); defined with the global registry.
std::string solverNamesWith(bool SolverTraits::*trait);

/// Whether a solver with @p traits solves a metric problem in @p dims dimensions.
inline bool solvesMetricIn(const SolverTraits& traits, int dims) {
  return traits.riemannian && traits.riemannianDims >= dims;
}

/// @brief The registered solvers that solve a metric problem in @p dims
/// dimensions (solvesMetricIn), as "fmm, fim".
std::string riemannianSolverNames(int dims);

/// @brief A registered solver: what `eikon solvers` lists.
struct SolverInfo {
  std::string name;
  std::string summary;   ///< one line: the method and the paper it comes from
  SolverTraits traits;
  std::vector<ParamSpec> params;
};

/// @brief Why the solver @p info refuses a metric problem in @p dims
/// dimensions, naming those that solve it: "'lsm' solves Riemannian problems
/// in up to 2 dimensions; solvers for a Riemannian metric in 3-D: fmm, ...".
/// Defined with the global registry; for the library's and FML's errors alike.
std::string metricRefusal(const SolverInfo& info, int dims);

}  // namespace eikon::solvers
