#pragma once
/// @file
/// @brief Copies of a field between storage schemes: dense ↔ tiled, and value casts.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/tiled_grid.hpp"

#include <optional>

namespace eikon::engine {

/// @brief Writes every cell's value of @p from into the same cell of @p to
/// (any grid kinds, same geometry; a borrowed DenseGrid fills its caller's memory).
/// Complexity: O(cells); dense to dense copies by index without coordinates.
template <class ToT, class FromT>
void copyValues(const FromT& from, ToT& to) {
  static_assert(ToT::dims == FromT::dims, "copyValues keeps the dimension");
  using V = typename ToT::value_type;
  const auto& layout = from.layout();
  if constexpr (isDenseGrid<ToT> && isDenseGrid<FromT>) {
    for (Index i = 0; i < from.size(); ++i) to[i] = static_cast<V>(from[i]);
  } else {
    layout.forEachIndex([&](Index i) { to.set(to.layout().indexOf(layout.cellOf(i)), static_cast<V>(from.get(i))); });
  }
}

/// @brief A grid of type @p ToT on @p from's geometry holding every cell's value
/// of @p from, cast to ToT's value type; the cells are matched by coordinates,
/// so any two index schemes (dense row-major, tiled) convert exactly.
///
/// A tiled target starts uniform at @p background, default the value of cell
/// (0, ..., 0) of @p from, and allocates only the tiles holding another value.
/// @tparam ToT the target grid type, of the same dimension as @p from.
/// @throw eikon::ResourceError if a dense target does not fit in memory.
/// Complexity: O(cells); dense to dense copies by index without coordinates.
template <class ToT, class FromT>
ToT convertGrid(const FromT& from, std::optional<typename ToT::value_type> background = std::nullopt) {
  static_assert(ToT::dims == FromT::dims, "convertGrid keeps the dimension");
  using V = typename ToT::value_type;
  const V initial = background ? *background : static_cast<V>(from.get(from.layout().indexOf(Coord<FromT::dims>{})));
  ToT to(from.geometry(), initial);
  copyValues(from, to);
  return to;
}

/// @brief @p grid as a DenseGrid: its values in C (row-major) order over the
/// cells, which is also the .npy layout. See convertGrid.
template <class GridT>
DenseGrid<typename GridT::value_type, GridT::dims> toDense(const GridT& grid) {
  return convertGrid<DenseGrid<typename GridT::value_type, GridT::dims>>(grid);
}

/// @brief @p grid as a TiledGrid (default tile size), uniform at the value of
/// its first cell, tiles allocated only where a value differs. See convertGrid.
template <class T, int N>
TiledGrid<T, N> toTiled(const DenseGrid<T, N>& grid) {
  return convertGrid<TiledGrid<T, N>>(grid);
}

}  // namespace eikon::engine
