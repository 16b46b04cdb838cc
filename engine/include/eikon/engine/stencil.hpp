#pragma once
/// @file
/// @brief Face-neighbour (2N) stencil over any layout, wrapping on periodic axes.

#include "eikon/engine/coord.hpp"

#include <cstdint>

namespace eikon::engine {

/// The index of @p cell with coordinate @p c on @p axis: a step across a
/// periodic border. Out of line and cold, so that the loops a step sits in
/// stay as small as without periodic axes (inlined, it kept GCC from
/// inlining the tiled march's gather; measurements in benchmarks/results/NOTES.md).
template <class LayoutT>
[[gnu::cold, gnu::noinline]] Index indexAcross(const LayoutT& layout, Coord<LayoutT::dims> cell, int axis,
                                               std::int64_t c) {
  cell[axis] = c;
  return layout.indexOf(cell);
}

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
  out = indexAcross(layout, cell, axis, c < 0 ? c + extent : c - extent);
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
/// forEachFaceNeighbour's step across a periodic border, out of line (see indexAcross).
template <class LayoutT, class FnT>
[[gnu::cold, gnu::noinline]] void visitAcross(const LayoutT& layout, const Coord<LayoutT::dims>& cell, int axis,
                                              int side, FnT& fn) {
  Coord<LayoutT::dims> nb = cell;
  nb[axis] = side < 0 ? layout.shape()[axis] - 1 : 0;
  fn(layout.indexOf(nb), nb, axis, side);
}

template <class LayoutT, class FnT>
[[gnu::always_inline]] inline void forEachFaceNeighbour(const LayoutT& layout, Index index, const Coord<LayoutT::dims>& cell, FnT&& fn) {
  constexpr int n = LayoutT::dims;
  const auto& shape = layout.shape();
  // Inside the grid as without periodic axes; the wrap only where a border stops the step.
  for (int a = 0; a < n; ++a) {
    if (cell[a] > 0) {
      Coord<n> nb = cell;
      --nb[a];
      fn(layout.step(index, cell, a, -1), nb, a, -1);
    } else if (layout.geometry().periodic(a)) [[unlikely]] {
      visitAcross(layout, cell, a, -1, fn);
    }
    if (cell[a] + 1 < shape[a]) {
      Coord<n> nb = cell;
      ++nb[a];
      fn(layout.step(index, cell, a, +1), nb, a, +1);
    } else if (layout.geometry().periodic(a)) [[unlikely]] {
      visitAcross(layout, cell, a, +1, fn);
    }
  }
}

}  // namespace eikon::engine
