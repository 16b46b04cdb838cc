#pragma once
/// @file
/// @brief How a solve ended and what it did.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace eikon::solvers {

/// How a solve ended. Bad input is an exception, not a status.
enum class SolveStatus {
  Converged,     ///< every passable cell has its final arrival time
  StoppedEarly,  ///< a stop condition ended the solve (see StopReason)
  NoSources,     ///< the problem had no source; every cell is +inf
  Unreachable,   ///< converged, but some passable cells cannot be reached (they stay +inf)
  Cancelled,     ///< the observer cancelled it (SolveObserver): marching solvers keep their
                 ///< final values only, as for a stop condition; fsm, lsm, fim leave upper bounds
};

/// Which stop condition ended a solve early.
enum class StopReason {
  None,          ///< no stop condition fired
  TargetReached, ///< every requested target cell was accepted
  TimeBudget,    ///< the time budget ran out
  ArrivalLimit,  ///< the front passed the arrival limit
  Cancelled,     ///< SolveObserver::cancelled() said so
};

/// @brief What a solve did. Every solver fills every field.
struct SolveReport {
  SolveStatus status = SolveStatus::Converged;
  StopReason stopReason = StopReason::None;
  std::int64_t acceptedCells = 0;     ///< cells holding a final value at the end
  std::int64_t unreachableCells = 0;  ///< passable cells left at +inf by a converged solve
  std::int64_t iterations = 0;        ///< heap pops, stale ones included (fmm), buckets emptied (ufmm), sweeps (fsm, lsm)
  std::int64_t updates = 0;           ///< local upwind updates evaluated: work comparable across solvers
  double seconds = 0.0;               ///< wall time of the solve, validation included
  std::size_t peakBytes = 0;          ///< scratch the solver allocated at its peak (not the caller's grids)
  int threads = 1;                    ///< threads the solve ran with
  std::string solver;                 ///< the registered solver that did the work (auto: the one it chose)
  std::string choice;                 ///< why `auto` chose it (one sentence); empty for the other solvers
};

constexpr std::string_view toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::StoppedEarly: return "stopped_early";
    case SolveStatus::NoSources: return "no_sources";
    case SolveStatus::Unreachable: return "unreachable";
    case SolveStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

constexpr std::string_view toString(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::TargetReached: return "target_reached";
    case StopReason::TimeBudget: return "time_budget";
    case StopReason::ArrivalLimit: return "arrival_limit";
    case StopReason::Cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace eikon::solvers
