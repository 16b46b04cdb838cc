#include "eikon/fml/velocity_map.hpp"

#include "eikon/engine/distance_transform.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/solve.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace eikon::fml {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void checkDistance(double distance) {
  if (!(std::isfinite(distance) && distance > 0)) {
    throw InvalidArgument("obstacle influence distance must be finite and positive, got " + std::to_string(distance));
  }
}

}  // namespace

void checkSaturation(double sat) {
  if (!(sat > 0.0 && sat < 1.0)) {
    throw InvalidArgument("sat must lie in (0, 1), got " + std::to_string(sat));
  }
}

template <int N>
engine::DenseGrid<double, N> demonstrationVelocity(const engine::DenseGrid<std::uint8_t, N>& demoCells,
                                                   const VelocityOptions& options, VelocityReport* report) {
  if (!(std::isfinite(options.aoi) && options.aoi >= 0)) {
    throw InvalidArgument("aoi must be a finite, non-negative number of cells, got " + std::to_string(options.aoi));
  }
  checkSaturation(options.sat);
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto start = Clock::now();
  const auto& layout = demoCells.layout();
  const engine::Index n = layout.indexSpace();
  const auto& spacing = layout.geometry().spacing();
  double h = spacing[0];
  for (int a = 1; a < N; ++a) h = std::min(h, spacing[a]);
  // A hair above aoi·h so that cells at exactly aoi cells are in the ball.
  const double radius = options.aoi * h * (1.0 + 1e-12);

  // Dilation: the tube is every cell within aoi of a demonstrated cell.
  engine::DenseGrid<double, N> field = engine::distanceToMask(demoCells);
  // One marked cell makes every distance finite.
  if (!(field[0] < inf)) throw InvalidArgument("no grid cell is on a demonstration");
  engine::DenseGrid<std::uint8_t, N> tube(layout, 0);
  std::int64_t tubeCells = 0;
  for (engine::Index i = 0; i < n; ++i) {
    if (field[i] <= radius) {
      tube[i] = 1;
      ++tubeCells;
    }
  }
  if (tubeCells == n) {
    throw InvalidArgument("the area of influence (aoi = " + std::to_string(options.aoi) +
                          " cells) covers the whole workspace: no cell lies outside it to start the first wave "
                          "from; use a smaller aoi or a larger margin");
  }
  const double dilateSeconds = secondsSince(start);

  // F_p: the distance from the outside of the tube, inside it.
  const auto waveStart = Clock::now();
  solvers::SolveReport waveReport;
  if (options.firstWave == FirstWave::Exact) {
    engine::DenseGrid<std::uint8_t, N> outside(layout, 0);
    for (engine::Index i = 0; i < n; ++i) outside[i] = tube[i] ? 0 : 1;
    field = engine::distanceToMask(outside);
  } else {
    // Only the zero cells touching the tube can be nearest to a tube cell, so
    // they are the sources and the rest of the outside is closed off: the wave
    // covers the tube alone.
    engine::DenseGrid<double, N> speed(layout, 0.0);
    solvers::Problem<engine::DenseGrid<double, N>> problem(speed);
    for (engine::Index i = 0; i < n; ++i) {
      if (tube[i]) {
        speed[i] = 1.0;
        continue;
      }
      const engine::Coord<N> cell = layout.cellOf(i);
      bool touches = false;
      engine::forEachFaceNeighbour(layout, i, cell, [&](engine::Index j, const auto&, int, int) { touches = touches || tube[j]; });
      if (touches) {
        speed[i] = 1.0;
        problem.addSource(cell, 0.0);
      }
    }
    auto solution = solvers::solve(problem, options.solver, options.solverParams, options.solveOptions);
    field = std::move(solution.arrival);
    waveReport = solution.report;
  }
  double peak = 0.0;
  for (engine::Index i = 0; i < n; ++i) {
    if (tube[i] && field[i] < inf) peak = std::max(peak, field[i]);
  }
  const double sat = options.sat;
  const double scale = peak > 0 ? (1.0 - sat) / peak : 0.0;
  for (engine::Index i = 0; i < n; ++i) {
    field[i] = (tube[i] && field[i] < inf) ? sat + scale * field[i] : sat;
  }
  if (report) {
    report->dilateSeconds = dilateSeconds;
    report->firstWaveSeconds = secondsSince(waveStart);
    report->tubeCells = tubeCells;
    report->firstWave = waveReport;
  }
  return field;
}

template <int N>
engine::DenseGrid<double, N> fm2Velocity(const engine::DenseGrid<std::uint8_t, N>& obstacles, double distance) {
  checkDistance(distance);
  engine::DenseGrid<double, N> f = engine::distanceToMask(obstacles);
  const engine::Index n = f.size();
  for (engine::Index i = 0; i < n; ++i) f[i] = std::min(1.0, f[i] / distance);
  return f;
}

template <int N>
void mergeObstacles(engine::DenseGrid<double, N>& velocity, const engine::DenseGrid<std::uint8_t, N>& obstacles,
                    double sat, double distance) {
  if (!(velocity.geometry() == obstacles.geometry())) {
    throw InvalidArgument("obstacle grid " + engine::shapeString<N>(obstacles.geometry().shape()) +
                          " does not match the velocity grid " + engine::shapeString<N>(velocity.geometry().shape()));
  }
  if (!(sat > 0.0 && sat <= 1.0)) throw InvalidArgument("sat must lie in (0, 1], got " + std::to_string(sat));
  const engine::DenseGrid<double, N> fo = fm2Velocity(obstacles, distance);
  const engine::Index n = velocity.size();
  for (engine::Index i = 0; i < n; ++i) {
    const double fos = sat * fo[i];
    if (fos < sat) velocity[i] = std::min(velocity[i], fos);
  }
}

#define EIKON_FML_VELOCITY(N)                                                                                \
  template engine::DenseGrid<double, N> demonstrationVelocity<N>(const engine::DenseGrid<std::uint8_t, N>&, \
                                                                 const VelocityOptions&, VelocityReport*);  \
  template engine::DenseGrid<double, N> fm2Velocity<N>(const engine::DenseGrid<std::uint8_t, N>&, double);   \
  template void mergeObstacles<N>(engine::DenseGrid<double, N>&, const engine::DenseGrid<std::uint8_t, N>&,  \
                                  double, double);
EIKON_FML_VELOCITY(2)
EIKON_FML_VELOCITY(3)
EIKON_FML_VELOCITY(4)
#undef EIKON_FML_VELOCITY

}  // namespace eikon::fml
