#pragma once
/// @file
/// @brief Face-neighbour (2N) stencil over any layout.

#include "eikon/engine/coord.hpp"

namespace eikon::engine {

/// @brief Calls `fn(neighbourIndex, neighbourCell, axis, side)` for each of the
/// up to 2N face neighbours of @p cell that lie inside the grid. It never wraps
/// around a border: a cell on the last column has no neighbour at +1.
/// @param layout a DenseLayout or any layout with the same interface.
/// @param index, cell the centre cell, given both ways so that no division is needed.
template <class LayoutT, class FnT>
inline void forEachFaceNeighbour(const LayoutT& layout, Index index,
                                 const Coord<LayoutT::dims>& cell, FnT&& fn) {
  constexpr int n = LayoutT::dims;
  const auto& shape = layout.shape();
  for (int a = 0; a < n; ++a) {
    if (cell[a] > 0) {
      Coord<n> nb = cell;
      --nb[a];
      fn(layout.step(index, cell, a, -1), nb, a, -1);
    }
    if (cell[a] + 1 < shape[a]) {
      Coord<n> nb = cell;
      ++nb[a];
      fn(layout.step(index, cell, a, +1), nb, a, +1);
    }
  }
}

}  // namespace eikon::engine
