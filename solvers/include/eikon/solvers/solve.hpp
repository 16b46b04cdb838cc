#pragma once
/// @file
/// @brief One-call solve by solver name.

#include "eikon/engine/memory.hpp"
#include "eikon/engine/sym_matrix.hpp"
#include "eikon/solvers/extension.hpp"
#include "eikon/solvers/metric_stencil.hpp"
#include "eikon/solvers/ring_scheme.hpp"
#include "eikon/solvers/registry.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <string_view>

namespace eikon::solvers {

/// @brief The one check of a requested order of accuracy, shared by the
/// command line (--order) and the Python front end (order=): sets the solver's
/// `order` parameter in @p params when it declares one (first-order solvers
/// declare none and need none). Order 0 asks for nothing.
/// @throw eikon::InvalidArgument unless 1 <= @p order <= info.traits.order, or
///        if @p params already holds a different `order`.
inline void requestOrder(const SolverInfo& info, ParamSet& params, long long order) {
  if (order == 0) return;
  if (order < 1 || order > info.traits.order) {
    std::string range = "1";
    if (info.traits.order > 1) range.append(" to ").append(std::to_string(info.traits.order));
    throw InvalidArgument("solver '" + info.name + "' offers order " + range + ", not " + std::to_string(order));
  }
  if (params.has("order") && params.getInt("order", 0, 0, 99) != order) {
    throw InvalidArgument("order " + std::to_string(order) + " contradicts the parameter order=" +
                          params.values().find("order")->second);
  }
  const bool declares =
      std::any_of(info.params.begin(), info.params.end(), [](const ParamSpec& p) { return p.name == "order"; });
  if (declares) params.set("order", std::to_string(order));
}

/// What a Riemannian problem adds to estimateSolveBytes.
enum class MetricBytes {
  None,      ///< an isotropic problem
  Scheme,    ///< the metric grid exists already: the stencils' scratch only
  WithGrid,  ///< the stencils' scratch and the metric grid, for a caller yet to create it
};

/// @brief Bytes of MetricScheme's scratch at worst for @p cells cells holding
/// at most @p distinct distinct metric values. Every cell: the stencil id (4 B).
/// Each distinct value: one StencilDecomposition, one fallback coefficient and
/// its longest step (twice: the tables grow by doubling), one entry of the tables' hash map
/// (key, id, cached hash, link, bucket) while they are built, and, while the
/// dependents are listed, its 2·terms offsets as 2-byte indices and a count.
/// More than one distinct value (dense grids): the list of every cell's
/// dependents, a start (8 B) and 2 B a dependent, 2·terms + 2N at most; one
/// value needs no list (MetricScheme's uniform stencil). In 2-D the sweepers'
/// ring scheme (RingScheme) may need more: the id and a byte of changed
/// directions a cell, its constants (twice) and the hash map's entry a
/// distinct value; the larger of the two is taken.
template <int N>
double metricSchemeBytes(double cells, double distinct) {
  distinct = std::clamp(distinct, 1.0, std::max(cells, 1.0));
  constexpr double hashEntry = static_cast<double>(sizeof(engine::SymMatrix<N>)) + 32.0 + 8.0;
  constexpr double perStencil =
      2.0 * static_cast<double>(sizeof(StencilDecomposition<N>) + sizeof(double) + sizeof(std::int32_t)) + hashEntry +
                                2.0 * (2.0 * maxStencilTerms<N>) + 1.0;
  constexpr double listPerCell = 8.0 + 2.0 * (2.0 * maxStencilTerms<N> + 2.0 * N);
  const double stencils = 4.0 * cells + (distinct > 1.0 ? listPerCell * cells : 0.0) + perStencil * distinct;
  if constexpr (N != 2) {
    return stencils;
  } else {
    constexpr double perRing =
        2.0 * static_cast<double>(sizeof(RingScheme<engine::DenseGrid<double, 2>>::Constants)) + hashEntry;
    return std::max(stencils, 5.0 * cells + perRing * distinct);
  }
}

/// @brief An upper bound on the distinct values of a dense metric grid: 1 if
/// every cell holds the first one's bits, else every cell's. Stops at the
/// first cell that differs, so only a constant metric is read whole.
template <class MetricGridT>
double distinctMetricsBound(const MetricGridT& metric) {
  const auto cells = static_cast<std::size_t>(metric.geometry().cellCount());
  const auto* values = metric.data();
  for (std::size_t i = 1; i < cells; ++i) {
    if (!values[i].sameBits(values[0])) return static_cast<double>(cells);
  }
  return 1.0;
}

/// @brief Bytes a solve on @p geometry with the solver @p info needs at most,
/// the speed grid included: speed and arrival (@p valueBytes a cell each: 8
/// for double fields, 4 for float) and the
/// solver's scratch (SolverTraits::scratchBytesPerCell over the grid padded by
/// a cell on each side, two on a periodic axis); with a metric (@p metric), the stencils' scratch
/// (metricSchemeBytes for @p distinctMetrics distinct values, every cell's if
/// negative) and, for MetricBytes::WithGrid, the metric grid (N(N+1)/2
/// doubles a cell). For tiled grids, the dense worst case.
template <int N>
double estimateSolveBytes(const SolverInfo& info, const engine::GridGeometry<N>& geometry,
                          MetricBytes metric = MetricBytes::None, std::size_t valueBytes = sizeof(double),
                          double distinctMetrics = -1.0) {
  double padded = 1.0;
  for (int a = 0; a < N; ++a) padded *= static_cast<double>(geometry.extent(a) + (geometry.periodic(a) ? 4 : 2));
  const double cells = static_cast<double>(geometry.cellCount());
  double bytes = 2.0 * static_cast<double>(valueBytes) * cells + info.traits.scratchBytesPerCell * padded;
  if (metric != MetricBytes::None) bytes += metricSchemeBytes<N>(cells, distinctMetrics < 0.0 ? cells : distinctMetrics);
  if (metric == MetricBytes::WithGrid) bytes += static_cast<double>(sizeof(engine::SymMatrix<N>)) * cells;
  return bytes;
}

/// The arrival field and report of a solve.
template <engine::FieldGrid GridT>
struct Solution {
  GridT arrival;
  SolveReport report;
};

/// @brief Solves @p problem with the registered solver @p solverName.
///
/// The stateful alternative, for repeated solves without re-creating the
/// solver: `auto s = Registry::global().create<GridT>(name, params); s->solve(p, arrival);`
/// @throw eikon::InvalidArgument as Registry::create and EikonalSolver::solve;
///        eikon::ResourceError if a dense solve's estimate (estimateSolveBytes,
///        less the speed grid that exists already; with a metric, its
///        stencils' scratch) exceeds the memory available.
template <engine::FieldGrid GridT>
Solution<GridT> solve(const Problem<GridT>& problem, std::string_view solverName = "fmm",
                      const ParamSet& params = {}, const SolveOptions& options = {}) {
  auto solver = Registry::global().create<GridT>(solverName, params);
  if constexpr (requires { problem.speed().data(); }) {
    const auto& g = problem.speed().geometry();
    const MetricBytes metric = problem.metric() != nullptr ? MetricBytes::Scheme : MetricBytes::None;
    const double distinct = problem.metric() != nullptr ? distinctMetricsBound(*problem.metric()) : -1.0;
    constexpr std::size_t valueBytes = sizeof(typename GridT::value_type);
    engine::checkAllocation(estimateSolveBytes(solver->info(), g, metric, valueBytes, distinct) -
                                static_cast<double>(valueBytes) * static_cast<double>(g.cellCount()),
                            "a " + std::string(solverName) + " solve on the " + engine::shapeString<GridT::dims>(g.shape()) +
                                " grid (arrival and the solver's scratch)");
  }
  GridT arrival(problem.layout(), std::numeric_limits<typename GridT::value_type>::infinity());
  const SolveReport report = solver->solve(problem, arrival, options);
  return Solution<GridT>{std::move(arrival), report};
}

/// The arrival field, the extension and the reports of solveExtended.
template <engine::FieldGrid GridT>
struct ExtendedSolution {
  GridT arrival;
  GridT extension;
  SolveReport report;
  ExtensionReport extensionReport;
};

/// @brief Solves @p problem with the registered solver @p solverName, then
/// extends @p values from the sources along the characteristics of the
/// arrival (extendFromSources, at the solve's order: the `order` parameter,
/// 1 if none).
/// @param values the values at the source cells (the others are ignored);
///        becomes the extension.
/// @throw eikon::InvalidArgument as solve() and extendFromSources;
///        eikon::ResourceError as solve(), the extension's scratch counted.
template <engine::FieldGrid GridT>
ExtendedSolution<GridT> solveExtended(const Problem<GridT>& problem, GridT values, std::string_view solverName = "fmm",
                                      const ParamSet& params = {}, const SolveOptions& options = {}) {
  auto solver = Registry::global().create<GridT>(solverName, params);
  const int order = params.has("order") ? static_cast<int>(params.getInt("order", 1, 1, 2)) : 1;
  checkExtensionInput(problem, values);
  if constexpr (requires { problem.speed().data(); }) {
    const auto& g = problem.speed().geometry();
    const double cells = static_cast<double>(g.cellCount());
    constexpr std::size_t valueBytes = sizeof(typename GridT::value_type);
    engine::checkAllocation(estimateSolveBytes(solver->info(), g, MetricBytes::None, valueBytes) +
                                (extensionScratchBytesPerCell - static_cast<double>(valueBytes)) * cells,
                            "an extended " + std::string(solverName) + " solve on the " +
                                engine::shapeString<GridT::dims>(g.shape()) +
                                " grid (arrival, the solver's and the extension's scratch)");
  }
  GridT arrival(problem.layout(), std::numeric_limits<typename GridT::value_type>::infinity());
  const SolveReport report = solver->solve(problem, arrival, options);
  const ExtensionReport extended = extendFromSources(problem, arrival, values, order);
  return ExtendedSolution<GridT>{std::move(arrival), std::move(values), report, extended};
}

}  // namespace eikon::solvers
