#pragma once
/// @file
/// @brief Face-neighbour (2N) stencil over any layout, wrapping on periodic axes.

#include "eikon/engine/coord.hpp"

#include <cstdint>

namespace eikon::engine {

/// @brief The cell @p steps (1 or 2) cells from @p cell along @p axis at
/// @p side (-1 or +1): its index in @p out, its coordinate in @p nb, and true;
/// false where that leaves the grid across a border that is not periodic. On
/// a periodic axis the step wraps (the geometry's extent there is at least 3).
/// Inside the grid it costs the layout's step(s); only a wrap converts a cell.
/// @param layout a DenseLayout, a TiledLayout or any layout with the same interface.
template <class LayoutT>
[[gnu::always_inline]] inline bool axisNeighbour(const LayoutT& layout, Index index, const Coord<LayoutT::dims>& cell,
                                                 int axis, int side, int steps, Index& out, Coord<LayoutT::dims>& nb) {
  const std::int64_t extent = layout.shape()[axis];
  const std::int64_t c = cell[axis] + steps * side;
  nb = cell;
  if (c >= 0 && c < extent) [[likely]] {
    out = layout.step(index, cell, axis, side);
    if (steps == 2) {
      nb[axis] += side;
      out = layout.step(out, nb, axis, side);
    }
    nb[axis] = c;
    return true;
  }
  if (!layout.geometry().periodic(axis)) return false;
  nb[axis] = c < 0 ? c + extent : c - extent;
  out = layout.indexOf(nb);
  return true;
}

/// @brief Calls `fn(neighbourIndex, neighbourCell, axis, side)` for each of the
/// up to 2N face neighbours of @p cell: those inside the grid, and across the
/// border of a periodic axis the cell on the other side (axisNeighbour).
/// @param layout a DenseLayout or any layout with the same interface.
/// @param index, cell the centre cell, given both ways so that no division is needed.
template <class LayoutT, class FnT>
inline void forEachFaceNeighbour(const LayoutT& layout, Index index, const Coord<LayoutT::dims>& cell, FnT&& fn) {
  constexpr int n = LayoutT::dims;
  for (int a = 0; a < n; ++a) {
    for (const int side : {-1, +1}) {
      Index j = 0;
      Coord<n> nb;
      if (axisNeighbour(layout, index, cell, a, side, 1, j, nb)) fn(j, nb, a, side);
    }
  }
}

}  // namespace eikon::engine
