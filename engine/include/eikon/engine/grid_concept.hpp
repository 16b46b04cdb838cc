#pragma once
/// @file
/// @brief The concept solver templates are written against.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/grid_geometry.hpp"

#include <concepts>
#include <cstdint>

namespace eikon::engine {

/// @brief What a solver needs of a grid: a layout (index ↔ cell, face
/// neighbours), value access by index, fill, and `Rebind<U>` to allocate
/// scratch fields of another type with the same layout. DenseGrid satisfies it;
/// tiled grids satisfy it with a tiled layout.
template <class G>
concept Grid = requires(const G& g, G& mg, Index i, const typename G::value_type& v) {
  typename G::value_type;
  typename G::LayoutType;
  typename G::template Rebind<std::uint8_t>;
  { G::dims } -> std::convertible_to<int>;
  { g.layout() } -> std::convertible_to<const typename G::LayoutType&>;
  { g.geometry() } -> std::convertible_to<const GridGeometry<G::dims>&>;
  { g.get(i) } -> std::convertible_to<typename G::value_type>;
  mg.set(i, v);
  mg.fill(v);
};

/// A grid of floating-point values: what speed and arrival fields are.
template <class G>
concept FieldGrid = Grid<G> && std::floating_point<typename G::value_type>;

}  // namespace eikon::engine
