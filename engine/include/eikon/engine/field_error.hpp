#pragma once
/// @file
/// @brief The error of a computed arrival field against a reference: the exact
/// distance for uniform speed, or another field.

#include "eikon/engine/grid_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace eikon::engine {

/// How far a field is from its reference, in the field's units.
struct FieldError {
  double maxErr = 0.0;         ///< max |T - T_ref| over the compared cells
  double meanErr = 0.0;        ///< mean |T - T_ref| over the compared cells (0 if none)
  double maxOver = 0.0;        ///< max (T - T_ref), 0 if T is never above
  double maxUnder = 0.0;       ///< max (T_ref - T), 0 if T is never below
  std::int64_t compared = 0;   ///< cells where T is finite
  std::int64_t missed = 0;     ///< cells where T is infinite but T_ref finite (not reached)
};

/// @brief Compares @p field with `reference(index, cell)` over the cells where
/// @p field is finite (the cells a solve reached; a stopped solve's unreached
/// cells are counted in `missed`, not as errors). A finite T where T_ref is
/// infinite is an infinite error. Both infinite: the cell agrees, not compared.
/// Complexity: O(cells), one call of @p reference per cell.
template <class GridT, class ReferenceFnT>
FieldError fieldError(const GridT& field, ReferenceFnT&& reference) {
  FieldError e;
  const auto& layout = field.layout();
  double sum = 0.0;
  layout.forEachIndex([&](Index i) {
    const double t = static_cast<double>(field.get(i));
    const double ref = reference(i, layout.cellOf(i));
    if (!std::isfinite(t)) {
      e.missed += std::isfinite(ref) ? 1 : 0;
      return;
    }
    const double d = t - ref;
    e.maxOver = std::max(e.maxOver, d);
    e.maxUnder = std::max(e.maxUnder, -d);
    e.maxErr = std::max(e.maxErr, std::abs(d));
    sum += std::abs(d);
    ++e.compared;
  });
  if (e.compared > 0) e.meanErr = sum / static_cast<double>(e.compared);
  return e;
}

/// A point source of the exact solution: a cell and its arrival value.
template <int N>
struct DistanceSource {
  Coord<N> cell;
  double value = 0.0;
};

/// @brief fieldError against the exact solution for uniform speed @p speed,
/// T(x) = min_s (value_s + |x - x_s| / speed), x_s the centre of source s's cell
/// (world units, the grid's spacing and origin). On a periodic axis the
/// difference is taken to the nearest image (the Euclidean distance is a sum
/// over axes, so the nearest image is that of each axis). No source: T_ref = +inf.
/// Complexity: O(cells × sources).
template <class GridT>
FieldError exactDistanceError(const GridT& arrival, std::span<const DistanceSource<GridT::dims>> sources,
                              double speed) {
  constexpr int n = GridT::dims;
  const auto& g = arrival.geometry();
  std::vector<WorldPoint<n>> at;
  for (const auto& s : sources) at.push_back(g.worldOf(s.cell));
  return fieldError(arrival, [&](Index, const Coord<n>& c) {
    const WorldPoint<n> x = g.worldOf(c);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < at.size(); ++k) {
      WorldPoint<n> d = x - at[k];
      for (int a = 0; a < n; ++a) {
        if (!g.periodic(a)) continue;
        const double period = static_cast<double>(g.extent(a)) * g.spacing()[a];
        d[a] -= period * std::round(d[a] / period);
      }
      best = std::min(best, sources[k].value + d.norm() / speed);
    }
    return best;
  });
}

}  // namespace eikon::engine
