#pragma once
/// @file
/// @brief The index scheme of a tiled grid: tiles of B^N cells, B a power of two.

#include "eikon/engine/grid_geometry.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace eikon::engine {

/// Tile side (log2) per dimension: 8² = 64, 8³ = 512 and 4⁴ = 256 cells a tile,
/// so a tile is a few kilobytes of doubles in every dimension.
template <int N>
inline constexpr int defaultTileLog2 = N == 4 ? 2 : 3;

/// @brief Cells grouped in tiles of side B = 2^Log2T: index = tile · B^N + offset
/// within the tile, tiles in row-major order, offsets row-major inside a tile.
///
/// Index maths are shifts and masks (OpenVDB's leaf nodes do the same). Border
/// tiles are partial: the index space includes their cells beyond the grid
/// (padding), which are never cells of the grid; loops over cells use
/// forEachIndex, which skips them, and face steps never lead into them.
///
/// @tparam N dimensions, 2 to 4.
/// @tparam Log2T log2 of the tile side, 1 to 6.
template <int N, int Log2T = defaultTileLog2<N>>
class TiledLayout {
  static_assert(Log2T >= 1 && Log2T <= 6, "tile sides are 2 to 64 cells");

 public:
  static constexpr int dims = N;
  static constexpr int log2Side = Log2T;
  static constexpr Index tileSide = Index(1) << Log2T;
  static constexpr Index mask = tileSide - 1;
  static constexpr int tileBits = Log2T * N;
  static constexpr Index tileCells = Index(1) << tileBits;

  explicit TiledLayout(const GridGeometry<N>& geometry) : geometry_(geometry) {
    Index stride = 1;
    for (int a = N - 1; a >= 0; --a) {
      tileShape_[a] = (geometry_.shape()[a] + mask) >> Log2T;
      tileStrides_[a] = stride;
      stride *= tileShape_[a];
      localShift_[a] = Log2T * (N - 1 - a);
    }
    tileCount_ = stride;
    if (tileCount_ > (std::numeric_limits<Index>::max() >> tileBits)) {
      throw InvalidArgument("grid " + shapeString<N>(geometry_.shape()) + " has more tiled cells than a 64-bit index can address");
    }
  }

  const GridGeometry<N>& geometry() const { return geometry_; }
  const Coord<N>& shape() const { return geometry_.shape(); }
  /// Tiles times cells per tile: border tiles' padding included.
  Index indexSpace() const { return tileCount_ << tileBits; }
  Index tileCount() const { return tileCount_; }
  const Coord<N>& tileShape() const { return tileShape_; }

  Index indexOf(const Coord<N>& cell) const {
    Index tile = 0, local = 0;
    for (int a = 0; a < N; ++a) {
      tile += (cell[a] >> Log2T) * tileStrides_[a];
      local |= (cell[a] & mask) << localShift_[a];
    }
    return (tile << tileBits) | local;
  }

  Coord<N> cellOf(Index index) const {
    Index tile = index >> tileBits;
    const Index local = index & (tileCells - 1);
    Coord<N> cell;
    for (int a = 0; a < N; ++a) {
      const Index t = tile / tileStrides_[a];
      tile -= t * tileStrides_[a];
      cell[a] = (t << Log2T) | ((local >> localShift_[a]) & mask);
    }
    return cell;
  }

  /// The index of @p cell's face neighbour along @p axis (side ±1); @p cell
  /// must be the cell of @p index and the neighbour inside the grid.
  Index step(Index index, const Coord<N>& cell, int axis, int side) const {
    const Index local = cell[axis] & mask;
    const Index unit = Index(1) << localShift_[axis];
    if (side > 0 ? local != mask : local != 0) return index + side * unit;
    // Across a tile face: the next tile along the axis, the local coordinate wrapped.
    return index + side * ((tileStrides_[axis] << tileBits) - mask * unit);
  }

  /// Calls fn(index) for every cell of the grid (not the padding), tile by tile.
  template <class FnT>
  void forEachIndex(FnT&& fn) const {
    for (Index t = 0; t < tileCount_; ++t) forEachIndexInTile(t, fn);
  }

  /// Calls fn(index) for every grid cell of tile @p t.
  template <class FnT>
  void forEachIndexInTile(Index t, FnT&& fn) const {
    Coord<N> lo, extent;
    Index rest = t;
    bool full = true;
    for (int a = 0; a < N; ++a) {
      const Index ta = rest / tileStrides_[a];
      rest -= ta * tileStrides_[a];
      lo[a] = ta << Log2T;
      extent[a] = std::min<Index>(tileSide, geometry_.shape()[a] - lo[a]);
      full = full && extent[a] == tileSide;
    }
    const Index base = t << tileBits;
    if (full) {
      for (Index l = 0; l < tileCells; ++l) fn(base + l);
      return;
    }
    Coord<N> c{};
    for (;;) {
      Index local = 0;
      for (int a = 0; a < N; ++a) local |= c[a] << localShift_[a];
      fn(base + local);
      int a = N - 1;
      while (a >= 0 && ++c[a] == extent[a]) c[a--] = 0;
      if (a < 0) break;
    }
  }

  friend bool operator==(const TiledLayout& x, const TiledLayout& y) { return x.geometry_ == y.geometry_; }

 private:
  GridGeometry<N> geometry_;
  Coord<N> tileShape_{};
  Coord<N> tileStrides_{};
  std::array<int, N> localShift_{};
  Index tileCount_ = 0;
};

}  // namespace eikon::engine
