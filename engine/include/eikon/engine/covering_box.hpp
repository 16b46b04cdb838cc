#pragma once
/// @file
/// @brief The box of grid cells that holds a set of cells grown by some cells
/// per axis, and along a periodic axis the shortest arc that does.
///
/// Why arcs: a box that spans a periodic axis whole pays for the whole axis,
/// although a motion (a joint's demonstrated angles) often covers a short arc
/// of it. The distance transforms of a set of cells (forEachCellNear) and the
/// FML first wave run on such a box (distance_transform.hpp: an arc is
/// lo > hi, wrapping past the axis' last cell).

#include "eikon/engine/coord.hpp"
#include "eikon/engine/grid_geometry.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace eikon::engine {

/// @brief The shortest arc of a periodic axis of @p n cells that holds every
/// coordinate where @p occupied is true grown by @p grow cells each way: the
/// axis without its longest run of other coordinates. Sets lo and hi (hi < lo:
/// the arc wraps past n − 1 to 0); the whole axis (0, n − 1) if the grown
/// coordinates leave no gap. Cost O(n).
inline void coveringArc(const std::vector<char>& occupied, Index grow, Index& lo, Index& hi) {
  const Index n = static_cast<Index>(occupied.size());
  lo = 0;
  hi = n - 1;
  Index first = -1;
  for (Index q = 0; q < n && first < 0; ++q) {
    if (occupied[static_cast<std::size_t>(q)]) first = q;
  }
  if (first < 0) return;
  // The longest run of unoccupied coordinates, walked once round from the first occupied one.
  Index bestStart = 0, bestLength = 0, runStart = 0, run = 0;
  for (Index k = 1; k <= n; ++k) {
    const Index q = (first + k) % n;
    if (!occupied[static_cast<std::size_t>(q)]) {
      if (run++ == 0) runStart = q;
      continue;
    }
    if (run > bestLength) {
      bestLength = run;
      bestStart = runStart;
    }
    run = 0;
  }
  const Index gap = bestLength - 2 * grow;  // what remains of the run once both ends have grown into it
  if (gap < 1) return;
  lo = (bestStart + bestLength - grow) % n;  // the first cell after what remains of the run
  hi = ((bestStart + grow - 1) % n + n) % n;   // the last cell before it
}

/// @brief Collects cells (add) and gives the box that holds them grown
/// (grown): along an axis that is not periodic the bounding range grown and
/// clamped to the grid; along a periodic axis coveringArc of the coordinates
/// the cells take. Cost O(N) an added cell, plus O(extent) a periodic axis.
template <int N>
class CoveringBox {
 public:
  explicit CoveringBox(const GridGeometry<N>& g) : shape_(g.shape()) {
    lo_.fill(std::numeric_limits<Index>::max());
    hi_.fill(-1);
    for (int a = 0; a < N; ++a) {
      if (g.periodic(a)) occupied_[static_cast<std::size_t>(a)].assign(static_cast<std::size_t>(shape_[a]), 0);
    }
  }

  void add(const Coord<N>& c) {
    for (int a = 0; a < N; ++a) {
      lo_[a] = std::min(lo_[a], c[a]);
      hi_[a] = std::max(hi_[a], c[a]);
      auto& on = occupied_[static_cast<std::size_t>(a)];
      if (!on.empty()) on[static_cast<std::size_t>(c[a])] = 1;
    }
  }

  /// No cell was added.
  bool empty() const { return hi_[0] < 0; }

  /// @brief The box of the added cells grown by @p grow[a] cells along axis a
  /// (an arc, hi[a] < lo[a], where it wraps). Call only if !empty().
  void grown(const Coord<N>& grow, Coord<N>& lo, Coord<N>& hi) const {
    for (int a = 0; a < N; ++a) {
      const auto& on = occupied_[static_cast<std::size_t>(a)];
      if (!on.empty()) {
        coveringArc(on, grow[a], lo[a], hi[a]);
      } else {
        lo[a] = std::max<Index>(0, lo_[a] - grow[a]);
        hi[a] = std::min<Index>(shape_[a] - 1, hi_[a] + grow[a]);
      }
    }
  }

 private:
  Coord<N> shape_;
  Coord<N> lo_, hi_;
  std::array<std::vector<char>, N> occupied_;  // per periodic axis, the coordinates the cells take
};

/// @brief A box lo..hi of a grid's cells (an arc, hi[a] < lo[a], where it
/// wraps along a periodic axis) as a grid of its own: its geometry (the
/// grid's spacing, at the origin, periodic only along the axes it spans
/// whole) and the maps between the grid's cells and the box's. A wave over a
/// set of cells runs on such a box instead of the whole grid (the FML first
/// wave, the direction field): the same cells, without whole-grid passes.
template <int N>
class BoxFrame {
 public:
  BoxFrame(const GridGeometry<N>& g, const Coord<N>& lo, const Coord<N>& hi)
      : lo_(lo), shape_(g.shape()), geometry_(boxGeometry(g, lo, hi)) {}

  /// The box as a grid: extent hi − lo + 1 per axis (an arc: round the axis).
  const GridGeometry<N>& geometry() const { return geometry_; }

  /// The box's cell of the grid's cell @p c (meaningful where contains(c)).
  Coord<N> inBox(Coord<N> c) const {
    for (int a = 0; a < N; ++a) {
      c[a] -= lo_[a];
      if (c[a] < 0) c[a] += shape_[a];  // an arc past a periodic axis' last cell
    }
    return c;
  }
  /// Whether the grid's cell @p c lies in the box.
  bool contains(const Coord<N>& c) const {
    const Coord<N> b = inBox(c);
    for (int a = 0; a < N; ++a) {
      if (b[a] >= geometry_.extent(a)) return false;
    }
    return true;
  }
  /// The grid's cell of the box's cell @p b.
  Coord<N> inGrid(Coord<N> b) const {
    for (int a = 0; a < N; ++a) {
      b[a] += lo_[a];
      if (b[a] >= shape_[a]) b[a] -= shape_[a];
    }
    return b;
  }

 private:
  static GridGeometry<N> boxGeometry(const GridGeometry<N>& g, const Coord<N>& lo, const Coord<N>& hi) {
    Coord<N> extent;
    Periodicity<N> periodic{};
    for (int a = 0; a < N; ++a) {
      extent[a] = hi[a] - lo[a] + 1 + (hi[a] < lo[a] ? g.shape()[a] : 0);
      periodic[a] = g.periodic(a) && extent[a] == g.shape()[a];
    }
    return GridGeometry<N>(extent, g.spacing(), WorldPoint<N>::Zero(), periodic);
  }

  Coord<N> lo_;
  Coord<N> shape_;
  GridGeometry<N> geometry_;
};

}  // namespace eikon::engine
