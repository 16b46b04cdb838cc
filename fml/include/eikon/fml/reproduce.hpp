#pragma once
/// @file
/// @brief Reproductions: descending an arrival field from a start to its source.
///
/// Gómez et al. 2017, §3 and §4.2: a reproduction follows −∇T from any start;
/// since T is the arrival time of one wave from the goal, it has no local
/// minimum and every reachable start ends at the goal (global stability).
/// On a grid the gradient is only an approximation, so the descent here makes
/// that property hold by construction:
/// - steps follow the gradient of the multilinear interpolant of T, at most
///   half a cell long, and are accepted only if they lower the interpolated T
///   by a sufficient amount (Armijo's condition);
/// - where the gradient is unreliable (an unreached or obstacle cell among the
///   interpolation corners, a flat or kinked region, next to the source) the
///   path moves to the lowest of the 3^N neighbours of the lowest corner cell,
///   a cell with strictly smaller T, never crossing an obstacle cell.
/// Every step strictly lowers a potential that takes finitely many values on
/// the fallback moves and decreases by a fixed fraction of the step otherwise,
/// so the descent cannot loop or stall; a step bound only guards against an
/// arrival field that is not an upwind solution.
///
/// On a workspace with periodic axes the descent goes round them (the
/// interpolant, the neighbours and the straight-line checks wrap) and the
/// path is returned unwrapped: continuous, starting at the start as given,
/// each point the nearest image of the one before, so that it may leave an
/// axis' range by less than a period and crosses the seam without a jump;
/// GridGeometry::wrapWorld brings any of its points into range. Its length
/// and final distance are measured the same way.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_concept.hpp"
#include "eikon/engine/sym_matrix.hpp"

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

namespace eikon::fml {

enum class ReproductionStatus {
  Reached,           ///< the path ends at the goal
  Unreachable,       ///< the start's cell was never reached by the wave (T = +inf)
  InObstacle,        ///< the start lies in an obstacle cell (F = 0)
  OutsideWorkspace,  ///< the start is outside the grid
  StepLimit,         ///< the step bound ran out (the arrival field is not an upwind solution)
};

constexpr std::string_view toString(ReproductionStatus s) {
  switch (s) {
    case ReproductionStatus::Reached: return "reached";
    case ReproductionStatus::Unreachable: return "unreachable";
    case ReproductionStatus::InObstacle: return "in_obstacle";
    case ReproductionStatus::OutsideWorkspace: return "outside_workspace";
    case ReproductionStatus::StepLimit: return "step_limit";
  }
  return "unknown";
}

struct DescentOptions {
  double stepFraction = 0.5;    ///< largest step, in cells of the smallest spacing (0, 0.5]
  double goalTolerance = 0.0;   ///< world distance at which the goal counts as reached; 0: one cell
  std::int64_t maxSteps = 0;    ///< 0: derived from T(start), the largest speed and the grid size
  double maxSpeed = 0.0;        ///< largest F, if known (0: found by a pass over the speeds)
  /// With a metric: its largest condition number λmax/λmin over the cells,
  /// if known (0: found by a pass over the metric); bounds the steps.
  double metricCondition = 0.0;
};

/// A reproduced path in world coordinates.
template <int N>
struct Reproduction {
  ReproductionStatus status = ReproductionStatus::Unreachable;
  std::vector<engine::WorldPoint<N>> path;  ///< start first; ends exactly at the goal (an image of it, unwrapped) if reached
  std::int64_t steps = 0;                   ///< descent steps taken
  std::int64_t fallbacks = 0;               ///< steps that moved to a neighbour cell instead of along −∇T
  double length = 0.0;                      ///< polyline length of path
  /// Distance from the last descended point to the goal before the final snap (∞ if none).
  double finalDistance = std::numeric_limits<double>::infinity();
  bool reached() const { return status == ReproductionStatus::Reached; }
};

/// The metric grid of a descent on @p GridT: one SymMatrix a cell (solvers::Problem::MetricGrid).
template <engine::FieldGrid GridT>
using DescentMetric = typename GridT::template Rebind<engine::SymMatrix<GridT::dims>>;

/// @brief Descends @p arrival from @p start to @p goal (the arrival field's source).
/// @param arrival T from a solve whose only source is the cell nearest @p goal
///        (or an early-stopped part of it that contains the start's cell).
/// @param speed the speed that solve used; cells with F = 0 are obstacles.
/// @param metric the metric that solve used, if any: gradient steps then go
///        along −M⁻¹∇T (M of the cell nearest the point), the geodesic
///        direction of the Riemannian problem and a descent direction of T
///        (M is positive definite), with Armijo's condition on T's decrease
///        along it; the fallback also tries the cells of the scheme's stencil.
///        Every cell's M must pass solvers::metricDefect (as a solve checks).
///        Null: −∇T.
/// @throw eikon::InvalidArgument if the grids' geometries differ, an axis has
///        fewer than 2 cells, @p start or @p goal is not finite, or an option
///        is out of range. An unusable start is a status, not an error.
template <engine::FieldGrid GridT>
Reproduction<GridT::dims> descend(const GridT& arrival, const GridT& speed, const engine::WorldPoint<GridT::dims>& goal,
                                  const engine::WorldPoint<GridT::dims>& start, const DescentOptions& options = {},
                                  const DescentMetric<GridT>* metric = nullptr);

}  // namespace eikon::fml

#include "eikon/fml/detail/reproduce_impl.hpp"
