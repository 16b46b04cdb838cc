#pragma once
/// @file
/// @brief Cells a polyline passes through (Gómez et al. 2017, Algorithm 1: the
/// cells the demonstrations pass through are set to 1), and cells inside
/// obstacle boxes and balls.
///
/// Consecutive samples are joined by an exact N-D grid traversal
/// (Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing",
/// Eurographics 1987): every cell whose region the segment crosses is visited,
/// so a fast or sparsely sampled demonstration leaves no gap in the tube.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/experience.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace eikon::fml {

/// @brief Calls fn(cell) for every grid cell the segment a–b crosses, from a's
/// cell to b's, each once, face-connected. Cells are the regions nearest to
/// each cell centre; cells outside the grid are skipped. Along a periodic
/// axis the segment goes the short way round (to the nearest image of b)
/// and the cells it crosses wrap.
template <int N, class FnT>
void forEachCellOnSegment(const engine::GridGeometry<N>& g, const engine::WorldPoint<N>& a,
                          const engine::WorldPoint<N>& b, FnT&& fn) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Shift by half a cell so that cell c covers [c, c+1) on every axis.
  const engine::WorldPoint<N> u = g.continuousCellOf(a).array() + 0.5;
  const engine::WorldPoint<N> near = g.anyPeriodic() ? engine::WorldPoint<N>(a + g.worldDelta(a, b)) : b;
  const engine::WorldPoint<N> v = g.continuousCellOf(near).array() + 0.5;
  // wrap() is contains() on axes that do not wrap.
  auto visit = [&](engine::Coord<N> c) {
    if (g.wrap(c)) fn(c);
  };
  engine::Coord<N> cell, last, step;
  std::array<double, N> tMax, tDelta;
  std::int64_t remaining = 0;
  for (int k = 0; k < N; ++k) {
    cell[k] = static_cast<std::int64_t>(std::floor(u[k]));
    last[k] = static_cast<std::int64_t>(std::floor(v[k]));
    remaining += std::llabs(last[k] - cell[k]);
    const double d = v[k] - u[k];
    step[k] = d > 0 ? 1 : (d < 0 ? -1 : 0);
    if (step[k] == 0) {
      tMax[k] = inf;
      tDelta[k] = inf;
    } else {
      const double boundary = step[k] > 0 ? std::floor(u[k]) + 1.0 : std::floor(u[k]);
      tMax[k] = (boundary - u[k]) / d;
      tDelta[k] = 1.0 / std::abs(d);
    }
  }
  visit(cell);
  // Each step crosses one face; the count of faces between the end cells bounds
  // the walk, which keeps rounding at a corner from overshooting b's cell.
  for (; remaining > 0; --remaining) {
    int axis = -1;
    double best = inf;
    for (int k = 0; k < N; ++k) {
      if (cell[k] != last[k] && tMax[k] < best) {
        best = tMax[k];
        axis = k;
      }
    }
    if (axis < 0) break;
    cell[axis] += step[axis];
    tMax[axis] += tDelta[axis];
    visit(cell);
  }
}

/// @brief Calls fn(cell) for every cell a demonstration of @p experience passes
/// through, consecutive samples joined by segments (forEachCellOnSegment): a
/// cell once per segment that crosses it.
template <int N, class FnT>
void forEachDemonstrationCell(const engine::GridGeometry<N>& geometry, const Experience<N>& experience, FnT&& fn) {
  for (const Demonstration<N>& demo : experience.demonstrations()) {
    const auto& pts = demo.points;
    if (pts.size() == 1) forEachCellOnSegment<N>(geometry, pts[0], pts[0], fn);
    for (std::size_t k = 1; k < pts.size(); ++k) forEachCellOnSegment<N>(geometry, pts[k - 1], pts[k], fn);
  }
}

/// @brief Sets to 1 every cell of @p mask (any grid kind) a demonstration passes
/// through, consecutive samples joined by segments.
template <int N, class MaskT>
void rasteriseInto(MaskT& mask, const Experience<N>& experience) {
  const auto& layout = mask.layout();
  forEachDemonstrationCell<N>(mask.geometry(), experience,
                              [&](const engine::Coord<N>& c) { mask.set(layout.indexOf(c), 1); });
}

/// @brief An upper bound on the cells within @p aoi cells (of the smallest
/// spacing) of a cell a demonstration passes through, the FML tube: the cells
/// the segments visit, repeats counted, each times the box of cells within
/// aoi of it; at most every cell. No grid is allocated: the memory guard's
/// bound on a learned metric's distinct values (FmlModel::estimateLearnBytes).
/// Cost: one walk of the segments, O(cells visited).
template <int N>
double tubeCellsBound(const Experience<N>& experience, const engine::GridGeometry<N>& geometry, double aoi) {
  double visits = 0.0;
  forEachDemonstrationCell<N>(geometry, experience, [&](const engine::Coord<N>&) { visits += 1.0; });
  const auto& h = geometry.spacing();
  const double smallest = *std::min_element(h.begin(), h.end());
  double box = 1.0;
  for (int a = 0; a < N; ++a) {
    const double reach = std::floor(aoi * smallest * (1.0 + 1e-9) / h[a]);
    box *= std::min(2.0 * reach + 1.0, static_cast<double>(geometry.extent(a)));
  }
  return std::min(visits * box, static_cast<double>(geometry.cellCount()));
}

/// @brief A dense grid with 1 in every cell a demonstration passes through
/// (consecutive samples joined by segments) and 0 elsewhere.
template <int N>
engine::DenseGrid<std::uint8_t, N> rasteriseDemonstrations(const Experience<N>& experience,
                                                           const engine::GridGeometry<N>& geometry) {
  engine::DenseGrid<std::uint8_t, N> mask(geometry, 0);
  rasteriseInto<N>(mask, experience);
  return mask;
}

/// An axis-aligned box in world coordinates; the corners in any order.
template <int N>
struct Box {
  engine::WorldPoint<N> corner0, corner1;
};

/// A closed ball in world coordinates.
template <int N>
struct Ball {
  engine::WorldPoint<N> centre;
  double radius = 0;
};

/// @brief Sets to 1 every cell of @p mask (any grid kind) whose centre lies in
/// one of the closed @p boxes or @p balls. O(cells × shapes). Along a
/// periodic axis shapes wrap: a ball measures the short way round, a box
/// holds a centre one of whose images (± one period) it holds.
/// @throw eikon::InvalidArgument (before any cell is set) if a coordinate is
///        beyond engine::maxCoordinate or a radius is not positive and finite.
template <int N, class MaskT>
void rasteriseObstaclesInto(MaskT& mask, const std::vector<Box<N>>& boxes, const std::vector<Ball<N>>& balls) {
  for (const Box<N>& b : boxes) {
    for (int k = 0; k < N; ++k) {
      engine::requireCoordinate(b.corner0[k], "obstacle box corner");
      engine::requireCoordinate(b.corner1[k], "obstacle box corner");
    }
  }
  for (const Ball<N>& b : balls) {
    for (int k = 0; k < N; ++k) engine::requireCoordinate(b.centre[k], "obstacle ball centre");
    engine::requireInRange(b.radius, std::numeric_limits<double>::min(), engine::maxCoordinate, "obstacle ball radius");
  }
  const auto& g = mask.geometry();
  mask.layout().forEachIndex([&](engine::Index i) {
    const engine::WorldPoint<N> p = g.worldOf(mask.layout().cellOf(i));
    bool inside = false;
    for (const Box<N>& b : boxes) {
      bool in = true;
      for (int k = 0; k < N; ++k) {
        const double lo = std::min(b.corner0[k], b.corner1[k]);
        const double hi = std::max(b.corner0[k], b.corner1[k]);
        const double turn = g.periodic(k) ? g.period(k) : 0.0;
        bool any = false;
        for (const double image : {p[k], p[k] - turn, p[k] + turn}) any = any || (image >= lo && image <= hi);
        in = in && any;
      }
      inside = inside || in;
    }
    for (const Ball<N>& b : balls) inside = inside || g.worldDelta(b.centre, p).norm() <= b.radius;
    if (inside) mask.set(i, 1);
  });
}

/// A dense mask: 1 in the cells rasteriseObstaclesInto marks, 0 elsewhere.
template <int N>
engine::DenseGrid<std::uint8_t, N> rasteriseObstacles(const engine::GridGeometry<N>& geometry,
                                                      const std::vector<Box<N>>& boxes,
                                                      const std::vector<Ball<N>>& balls) {
  engine::DenseGrid<std::uint8_t, N> mask(geometry, 0);
  rasteriseObstaclesInto<N>(mask, boxes, balls);
  return mask;
}

}  // namespace eikon::fml
