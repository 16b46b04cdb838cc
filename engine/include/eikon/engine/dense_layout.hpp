#pragma once
/// @file
/// @brief Row-major (C order) mapping between cells and linear indices.

#include "eikon/engine/grid_geometry.hpp"

namespace eikon::engine {

/// @brief Row-major index scheme of a dense grid: the last axis varies fastest,
/// so index = Σ cell[a]·stride[a] with precomputed strides (the layout NumPy
/// calls C order, axis 0 = first grid axis).
///
/// A layout is the part of a grid solvers need to walk it: index ↔ cell, and
/// the index of a face neighbour. Tiled grids supply the same operations with
/// a different scheme, so solver templates work on both unchanged.
template <int N>
class DenseLayout {
 public:
  static constexpr int dims = N;

  explicit DenseLayout(const GridGeometry<N>& geometry) : geometry_(geometry) {
    Index stride = 1;
    for (int a = N - 1; a >= 0; --a) {
      strides_[a] = stride;
      stride *= geometry_.shape()[a];
    }
  }

  const GridGeometry<N>& geometry() const { return geometry_; }
  const Coord<N>& shape() const { return geometry_.shape(); }
  const Coord<N>& strides() const { return strides_; }

  /// Number of index slots; for a dense layout, the number of cells.
  Index indexSpace() const { return geometry_.cellCount(); }

  /// Calls fn(index) for every cell (the same loop a tiled layout offers).
  template <class FnT>
  void forEachIndex(FnT&& fn) const {
    const Index n = indexSpace();
    for (Index i = 0; i < n; ++i) fn(i);
  }

  /// @pre geometry().contains(cell)
  Index indexOf(const Coord<N>& cell) const {
    Index i = 0;
    for (int a = 0; a < N; ++a) i += cell[a] * strides_[a];
    return i;
  }

  /// @pre 0 <= index < indexSpace()
  Coord<N> cellOf(Index index) const {
    Coord<N> cell;
    for (int a = 0; a < N - 1; ++a) {
      cell[a] = index / strides_[a];
      index -= cell[a] * strides_[a];
    }
    cell[N - 1] = index;
    return cell;
  }

  /// Index of the face neighbour of @p index (at @p cell) one step along
  /// @p axis in direction @p side (-1 or +1).
  /// @pre the neighbour lies inside the grid; callers check with the cell.
  Index step(Index index, const Coord<N>& /*cell*/, int axis, int side) const {
    return index + side * strides_[axis];
  }

  friend bool operator==(const DenseLayout& x, const DenseLayout& y) {
    return x.geometry_ == y.geometry_;
  }

 private:
  GridGeometry<N> geometry_;
  Coord<N> strides_{};
};

}  // namespace eikon::engine
