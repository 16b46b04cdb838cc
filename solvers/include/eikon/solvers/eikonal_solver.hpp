#pragma once
/// @file
/// @brief The interface every Eikonal solver implements.

#include "eikon/solvers/problem.hpp"
#include "eikon/solvers/solve_report.hpp"
#include "eikon/solvers/solver_traits.hpp"

#include <omp.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace eikon::solvers {

/// The most threads a solve may ask for: far above the cores of any machine
/// eikon is meant for, low enough that the OpenMP runtime can always start them.
inline constexpr int maxThreads = 256;

/// @brief The one check of a thread count (0: the OpenMP default), shared by
/// the solvers, FML and the command line.
/// @param what names the value's origin ("--threads", "thread count").
/// @throw eikon::InvalidArgument unless 0 <= threads <= maxThreads.
inline int checkThreads(std::int64_t threads, std::string_view what = "thread count") {
  return static_cast<int>(engine::requireInRange(threads, 0, maxThreads, what));
}

/// How far a running solve has come, as its observer sees it.
struct SolveProgress {
  std::int64_t acceptedCells = 0;  ///< cells with their final value so far (marching solvers; 0 for the others)
  std::int64_t iterations = 0;     ///< sweeps (fsm, lsm), iterations (fim), buckets emptied (pufmm); 0 for fmm, ufmm
  std::int64_t passableCells = 0;  ///< cells the solve may reach
  double seconds = 0.0;            ///< since solve() was called
};

/// @brief Watches a solve: progress reports and a cancel check (OMPL's
/// termination condition in spirit). The solver polls it from its own thread,
/// one call at a time, every `pollCells` accepted cells (fmm, ufmm), at bucket
/// ends once that many more cells are accepted (pufmm), or once per sweep or
/// iteration (fsm, lsm, fim): a poll is one virtual call, so it does not show
/// in a solve's time. A cancelled solve ends with SolveStatus::Cancelled.
class SolveObserver {
 public:
  /// Accepted cells between two polls of a marching solver.
  static constexpr std::int64_t pollCells = 1 << 14;

  virtual ~SolveObserver() = default;
  /// Called at every poll; the default does nothing.
  virtual void progress(const SolveProgress& /*progress*/) {}
  /// Whether the solve should stop at this poll; the default never does.
  virtual bool cancelled() { return false; }
};

/// Run-time options of one solve.
struct SolveOptions {
  /// Threads for parallel solvers, 0 to maxThreads; 0 = the OpenMP default. Serial solvers ignore it.
  int threads = 0;
  /// Polled for progress and cancellation during the solve; none when null. Not owned.
  SolveObserver* observer = nullptr;
};

/// What the interface hands a solver's doSolve, once the common checks are done.
struct SolveContext {
  ProblemStats stats;                            ///< from validateProblem
  std::chrono::steady_clock::time_point start;   ///< when solve() was called (for time budgets)
  int threads = 1;                               ///< resolved thread count (1 for serial solvers)
  SolveObserver* observer = nullptr;             ///< SolveOptions::observer

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// One poll of the observer: reports progress, then tells whether to stop.
  /// False without an observer.
  bool pollCancelled(std::int64_t acceptedCells, std::int64_t iterations) const {
    if (observer == nullptr) return false;
    observer->progress({acceptedCells, iterations, stats.passable, elapsed()});
    return observer->cancelled();
  }
};

/// @brief An Eikonal solver for grids of type @p GridT.
///
/// Created configured (parameters are fixed at creation, see Registry), then
/// solved any number of times. solve() is the one virtual dispatch per solve:
/// it makes the checks every solver shares and calls the solver's doSolve,
/// whose cell loops are concrete templates. Solvers own their scratch and are
/// not copyable. One solver object runs one solve at a time; create one per
/// thread for concurrent solves.
template <engine::FieldGrid GridT>
class EikonalSolver {
 public:
  using GridType = GridT;

  EikonalSolver() = default;
  EikonalSolver(const EikonalSolver&) = delete;
  EikonalSolver& operator=(const EikonalSolver&) = delete;
  virtual ~EikonalSolver() = default;

  virtual const SolverInfo& info() const = 0;
  std::string_view name() const { return info().name; }
  const SolverTraits& traits() const { return info().traits; }

  /// @brief Solves @p problem into @p arrival.
  /// @param arrival overwritten: final arrival times; +inf where a cell is an
  ///        obstacle, unreachable, or not accepted before a stop condition fired
  ///        (so every finite value is final; sources keep their values).
  /// @param options thread count for parallel solvers, observer.
  /// @return how the solve ended (SolveReport); `seconds` covers the checks too.
  /// @throw eikon::InvalidArgument for bad speeds, sources or targets on
  ///        obstacles, a mismatched or aliased arrival grid (validateProblem), a
  ///        thread count outside [0, maxThreads], stop conditions a solver without
  ///        `earlyStop` cannot honour, a metric given to a solver without
  ///        `riemannian` or in more dimensions than its `riemannianDims` (naming
  ///        those that solve it), a grid with a periodic axis
  ///        given to a solver without `periodic` (naming those with it), or a metric outside the
  ///        supported range (metricDefect, naming the cell).
  SolveReport solve(const Problem<GridT>& problem, GridT& arrival, const SolveOptions& options = {}) {
    SolveContext context{{}, std::chrono::steady_clock::now(), 1, options.observer};
    checkThreads(options.threads);
    if (!traits().earlyStop) rejectStopConditions(problem, name());
    if (problem.metric() != nullptr && !solvesMetricIn(traits(), GridT::dims)) {
      throw InvalidArgument("solver " + metricRefusal(info(), GridT::dims));
    }
    if (problem.speed().layout().geometry().anyPeriodic() && !traits().periodic) {
      throw InvalidArgument("solver '" + std::string(name()) +
                            "' does not wrap around periodic axes; solvers that do: " +
                            solverNamesWith(&SolverTraits::periodic));
    }
    if (traits().parallel) context.threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    context.stats = validateProblem(problem, arrival, context.threads);
    constexpr auto inf = std::numeric_limits<typename GridT::value_type>::infinity();
    if constexpr (requires { arrival.data(); }) {
      // As much memory as a sweep writes: in parallel where the solver is.
      auto* t = arrival.data();
      const engine::Index total = arrival.layout().indexSpace();
#pragma omp parallel for num_threads(context.threads) schedule(static)
      for (engine::Index i = 0; i < total; ++i) t[i] = inf;
    } else {
      arrival.fill(inf);
    }
    SolveReport report;
    if (problem.sources().empty()) {
      report.status = SolveStatus::NoSources;
      report.unreachableCells = context.stats.passable;
    } else {
      seedSources(problem, arrival);
      report = doSolve(problem, arrival, context);
      settleStatus(report, context.stats.passable);
    }
    if (report.solver.empty()) {
      report.solver = name();
      report.threads = context.threads;
    }
    report.seconds = context.elapsed();
    return report;
  }

 protected:
  /// @brief For a solver that hands its solve to another (`auto`): runs
  /// @p other's doSolve on the problem solve() has checked and seeded, with
  /// the threads @p other's traits allow; the report names @p other.
  /// @pre @p other honours the problem (stop conditions, metric, periodic axes).
  static SolveReport delegateSolve(EikonalSolver& other, const Problem<GridT>& problem, GridT& arrival,
                                   const SolveContext& context) {
    SolveContext own = context;
    if (!other.traits().parallel) own.threads = 1;
    SolveReport report = other.doSolve(problem, arrival, own);
    report.solver = other.name();
    report.threads = own.threads;
    return report;
  }

  /// @brief The solver's own work.
  /// @pre @p problem is valid and has sources; @p arrival matches its layout
  ///      and holds +inf everywhere but at the sources, which hold their values
  ///      (the smallest where a cell is given twice); stop conditions are set
  ///      only if traits().earlyStop.
  /// @return `acceptedCells` (cells holding a final value, the sources
  ///      included), `stopReason`, `iterations`, `updates`, `peakBytes`;
  ///      solve() derives `status` and `unreachableCells` from them.
  virtual SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) = 0;

 private:
  // Sources are Dirichlet data, written once here for every solver.
  static void seedSources(const Problem<GridT>& problem, GridT& arrival) {
    using Value = typename GridT::value_type;
    for (const Source& s : problem.sources()) {
      const double held = static_cast<double>(arrival.get(s.index));
      if (s.value < held) arrival.set(s.index, static_cast<Value>(s.value));
    }
  }

  static void settleStatus(SolveReport& report, std::int64_t passable) {
    if (report.stopReason == StopReason::Cancelled) {
      report.status = SolveStatus::Cancelled;
      report.unreachableCells = 0;
      return;
    }
    if (report.stopReason != StopReason::None) {
      report.status = SolveStatus::StoppedEarly;
      report.unreachableCells = 0;
      return;
    }
    report.unreachableCells = passable - report.acceptedCells;
    report.status = report.unreachableCells > 0 ? SolveStatus::Unreachable : SolveStatus::Converged;
  }
};

}  // namespace eikon::solvers
