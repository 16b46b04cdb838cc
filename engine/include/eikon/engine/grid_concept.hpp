#pragma once
/// @file
/// @brief The concept solver templates are written against.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/grid_geometry.hpp"

#include <concepts>
#include <cstdint>

namespace eikon::engine {

/// @brief What a solver needs of a layout: the index scheme and face steps.
template <class L>
concept Layout = requires(const L& l, Index i, const Coord<L::dims>& c) {
  { L::dims } -> std::convertible_to<int>;
  { l.geometry() } -> std::convertible_to<const GridGeometry<L::dims>&>;
  { l.shape() } -> std::convertible_to<const Coord<L::dims>&>;
  { l.indexSpace() } -> std::convertible_to<Index>;
  { l.indexOf(c) } -> std::convertible_to<Index>;
  { l.cellOf(i) } -> std::convertible_to<Coord<L::dims>>;
  { l.step(i, c, 0, 1) } -> std::convertible_to<Index>;
  { l == l } -> std::convertible_to<bool>;
};

/// @brief What a solver needs of a grid: a layout, construction from a layout
/// and an initial value, value access by index, fill, its size in bytes, and
/// `Rebind<U>` to allocate scratch fields of another type with the same layout.
/// DenseGrid satisfies it;
/// tiled grids satisfy it with a tiled layout.
template <class G>
concept Grid = Layout<typename G::LayoutType> &&
               std::constructible_from<G, const typename G::LayoutType&, const typename G::value_type&> &&
               requires(const G& g, G& mg, Index i, const typename G::value_type& v) {
  typename G::value_type;
  typename G::template Rebind<std::uint8_t>;
  { G::dims } -> std::convertible_to<int>;
  { g.layout() } -> std::convertible_to<const typename G::LayoutType&>;
  { g.geometry() } -> std::convertible_to<const GridGeometry<G::dims>&>;
  { g.get(i) } -> std::convertible_to<typename G::value_type>;
  { g.bytes() } -> std::convertible_to<std::size_t>;
  mg.set(i, v);
  mg.fill(v);
};

/// A grid of floating-point values: what speed and arrival fields are.
template <class G>
concept FieldGrid = Grid<G> && std::floating_point<typename G::value_type>;

}  // namespace eikon::engine
