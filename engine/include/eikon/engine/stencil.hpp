#pragma once
/// @file
/// @brief Face-neighbour (2N) stencil over any layout, wrapping on periodic axes.

#include "eikon/engine/coord.hpp"

#include <cstdint>

namespace eikon::engine {

/// @brief The index, in @p out, of the cell @p steps (1 or 2) cells from
/// @p cell along @p axis at @p side (-1 or +1); false where that leaves the
/// grid across a border that is not periodic. On a periodic axis the step
/// wraps (the geometry's extent there is at least 3). Inside the grid it
/// costs one bounds test and the layout's step(s); only a wrap converts a cell.
/// @param layout a DenseLayout, a TiledLayout or any layout with the same interface.
template <class LayoutT>
[[gnu::always_inline]] inline bool axisStep(const LayoutT& layout, Index index, const Coord<LayoutT::dims>& cell,
                                            int axis, int side, int steps, Index& out) {
  const std::int64_t extent = layout.shape()[axis];
  const std::int64_t c = cell[axis] + steps * side;
  if (c >= 0 && c < extent) [[likely]] {
    out = layout.step(index, cell, axis, side);
    if (steps == 2) {
      Coord<LayoutT::dims> mid = cell;
      mid[axis] += side;
      out = layout.step(out, mid, axis, side);
    }
    return true;
  }
  if (!layout.geometry().periodic(axis)) return false;
  Coord<LayoutT::dims> wrapped = cell;
  wrapped[axis] = c < 0 ? c + extent : c - extent;
  out = layout.indexOf(wrapped);
  return true;
}

/// The coordinate of the neighbour axisStep found (@p cell moved by
/// @p steps · @p side along @p axis, wrapped on a periodic axis).
template <int N>
Coord<N> axisStepCell(const Coord<N>& cell, const Coord<N>& shape, int axis, int side, int steps) {
  Coord<N> nb = cell;
  nb[axis] += steps * side;
  if (nb[axis] < 0) nb[axis] += shape[axis];
  if (nb[axis] >= shape[axis]) nb[axis] -= shape[axis];
  return nb;
}

/// @brief Calls `fn(neighbourIndex, neighbourCell, axis, side)` for each of the
/// up to 2N face neighbours of @p cell: those inside the grid, and across the
/// border of a periodic axis the cell on the other side (axisStep).
/// @param layout a DenseLayout or any layout with the same interface.
/// @param index, cell the centre cell, given both ways so that no division is needed.
template <class LayoutT, class FnT>
inline void forEachFaceNeighbour(const LayoutT& layout, Index index, const Coord<LayoutT::dims>& cell, FnT&& fn) {
  constexpr int n = LayoutT::dims;
  for (int a = 0; a < n; ++a) {
    for (const int side : {-1, +1}) {
      Index j = 0;
      if (axisStep(layout, index, cell, a, side, 1, j)) fn(j, axisStepCell<n>(cell, layout.shape(), a, side, 1), a, side);
    }
  }
}

}  // namespace eikon::engine
