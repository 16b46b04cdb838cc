#pragma once
/// @file
/// @brief Per-solver scratch grids, kept between solves.

#include <optional>

namespace eikon::solvers {

/// @brief A scratch grid a solver keeps between solves: reused while the
/// layout stays the same, so that a planner's repeated queries (and benchmark
/// repetitions) pay neither the allocation nor the first-touch page faults
/// again. One solver object runs one solve at a time (EikonalSolver), so no
/// locking is needed.
template <class GridT>
class Scratch {
 public:
  /// The grid for @p layout, every cell set to @p initial.
  GridT& get(const typename GridT::LayoutType& layout, const typename GridT::value_type& initial) {
    if (grid_ && grid_->layout() == layout) {
      grid_->fill(initial);
    } else {
      grid_.reset();  // release the old grid before allocating the new one
      grid_.emplace(layout, initial);
    }
    return *grid_;
  }

  /// The grid for @p layout with unspecified contents (for values always written before read).
  GridT& getUninitialised(const typename GridT::LayoutType& layout) {
    if (!(grid_ && grid_->layout() == layout)) {
      grid_.reset();
      grid_.emplace(layout, typename GridT::value_type{});
    }
    return *grid_;
  }

  std::size_t bytes() const { return grid_ ? grid_->bytes() : 0; }

 private:
  std::optional<GridT> grid_;
};

}  // namespace eikon::solvers
