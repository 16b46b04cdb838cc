#pragma once
/// @file
/// @brief Synthetic speed fields, shared by `eikon solve --speed` and the benchmark scenarios.

#include "eikon/engine/dense_grid.hpp"

#include <cstdint>

namespace eikon::engine {

/// Square tiles of @p period cells alternating @p low / @p high (parity of Σ floor(c_a / period)).
/// @throw eikon::InvalidArgument if period < 1 or a value is not finite.
template <int N>
void fillChecker(DenseGrid<double, N>& speed, std::int64_t period, double low, double high);

/// Independent uniform values in [low, high] per cell from mt19937_64(seed), mapped
/// to doubles by this function (not by std::uniform_real_distribution, whose
/// output differs between standard libraries), so a seed means the same field everywhere.
/// @throw eikon::InvalidArgument unless low <= high, both finite.
template <int N>
void fillRandom(DenseGrid<double, N>& speed, double low, double high, std::uint64_t seed);

/// F = 1 + 0.5 ∏_a sin(2π c_a / n_a).
template <int N>
void fillSine(DenseGrid<double, N>& speed);

/// K one-cell walls (F = 0) across axis 1 at c_1 = w·n_1/(K+1), w = 1..K, each
/// open over n_0/8 cells (at least 1) at alternating ends of axis 0.
/// @throw eikon::InvalidArgument if K < 0 or the walls do not fit (K ≥ n_1 / 2).
template <int N>
void addWalls(DenseGrid<double, N>& speed, std::int64_t walls);

/// A perfect maze (depth-first backtracking from mt19937_64(seed)) of corridors
/// @p corridor cells wide with walls as thick, F = 1 in corridors and 0 in walls,
/// like a robot's occupancy map; every free cell is reachable from every other.
/// Cell (corridor/2, corridor/2) is always free.
/// @throw eikon::InvalidArgument if the grid holds fewer than 2x2 maze rooms.
void fillMaze(DenseGrid<double, 2>& speed, std::int64_t corridor, std::uint64_t seed);

}  // namespace eikon::engine
