#pragma once
/// @file
/// @brief Block-hyperplane orderings for parallel Gauss–Seidel sweeps.
///
/// Detrixhe, Gibou, Min, "A parallel fast sweeping method for the Eikonal
/// equation", J. Comput. Phys. 237, 2013: in each of the 2^N sweep directions,
/// cells on one hyperplane Σ c_a = k (in the direction's flipped coordinates)
/// share no face, so they can be updated at once, and the result is the serial
/// hyperplane-ordered sweep's. Here the unit is a block of cells rather than a
/// cell, so that one barrier serves a block-hyperplane instead of each cell
/// hyperplane: blocks whose block coordinates have the same sum share no face
/// either, each block is swept serially in the sweep's direction, and the
/// field is the same whatever the number of threads.

#include "eikon/engine/coord.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace eikon::solvers {

/// @brief The blocks of a grid, grouped by block-hyperplane.
template <int N>
class BlockSweepPlan {
 public:
  /// @param shape grid extents; @param side cells per block along every axis (≥ 1).
  /// @param diagonals whether a cell's update reads its diagonal neighbours
  ///        too (every cell at |offset|∞ = 1): then the hyperplanes are
  ///        Σ 2^a c_a = k, which no two blocks sharing a corner have in common
  ///        (a sum of ±2^a over some axes is never 0), and a block's predecessors
  ///        in the sweep's direction still come in earlier hyperplanes.
  BlockSweepPlan(const engine::Coord<N>& shape, std::int64_t side, bool diagonals = false)
      : shape_(shape), side_(side) {
    std::int64_t planes = 1;
    engine::Coord<N> weight;
    for (int a = 0; a < N; ++a) {
      weight[a] = diagonals ? std::int64_t{1} << a : 1;
      blocks_[a] = (shape[a] + side - 1) / side;
      planes += weight[a] * (blocks_[a] - 1);
    }
    hyperplanes_.resize(static_cast<std::size_t>(planes));
    engine::Coord<N> b{};
    while (true) {
      std::int64_t sum = 0;
      for (int a = 0; a < N; ++a) sum += weight[a] * b[a];
      hyperplanes_[static_cast<std::size_t>(sum)].push_back(b);
      int a = N - 1;
      while (a >= 0 && ++b[a] == blocks_[a]) b[a--] = 0;
      if (a < 0) break;
    }
  }

  /// @brief Whether, with `diagonals`, two blocks that touch only across a
  /// periodic border (axes marked in @p periodic) would share a hyperplane, so
  /// that a sweep would visit them at once: a block offset with components in
  /// {0, ±1, ±(B_a − 1)} (the last only on periodic axes) and Σ 2^a δ_a = 0.
  /// Happens for a few block counts only (3 along a periodic axis 0, say).
  static bool diagonalsMeetAcrossBorder(const engine::Coord<N>& shape, std::int64_t side,
                                        const std::array<bool, N>& periodic) {
    std::array<std::vector<std::int64_t>, N> steps;
    for (int a = 0; a < N; ++a) {
      const std::int64_t blocks = (shape[a] + side - 1) / side;
      steps[a] = {0, 1, -1};
      if (periodic[a] && blocks >= 2) {
        steps[a].push_back(blocks - 1);
        steps[a].push_back(1 - blocks);
      }
    }
    // Every combination of one step per axis, axis N−1 fastest.
    std::array<std::size_t, N> pick{};
    while (true) {
      std::int64_t sum = 0;
      bool zero = true;
      for (int a = 0; a < N; ++a) {
        const std::int64_t d = steps[a][pick[a]];
        sum += (std::int64_t{1} << a) * d;
        zero = zero && d == 0;
      }
      if (!zero && sum == 0) return true;
      int a = N - 1;
      while (a >= 0 && ++pick[a] == steps[a].size()) pick[a--] = 0;
      if (a < 0) return false;
    }
  }

  std::size_t hyperplaneCount() const { return hyperplanes_.size(); }
  /// Blocks with block-coordinate sum @p k (weighted with diagonals), for the unflipped direction.
  std::span<const engine::Coord<N>> hyperplane(std::size_t k) const { return hyperplanes_[k]; }
  const engine::Coord<N>& blocks() const { return blocks_; }
  std::int64_t side() const { return side_; }

  /// Block @p b seen from sweep direction @p direction (bit a set: axis a descending).
  engine::Coord<N> oriented(const engine::Coord<N>& b, unsigned direction) const {
    engine::Coord<N> out = b;
    for (int a = 0; a < N; ++a) {
      if ((direction >> a) & 1u) out[a] = blocks_[a] - 1 - b[a];
    }
    return out;
  }

  /// Calls fn(index, cell) for every cell of block @p b, in direction @p direction.
  template <class LayoutT, class FnT>
  void forEachCell(const LayoutT& layout, const engine::Coord<N>& b, unsigned direction, FnT&& fn) const {
    constexpr int inner = N - 1;
    forEachRow(layout, b, direction, [&](engine::Index i, engine::Coord<N> c, std::int64_t step, std::int64_t length) {
      for (std::int64_t k = 0;; ++k) {
        fn(i, c);
        if (k + 1 == length) break;
        i = layout.step(i, c, inner, static_cast<int>(step));
        c[inner] += step;
      }
    });
  }

  /// Calls fn(first index, first cell, step, length) for every row of block
  /// @p b along the last axis, in direction @p direction: the cells of a row
  /// are first + k·step (index and last coordinate alike), k < length. The
  /// rows come in the order forEachCell visits them.
  template <class LayoutT, class FnT>
  void forEachRow(const LayoutT& layout, const engine::Coord<N>& b, unsigned direction, FnT&& fn) const {
    engine::Coord<N> first, last, step;
    span(b, direction, first, last, step);
    constexpr int inner = N - 1;
    const std::int64_t length = (last[inner] - first[inner]) * step[inner] + 1;
    engine::Coord<N> c = first;
    while (true) {
      fn(layout.indexOf(c), c, step[inner], length);
      if (!advance(c, first, last, step, inner - 1)) break;
    }
  }

  /// Calls fn(first index, first cell, row step, rows, step, length) for
  /// every strip of block @p b: up to @p stripRows consecutive rows along the
  /// second-last axis (row k starts at first cell + k·row step on that axis),
  /// each row of @p length cells along the last axis in steps of @p step. The
  /// strips come in the order forEachRow visits their rows. A caller may
  /// visit a strip's cells by anti-diagonals (row k's cell m after row k-1's
  /// cell m and row k's cell m-1, a diagonal's rows in ascending order):
  /// every neighbour, face or diagonal, then comes in the same relative order
  /// as in forEachCell, so a Gauss–Seidel sweep gives the same bits, while
  /// the cells of one anti-diagonal are independent of each other's faces.
  template <class LayoutT, class FnT>
  void forEachStrip(const LayoutT& layout, const engine::Coord<N>& b, unsigned direction, std::int64_t stripRows,
                    FnT&& fn) const {
    static_assert(N >= 2);
    engine::Coord<N> first, last, step;
    span(b, direction, first, last, step);
    constexpr int inner = N - 1;
    constexpr int outer = N - 2;
    const std::int64_t length = (last[inner] - first[inner]) * step[inner] + 1;
    const std::int64_t rows = (last[outer] - first[outer]) * step[outer] + 1;
    engine::Coord<N> c = first;
    while (true) {
      for (std::int64_t r0 = 0; r0 < rows; r0 += stripRows) {
        engine::Coord<N> cs = c;
        cs[outer] = first[outer] + r0 * step[outer];
        fn(layout.indexOf(cs), cs, step[outer], std::min(stripRows, rows - r0), step[inner], length);
      }
      if (!advance(c, first, last, step, outer - 1)) break;
    }
  }

 private:
  // Steps c to the next cell over axes 0..top (top fastest) between first and
  // last; false once every one of them has passed its last cell.
  static bool advance(engine::Coord<N>& c, const engine::Coord<N>& first, const engine::Coord<N>& last,
                      const engine::Coord<N>& step, int top) {
    int a = top;
    while (a >= 0 && c[a] == last[a]) {
      c[a] = first[a];
      --a;
    }
    if (a < 0) return false;
    c[a] += step[a];
    return true;
  }

  // Block b's first and last cell and the step per axis, in direction's order.
  void span(const engine::Coord<N>& b, unsigned direction, engine::Coord<N>& first, engine::Coord<N>& last,
            engine::Coord<N>& step) const {
    for (int a = 0; a < N; ++a) {
      const std::int64_t lo = b[a] * side_;
      const std::int64_t hi = std::min(lo + side_, shape_[a]) - 1;
      const bool down = (direction >> a) & 1u;
      first[a] = down ? hi : lo;
      last[a] = down ? lo : hi;
      step[a] = down ? -1 : 1;
    }
  }

  engine::Coord<N> shape_;
  engine::Coord<N> blocks_{};
  std::int64_t side_;
  std::vector<std::vector<engine::Coord<N>>> hyperplanes_;
};

}  // namespace eikon::solvers
