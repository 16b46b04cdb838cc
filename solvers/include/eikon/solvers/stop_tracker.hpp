#pragma once
/// @file
/// @brief Target and time-budget bookkeeping shared by the marching solvers.

#include "eikon/solvers/eikonal_solver.hpp"

#include <algorithm>
#include <vector>

namespace eikon::solvers {

/// @brief Tells a marching solver, cell by accepted cell, whether a stop
/// condition has fired or the observer cancelled the solve. Targets are looked
/// up in a sorted list; the clock is read once every 512 accepted cells, the
/// observer polled every SolveObserver::pollCells, so the check costs next to nothing.
class StopTracker {
 public:
  /// @param keyOf maps a target's grid index to the key the solver accepts cells by.
  template <class KeyFnT>
  StopTracker(const StopCondition& stop, const SolveContext& context, KeyFnT&& keyOf)
      : budget_(stop.timeBudgetSeconds), context_(&context) {
    targets_.reserve(stop.targets.size());
    for (const Index t : stop.targets) targets_.push_back(keyOf(t));
    std::sort(targets_.begin(), targets_.end());
    targets_.erase(std::unique(targets_.begin(), targets_.end()), targets_.end());
    left_ = targets_.size();
  }

  /// @param index the key of the cell just accepted; @param accepted cells accepted so far.
  /// @return the reason to stop now, or StopReason::None.
  StopReason onAccepted(Index index, std::int64_t accepted) {
    if (left_ > 0 && std::binary_search(targets_.begin(), targets_.end(), index) && --left_ == 0) {
      return StopReason::TargetReached;
    }
    if (budget_ && (accepted & 511) == 0 && context_->elapsed() > *budget_) return StopReason::TimeBudget;
    if ((accepted & (SolveObserver::pollCells - 1)) == 0 && context_->pollCancelled(accepted, 0)) {
      return StopReason::Cancelled;
    }
    return StopReason::None;
  }

 private:
  std::vector<Index> targets_;
  std::size_t left_ = 0;
  std::optional<double> budget_;
  const SolveContext* context_;
};

}  // namespace eikon::solvers
