#pragma once
/// @file
/// @brief Per-cell state of the marching solvers (fmm, ufmm).

#include <cstdint>

namespace eikon::solvers {

/// One byte a cell, kept in a grid of the solver's own (scratch), never in the caller's grids.
enum class CellState : std::uint8_t {
  Far = 0,     ///< not reached
  Narrow = 1,  ///< queued with a tentative value
  Frozen = 2,  ///< accepted: final
  Fixed = 3,   ///< a source not yet accepted: queued, its value never recomputed
};

}  // namespace eikon::solvers
