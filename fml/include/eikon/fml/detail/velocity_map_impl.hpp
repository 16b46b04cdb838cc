#pragma once
// Implementation of velocity_map.hpp: templates over the grid kind.

#include "eikon/engine/covering_box.hpp"
#include "eikon/engine/distance_transform.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace eikon::fml {

namespace detail {

inline void checkDistance(double distance) { checkObstacleDistance(distance); }

template <int N>
double smallestSpacing(const engine::GridGeometry<N>& g) {
  double h = g.spacing()[0];
  for (int a = 1; a < N; ++a) h = std::min(h, g.spacing()[a]);
  return h;
}

}  // namespace detail

template <engine::FieldGrid GridT>
GridT demonstrationVelocity(const typename GridT::template Rebind<std::uint8_t>& demoCells,
                            const VelocityOptions& options, VelocityReport* report) {
  constexpr int N = GridT::dims;
  using Mask = typename GridT::template Rebind<std::uint8_t>;
  checkAoi(options.aoi);
  checkSaturation(options.sat);
  const engine::Stopwatch dilateWatch;
  const auto& layout = demoCells.layout();
  const auto& g = layout.geometry();
  // A hair above aoi·h so that cells at exactly aoi cells are in the ball.
  const double radius = options.aoi * detail::smallestSpacing<N>(g) * (1.0 + 1e-12);

  // Dilation: the tube is every cell within aoi of a demonstrated cell.
  Mask tube(layout, 0);
  engine::LargeVector<engine::Index> tubeCells;  // engine blocks: reused by the next learn (no page faults)
  engine::forEachCellNear(layout, [&](engine::Index i) { return demoCells.get(i) != 0; }, radius,
                          [&](engine::Index i, double) {
                            tube.set(i, 1);
                            tubeCells.push_back(i);
                          },
                          options.solveOptions.threads);
  if (tubeCells.empty()) throw InvalidArgument("no grid cell is on a demonstration");
  if (static_cast<std::int64_t>(tubeCells.size()) == g.cellCount()) {
    throw InvalidArgument("the area of influence (aoi = " + engine::exactString(options.aoi) +
                          " cells) covers the whole workspace: no cell lies outside it to start the first wave "
                          "from; use a smaller aoi or a larger margin");
  }
  engine::CoveringBox<N> cover(g);
  for (engine::Index i : tubeCells) cover.add(layout.cellOf(i));
  const double dilateSeconds = dilateWatch.seconds();

  // F_p: the distance from the outside of the tube, for the tube's cells.
  const engine::Stopwatch waveWatch;
  solvers::SolveReport waveReport;
  engine::LargeVector<double> fp(tubeCells.size(), std::numeric_limits<double>::infinity());
  // The nearest outside cell of a tube cell lies in the tube's bounding box
  // grown by one cell (clamping any outside cell into that box only brings
  // it closer). Along a periodic axis the box is the shortest arc holding the
  // tube grown by one (engine::CoveringBox): its two end cells lie outside
  // the tube, so the same clamping holds round the axis; only an arc that
  // spans the axis whole wraps.
  engine::Coord<N> lo, hi, one;
  one.fill(1);
  cover.grown(one, lo, hi);
  if (options.firstWave == FirstWave::Exact) {
    GridT distance(layout, std::numeric_limits<double>::infinity());
    engine::forEachDistanceInBox(layout, lo, hi, [&](engine::Index i) { return tube.get(i) == 0; },
                                 std::numeric_limits<double>::infinity(), [&](engine::Index i, double d) {
                                   if (tube.get(i)) distance.set(i, d);
                                 },
                                 options.solveOptions.threads);
    for (std::size_t k = 0; k < tubeCells.size(); ++k) fp[k] = distance.get(tubeCells[k]);
  } else {
    // Only the zero cells touching the tube can be nearest to a tube cell, so
    // they are the sources and the rest of the outside is closed off: the wave
    // covers the tube alone. It runs on the tube's bounding box grown by one
    // cell (which holds those sources), not on the whole grid: the same cells
    // and updates, so the same values, without the whole-grid passes.
    // (The box above: an arc along a periodic axis, wrapping only if whole.)
    const engine::BoxFrame<N> frame(g, lo, hi);
    GridT speed(frame.geometry(), 0.0);
    const auto& box = speed.layout();
    engine::LargeVector<engine::Index> tubeInBox(tubeCells.size());
    for (std::size_t k = 0; k < tubeCells.size(); ++k) {
      tubeInBox[k] = box.indexOf(frame.inBox(layout.cellOf(tubeCells[k])));
      speed.set(tubeInBox[k], 1.0);
    }
    solvers::Problem<GridT> problem(speed);
    for (engine::Index i : tubeCells) {
      const engine::Coord<N> cell = layout.cellOf(i);
      engine::forEachFaceNeighbour(layout, i, cell, [&](engine::Index j, const engine::Coord<N>& nb, int, int) {
        if (tube.get(j)) return;
        const engine::Coord<N> b = frame.inBox(nb);
        if (speed.get(box.indexOf(b)) > 0) return;
        speed.set(box.indexOf(b), 1.0);
        problem.addSource(b, 0.0);
      });
    }
    auto solution = solvers::solve(problem, options.solver, options.solverParams, options.solveOptions);
    for (std::size_t k = 0; k < tubeCells.size(); ++k) fp[k] = solution.arrival.get(tubeInBox[k]);
    waveReport = solution.report;
  }
  double peak = 0.0;
  for (double v : fp) {
    if (v < std::numeric_limits<double>::infinity()) peak = std::max(peak, v);
  }
  const double sat = options.sat;
  // sat + (1 - sat) F_p / peak can round to 1 + 2^-52 at the peak (JShape,
  // Line: a model the loader then refused): clamped, F stays in [sat, 1].
  GridT field(layout, sat);
  for (std::size_t k = 0; k < tubeCells.size(); ++k) {
    if (fp[k] < std::numeric_limits<double>::infinity()) {
      const double ratio = peak > 0 ? fp[k] / peak : 0.0;
      field.set(tubeCells[k], std::clamp(sat + (1.0 - sat) * ratio, sat, 1.0));
    }
  }
  if (report) {
    report->dilateSeconds = dilateSeconds;
    report->firstWaveSeconds = waveWatch.seconds();
    report->tubeCells = static_cast<std::int64_t>(tubeCells.size());
    report->firstWave = waveReport;
  }
  return field;
}

template <engine::FieldGrid GridT>
GridT fm2Velocity(const typename GridT::template Rebind<std::uint8_t>& obstacles, double distance, int threads) {
  detail::checkDistance(distance);
  GridT f(obstacles.layout(), 1.0);
  engine::forEachCellNear(obstacles.layout(), [&](engine::Index i) { return obstacles.get(i) != 0; }, distance,
                          [&](engine::Index i, double d) { f.set(i, std::min(1.0, d / distance)); }, threads);
  return f;
}

template <engine::FieldGrid GridT>
void mergeObstacles(GridT& velocity, const typename GridT::template Rebind<std::uint8_t>& obstacles, double sat,
                    double distance, int threads) {
  constexpr int N = GridT::dims;
  if (!(velocity.geometry() == obstacles.geometry())) {
    throw InvalidArgument("obstacle grid " + engine::shapeString<N>(obstacles.geometry().shape()) +
                          " does not match the velocity grid " + engine::shapeString<N>(velocity.geometry().shape()));
  }
  if (!(sat > 0.0 && sat <= 1.0)) throw InvalidArgument("sat is " + engine::exactString(sat) + "; it must lie in (0, 1]");
  detail::checkDistance(distance);
  // Only cells nearer than `distance` have sat · F_o < sat.
  engine::forEachCellNear(obstacles.layout(), [&](engine::Index i) { return obstacles.get(i) != 0; }, distance,
                          [&](engine::Index i, double d) {
                            const double fos = sat * d / distance;
                            if (fos < sat) velocity.set(i, std::min(static_cast<double>(velocity.get(i)), fos));
                          },
                          threads);
}

}  // namespace eikon::fml
