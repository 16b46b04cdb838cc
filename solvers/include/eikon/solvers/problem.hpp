#pragma once
/// @file
/// @brief An Eikonal problem: speed field, sources, stop conditions.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/engine/grid_concept.hpp"
#include "eikon/engine/sym_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <string>
#include <type_traits>
#include <vector>

namespace eikon::solvers {

using engine::Index;

/// A cell with an initial arrival value.
struct Source {
  Index index = 0;
  double value = 0.0;
};

/// Supported speeds: 0 (an obstacle) or within [minimumSpeed, maximumSpeed].
/// With spacings in [engine::minSpacing, engine::maxSpacing] this keeps every
/// product the upwind update forms within [1e-200, 1e200] (see ranges.hpp).
inline constexpr double minimumSpeed = 1e-50;
inline constexpr double maximumSpeed = 1e50;
/// Supported source values: within ±maxSourceValue.
inline constexpr double maxSourceValue = 1e100;
/// A float field (a grid of float) holds magnitudes from 1.2e-38 to 3.4e38 to
/// about 7 digits. Its supported problems keep every arrival time within
/// ±maxFloatArrival and every cell crossing time h/F at least
/// minFloatCrossing, which leaves the updates' values normal floats with room
/// for the sums they form.
inline constexpr double maxFloatArrival = 1e30;
inline constexpr double minFloatCrossing = 1e-30;

/// @brief Conditions that end a solve before it converges. Solvers whose
/// traits say `earlyStop` honour them; the others throw if any is set.
struct StopCondition {
  /// Stop once every one of these cells has been accepted (final value).
  std::vector<Index> targets;
  /// Stop once this much wall time has passed (checked every few hundred cells or per sweep).
  std::optional<double> timeBudgetSeconds;
  /// Accept no cell whose arrival exceeds this value: a capped solve, as for a
  /// distance band of given width.
  std::optional<double> arrivalLimit;

  bool any() const { return !targets.empty() || timeBudgetSeconds || arrivalLimit; }
};

/// @brief The boundary-value problem |∇T(x)| F(x) = 1 on a grid, T = value at
/// the sources; with a metric, the Riemannian problem ∇Tᵀ M(x)⁻¹ ∇T = 1/F(x)².
///
/// Isotropic (no metric): a step dx costs |dx| / F. With a metric M (a
/// symmetric positive definite matrix per cell, setMetric) it costs
/// √(dxᵀ M dx) / F: F still scales the speed and F = 0 is still an obstacle,
/// so M = I is the isotropic problem and M = I/F² with F = 1 is too. Only
/// solvers whose traits say `riemannian` accept a metric.
///
/// Sources are Dirichlet data: every solver keeps their values as given and
/// computes the other cells from them, so a band of cells initialised with
/// exact values (as around an interface) stays exact. Where the values are
/// compatible (no source reached from another sooner than its own value) the
/// solution is T(x) = min over sources s of (value_s + geodesic travel time from
/// s to x). Cells with F = 0 are obstacles and are never entered.
///
/// The problem refers to the speed grid, it does not copy it: the grid must
/// outlive the problem.
///
/// @tparam GridT the grid type of the speed field (DenseGrid<double, N>, ...).
template <engine::FieldGrid GridT>
class Problem {
 public:
  static constexpr int dims = GridT::dims;
  using CoordType = engine::Coord<dims>;

  /// The metric field's grid: the speed grid's kind, one SymMatrix a cell.
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<dims>>;

  explicit Problem(const GridT& speed) : speed_(&speed) {}
  /// A problem refers to its speed grid: a temporary would dangle.
  explicit Problem(const GridT&& speed) = delete;

  const GridT& speed() const { return *speed_; }
  const typename GridT::LayoutType& layout() const { return speed_->layout(); }

  /// @brief Adds a source cell with initial arrival @p value.
  /// @throw eikon::InvalidArgument if @p cell is outside the grid or @p value
  ///        is not within ±maxSourceValue.
  Problem& addSource(const CoordType& cell, double value = 0.0) {
    requireInside(cell, "source");
    if (!(std::abs(value) <= maxSourceValue)) {
      engine::requireInRange(value, -maxSourceValue, maxSourceValue,
                             "the value of source " + engine::toString<dims>(cell));
    }
    sources_.push_back({layout().indexOf(cell), value});
    return *this;
  }

  std::span<const Source> sources() const { return sources_; }

  /// @brief Stop once @p cell is accepted (several calls: once all are).
  /// @throw eikon::InvalidArgument if @p cell is outside the grid.
  Problem& stopWhenAccepted(const CoordType& cell) {
    requireInside(cell, "stop target");
    stop_.targets.push_back(layout().indexOf(cell));
    return *this;
  }

  /// @throw eikon::InvalidArgument unless @p seconds is finite and > 0.
  Problem& setTimeBudget(double seconds) {
    if (!(std::isfinite(seconds) && seconds > 0.0)) {
      throw InvalidArgument("time budget must be a positive number of seconds, got " +
                            engine::exactString(seconds));
    }
    stop_.timeBudgetSeconds = seconds;
    return *this;
  }

  /// @throw eikon::InvalidArgument if @p limit is NaN.
  Problem& setArrivalLimit(double limit) {
    if (std::isnan(limit)) throw InvalidArgument("arrival limit is NaN");
    stop_.arrivalLimit = limit;
    return *this;
  }

  const StopCondition& stop() const { return stop_; }

  /// @brief Makes this a Riemannian problem with the metric @p metric (see
  /// the class comment; entries as engine::SymMatrix, checked when a solve
  /// starts: metricDefect in metric_stencil.hpp). Referred to, not copied.
  /// @throw eikon::InvalidArgument if its grid does not have the speed grid's layout.
  Problem& setMetric(const MetricGrid& metric) {
    if (!(metric.layout() == layout())) {
      throw InvalidArgument("metric grid " + engine::geometryString<dims>(metric.geometry()) +
                            " does not match the speed grid " + engine::geometryString<dims>(speed_->geometry()));
    }
    metric_ = &metric;
    return *this;
  }
  Problem& setMetric(const MetricGrid&& metric) = delete;
  /// The metric, or null for an isotropic problem.
  const MetricGrid* metric() const { return metric_; }

 private:
  void requireInside(const CoordType& cell, const char* what) const {
    if (!speed_->geometry().contains(cell)) {
      throw InvalidArgument(std::string(what) + " " + engine::toString<dims>(cell) +
                            " is outside the " + engine::shapeString<dims>(speed_->geometry().shape()) +
                            " grid");
    }
  }

  const GridT* speed_;
  const MetricGrid* metric_ = nullptr;
  std::vector<Source> sources_;
  StopCondition stop_;
};

/// What validateProblem learns about a problem in its one pass over the speeds.
struct ProblemStats {
  std::int64_t passable = 0;  ///< cells with F > 0
  double minSpeed = 0.0;      ///< smallest F over passable cells (0 if none)
  double maxSpeed = 0.0;      ///< largest F
  std::size_t distinctSources = 0;  ///< source cells, each counted once
};

/// @brief The range check of a float field's problem (maxFloatArrival,
/// minFloatCrossing), from validateProblem's @p stats. The bound on arrival
/// times is every passable cell crossed at the largest spacing and the
/// smallest speed, plus the largest source value: it holds for any path.
/// @throw eikon::InvalidArgument naming the bound and its terms, exactly.
template <engine::FieldGrid GridT>
void checkFloatRange(const Problem<GridT>& problem, const ProblemStats& stats) {
  if (stats.passable == 0) return;
  const auto& g = problem.speed().geometry();
  double hMin = std::numeric_limits<double>::infinity();
  double hMax = 0.0;
  for (int a = 0; a < GridT::dims; ++a) {
    hMin = std::min(hMin, g.spacing()[static_cast<std::size_t>(a)]);
    hMax = std::max(hMax, g.spacing()[static_cast<std::size_t>(a)]);
  }
  double largestSource = 0.0;
  for (const Source& s : problem.sources()) largestSource = std::max(largestSource, std::abs(s.value));
  const double bound = static_cast<double>(stats.passable) * hMax / stats.minSpeed + largestSource;
  // Said for every caller: this is raised by the library, the CLI and Python alike.
  const std::string advice =
      "; solve with double fields instead (double grids; --precision double on the command line, float64 arrays in "
      "Python)";
  if (!(bound <= maxFloatArrival)) {
    throw InvalidArgument("a float field cannot hold this problem's arrival times: they may reach " +
                          engine::exactString(bound) + " (" + std::to_string(stats.passable) +
                          " passable cells x largest spacing " + engine::exactString(hMax) + " / smallest speed " +
                          engine::exactString(stats.minSpeed) + " + largest |source value| " +
                          engine::exactString(largestSource) + "), above the float limit " +
                          engine::exactString(maxFloatArrival) + advice);
  }
  const double crossing = hMin / stats.maxSpeed;
  if (!(crossing >= minFloatCrossing)) {
    throw InvalidArgument("a float field cannot resolve this problem's cell crossing time " +
                          engine::exactString(crossing) + " (smallest spacing " + engine::exactString(hMin) +
                          " / largest speed " + engine::exactString(stats.maxSpeed) + "), below the float limit " +
                          engine::exactString(minFloatCrossing) + advice);
  }
}

/// @brief The checks every solver makes before it starts (EikonalSolver::solve
/// runs them for every solver).
/// @throw eikon::InvalidArgument if a speed is neither 0 nor within
///        [minimumSpeed, maximumSpeed] (naming the first such cell and its exact value), if a
///        source or stop target lies on an obstacle, or if @p arrival is the
///        speed grid itself or does not have its layout.
template <engine::FieldGrid GridT>
ProblemStats validateProblem(const Problem<GridT>& problem, const GridT& arrival, int threads = 1) {
  constexpr int n = GridT::dims;
  const GridT& speed = problem.speed();
  if (&arrival == &speed) {
    throw InvalidArgument("the arrival grid is the speed grid: a solve would overwrite its own input");
  }
  if (!(arrival.layout() == speed.layout())) {
    throw InvalidArgument("arrival grid " + engine::geometryString<n>(arrival.geometry()) +
                          " does not match the speed grid " + engine::geometryString<n>(speed.geometry()));
  }
  // One comparison on the common path; the reason is worked out only on failure.
  auto acceptable = [](double f) {
    return (f >= minimumSpeed && f <= maximumSpeed) || f == 0.0;
  };
  auto reject = [&](Index i, double f) {
    const std::string where = "speed at cell " + engine::toString<n>(speed.layout().cellOf(i));
    const std::string supported = "; supported speeds are 0 (an obstacle) and " +
                                  engine::rangeString(minimumSpeed, maximumSpeed);
    if (std::isnan(f)) throw InvalidArgument(where + " is NaN" + supported);
    if (f < 0) throw InvalidArgument(where + " is negative (" + engine::exactString(f) + ")" + supported);
    throw InvalidArgument(where + " is " + engine::exactString(f) + supported);
  };
  ProblemStats stats;
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  if constexpr (requires { speed.data(); }) {
    // Dense: every index is a cell; a parallel scan (it reads as much memory
    // as a sweep), reporting the first bad cell in index order like the serial one.
    const auto* f = speed.data();
    const Index total = speed.layout().indexSpace();
    Index firstBad = total;
    std::int64_t passable = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : passable) reduction(min : lo, firstBad) \
    reduction(max : hi)
    for (Index i = 0; i < total; ++i) {
      const double v = static_cast<double>(f[i]);
      if (!acceptable(v)) {
        firstBad = std::min(firstBad, i);
      } else if (v > 0.0) {
        ++passable;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (firstBad < total) reject(firstBad, static_cast<double>(f[firstBad]));
    stats.passable = passable;
  } else {
    speed.layout().forEachIndex([&](Index i) {
      const double f = static_cast<double>(speed.get(i));
      if (!acceptable(f)) reject(i, f);
      if (f > 0.0) {
        ++stats.passable;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
    });
  }
  std::vector<Index> sourceCells;
  sourceCells.reserve(problem.sources().size());
  for (const Source& s : problem.sources()) {
    if (!(speed.get(s.index) > 0)) {
      throw InvalidArgument("source " + engine::toString<n>(speed.layout().cellOf(s.index)) +
                            " lies on an obstacle (speed 0)");
    }
    sourceCells.push_back(s.index);
  }
  std::sort(sourceCells.begin(), sourceCells.end());
  stats.distinctSources =
      static_cast<std::size_t>(std::unique(sourceCells.begin(), sourceCells.end()) - sourceCells.begin());
  for (const Index t : problem.stop().targets) {
    if (!(speed.get(t) > 0)) {
      throw InvalidArgument("stop target " + engine::toString<n>(speed.layout().cellOf(t)) +
                            " lies on an obstacle (speed 0) and can never be reached");
    }
  }
  if (stats.passable > 0) {
    stats.minSpeed = lo;
    stats.maxSpeed = hi;
  }
  if constexpr (!std::is_same_v<typename GridT::value_type, double>) checkFloatRange(problem, stats);
  return stats;
}

/// @brief For solvers whose traits say `earlyStop = false`.
/// @throw eikon::InvalidArgument naming the solver if @p problem sets any stop condition.
template <engine::FieldGrid GridT>
void rejectStopConditions(const Problem<GridT>& problem, std::string_view solverName) {
  if (problem.stop().any()) {
    throw InvalidArgument("solver '" + std::string(solverName) +
                          "' does not support stop conditions (targets, time budget, arrival limit): "
                          "its values are final only once it converges; use fmm or another marching solver");
  }
}

}  // namespace eikon::solvers
