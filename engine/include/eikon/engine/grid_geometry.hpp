#pragma once
/// @file
/// @brief Shape, spacing and placement of an N-D grid in world coordinates.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace eikon::engine {

/// Per axis, whether it is periodic.
template <int N>
using Periodicity = std::array<bool, N>;

/// @brief Cells per axis, spacing per axis and the world position of cell 0.
///
/// Cell `c` has its centre at `origin + c ⊙ spacing` (component-wise). The
/// geometry owns no values: every field on the grid (speed, arrival, per-cell
/// state) is a separate array sharing one geometry, and both dense and tiled
/// layouts are built on it.
///
/// An axis may be periodic (a joint angle, a torus): its last cell's face
/// neighbour across the border is its first, and the other way. Distances
/// then wrap: the face stencil, every solver that declares the `periodic`
/// trait and the wave's paths go the short way round. A periodic axis needs
/// at least minPeriodicExtent cells, so that a cell's two neighbours on it,
/// and the second-order cells beyond them, are other cells.
///
/// @tparam N number of dimensions, 2 to 4.
template <int N>
class GridGeometry {
  static_assert(N >= 2 && N <= 4, "eikon grids have 2, 3 or 4 dimensions");

 public:
  static constexpr int dims = N;

  /// @param shape cells per axis, each at least 1.
  /// @param spacing cell size per axis, each in [minSpacing, maxSpacing] (ranges.hpp).
  /// @param origin world position of the centre of cell (0, ..., 0), each
  ///        coordinate within ±maxCoordinate.
  /// @throw eikon::InvalidArgument on an extent below 1, a spacing or origin
  ///        out of range, or a cell count that overflows a 64-bit index.
  /// @param periodic per axis, whether it wraps around (default: none).
  /// @throw eikon::InvalidArgument also on a periodic axis with fewer than
  ///        minPeriodicExtent cells.
  explicit GridGeometry(const Coord<N>& shape, const std::array<double, N>& spacing = unitSpacing(),
                        const WorldPoint<N>& origin = WorldPoint<N>::Zero(), const Periodicity<N>& periodic = {})
      : shape_(shape), spacing_(spacing), origin_(origin), periodic_(periodic) {
    cellCount_ = 1;
    for (int a = 0; a < N; ++a) {
      if (shape_[a] < 1) {
        throw InvalidArgument("grid extent along axis " + std::to_string(a) + " is " +
                              std::to_string(shape_[a]) + "; every axis needs at least 1 cell");
      }
      if (periodic_[a] && shape_[a] < minPeriodicExtent) {
        throw InvalidArgument("grid extent along periodic axis " + std::to_string(a) + " is " +
                              std::to_string(shape_[a]) + "; a periodic axis needs at least " +
                              std::to_string(minPeriodicExtent) + " cells");
      }
      if (!isSpacing(spacing_[a])) requireSpacing(spacing_[a], "grid spacing along axis " + std::to_string(a));
      if (!isCoordinate(origin_[a])) requireCoordinate(origin_[a], "grid origin along axis " + std::to_string(a));
      if (cellCount_ > std::numeric_limits<Index>::max() / shape_[a]) {
        throw InvalidArgument("grid " + shapeString<N>(shape_) +
                              " has more cells than a 64-bit index can address");
      }
      cellCount_ *= shape_[a];
    }
  }

  static std::array<double, N> unitSpacing() {
    std::array<double, N> h;
    h.fill(1.0);
    return h;
  }

  /// The fewest cells a periodic axis may have.
  static constexpr std::int64_t minPeriodicExtent = 3;

  const Coord<N>& shape() const { return shape_; }
  std::int64_t extent(int axis) const { return shape_[axis]; }
  /// Whether @p axis wraps around.
  bool periodic(int axis) const { return periodic_[axis]; }
  const Periodicity<N>& periodicity() const { return periodic_; }
  bool anyPeriodic() const { return std::find(periodic_.begin(), periodic_.end(), true) != periodic_.end(); }
  /// The same geometry with @p periodic axes.
  /// @throw eikon::InvalidArgument as the constructor.
  GridGeometry withPeriodicity(const Periodicity<N>& periodic) const {
    return GridGeometry(shape_, spacing_, origin_, periodic);
  }

  /// Brings @p cell's coordinates on periodic axes into [0, extent) (any
  /// offset, wrapped as often as it takes) and says whether the result lies
  /// in the grid: false when a non-periodic coordinate is outside.
  bool wrap(Coord<N>& cell) const {
    for (int a = 0; a < N; ++a) {
      if (periodic_[a]) {
        cell[a] %= shape_[a];
        if (cell[a] < 0) cell[a] += shape_[a];
      } else if (cell[a] < 0 || cell[a] >= shape_[a]) {
        return false;
      }
    }
    return true;
  }
  const std::array<double, N>& spacing() const { return spacing_; }
  const WorldPoint<N>& origin() const { return origin_; }
  std::int64_t cellCount() const { return cellCount_; }

  bool contains(const Coord<N>& cell) const {
    for (int a = 0; a < N; ++a) {
      if (cell[a] < 0 || cell[a] >= shape_[a]) return false;
    }
    return true;
  }

  /// World position of the centre of @p cell (which may lie outside the grid).
  WorldPoint<N> worldOf(const Coord<N>& cell) const {
    WorldPoint<N> p;
    for (int a = 0; a < N; ++a) p[a] = origin_[a] + static_cast<double>(cell[a]) * spacing_[a];
    return p;
  }

  /// Fractional cell coordinates of a world point (cell centres are integers).
  WorldPoint<N> continuousCellOf(const WorldPoint<N>& point) const {
    WorldPoint<N> c;
    for (int a = 0; a < N; ++a) c[a] = (point[a] - origin_[a]) / spacing_[a];
    return c;
  }

  /// The cell whose centre is nearest to @p point; it may lie outside the
  /// grid, but not along a periodic axis, where the coordinate wraps (any
  /// number of turns). Far-away (or non-finite) points give a cell far
  /// outside it (a NaN or infinite coordinate too, on a periodic axis): the
  /// coordinates are clamped to ±2^62 before rounding, since llround of a
  /// value beyond the 64-bit range is undefined.
  Coord<N> nearestCellOf(const WorldPoint<N>& point) const {
    constexpr double far = 4611686018427387904.0;  // 2^62
    const WorldPoint<N> c = continuousCellOf(point);
    Coord<N> cell;
    for (int a = 0; a < N; ++a) {
      double x = std::isnan(c[a]) ? far : std::clamp(c[a], -far, far);
      if (periodic_[a] && std::isfinite(c[a])) {
        // Wrapped before rounding, so that a point many turns away finds its own cell.
        const double n = static_cast<double>(shape_[a]);
        x = std::fmod(c[a], n);
        if (x < 0) x += n;
      }
      cell[a] = static_cast<std::int64_t>(std::llround(x));
      if (periodic_[a] && cell[a] == shape_[a]) cell[a] = 0;
    }
    return cell;
  }

  /// The world length of one turn around periodic axis @p axis: its cells
  /// cover [origin - h/2, origin + (extent - 1/2) h), h the spacing.
  double period(int axis) const { return static_cast<double>(shape_[axis]) * spacing_[axis]; }
  /// Where the turn around periodic axis @p axis starts: origin - h/2.
  double periodStart(int axis) const { return origin_[axis] - 0.5 * spacing_[axis]; }

  /// @p point with its coordinates on periodic axes brought into
  /// [periodStart, periodStart + period): the same place on the torus.
  WorldPoint<N> wrapWorld(WorldPoint<N> point) const {
    for (int a = 0; a < N; ++a) {
      if (!periodic_[a] || !std::isfinite(point[a])) continue;
      const double lo = periodStart(a);
      const double p = period(a);
      double x = std::fmod(point[a] - lo, p);
      if (x < 0) x += p;
      point[a] = lo + (x < p ? x : 0.0);
    }
    return point;
  }

  /// b - a, the short way round on periodic axes (each such component
  /// within ±period/2): the step from @p a to the nearest image of @p b.
  WorldPoint<N> worldDelta(const WorldPoint<N>& a, const WorldPoint<N>& b) const {
    WorldPoint<N> d = b - a;
    for (int k = 0; k < N; ++k) {
      if (periodic_[k] && std::isfinite(d[k])) d[k] = std::remainder(d[k], period(k));
    }
    return d;
  }

  friend bool operator==(const GridGeometry& x, const GridGeometry& y) {
    return x.shape_ == y.shape_ && x.spacing_ == y.spacing_ && x.origin_ == y.origin_ && x.periodic_ == y.periodic_;
  }

 private:
  Coord<N> shape_;
  std::array<double, N> spacing_;
  WorldPoint<N> origin_;
  Periodicity<N> periodic_{};
  std::int64_t cellCount_ = 0;
};

/// The shape as shapeString prints it, and the periodic axes if any: "64x64 (periodic axes 0, 1)".
template <int N>
std::string geometryString(const GridGeometry<N>& g) {
  std::string out = shapeString<N>(g.shape());
  std::string axes;
  for (int a = 0; a < N; ++a) {
    if (g.periodic(a)) axes += (axes.empty() ? "" : ", ") + std::to_string(a);
  }
  return axes.empty() ? out : out + " (periodic axes " + axes + ")";
}

}  // namespace eikon::engine
