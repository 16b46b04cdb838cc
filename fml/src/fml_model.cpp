#include "eikon/fml/fml_model.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/fm2.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>
#include <cmath>

namespace eikon::fml {

namespace {

// The authors' code joins consecutive samples by FM² paths; in free space
// that is the straight segment already rasterised, so only stretches that
// cross an obstacle (from the last free sample before it to the next free
// sample after it) are replaced by a path around it.
template <int N>
void joinAroundObstacles(engine::DenseGrid<std::uint8_t, N>& cells, const Experience<N>& experience,
                         const engine::DenseGrid<std::uint8_t, N>& obstacles, const LearnOptions& options) {
  const auto& g = cells.geometry();
  const auto& layout = cells.layout();
  if (!(obstacles.geometry() == g)) throw InvalidArgument("obstacle grid does not match the workspace grid");
  for (engine::Index i = 0; i < cells.size(); ++i) {
    if (obstacles[i]) cells[i] = 0;  // a demonstration never marks an obstacle cell
  }
  auto freePoint = [&](const engine::WorldPoint<N>& p) {
    const auto c = g.nearestCellOf(p);
    return g.contains(c) && !obstacles.at(c);
  };
  Fm2Options fo;
  fo.solver = options.solver;
  fo.solverParams = options.solverParams;
  fo.solveOptions = options.solveOptions;
  for (const auto& demo : experience.demonstrations()) {
    const auto& pts = demo.points;
    std::size_t k = 1;
    while (k < pts.size()) {
      bool blocked = !freePoint(pts[k]);
      if (!blocked) {
        forEachCellOnSegment<N>(g, pts[k - 1], pts[k],
                                [&](const engine::Coord<N>& c) { blocked = blocked || obstacles.at(c); });
      }
      if (!blocked || !freePoint(pts[k - 1])) {
        ++k;
        continue;
      }
      std::size_t j = k;
      while (j < pts.size() && !freePoint(pts[j])) ++j;
      if (j == pts.size()) break;  // the demonstration ends inside an obstacle
      const auto plan = planFm2<N>(obstacles, pts[k - 1], pts[j], fo);
      if (plan.path.reached()) {
        for (std::size_t m = 1; m < plan.path.path.size(); ++m) {
          forEachCellOnSegment<N>(g, plan.path.path[m - 1], plan.path.path[m], [&](const engine::Coord<N>& c) {
            if (!obstacles.at(c)) cells[layout.indexOf(c)] = 1;
          });
        }
      }
      k = j + 1;
    }
  }
}

}  // namespace

Variant parseVariant(std::string_view name, std::string_view what) {
  if (name == "paper") return Variant::Paper;
  if (name == "authors") return Variant::Authors;
  throw InvalidArgument(std::string(what) + " must be 'paper' or 'authors', got '" + std::string(name) + "'");
}

template <int N, class GridT>
FmlModel<N, GridT>::FmlModel(Grid demoVelocity, const engine::WorldPoint<N>& goal, const LearnOptions& options,
                      LearnReport report)
    : demoVelocity_(std::move(demoVelocity)),
      velocity_(demoVelocity_.layout()),
      arrival_(demoVelocity_.layout()),
      goal_(goal),
      options_(options),
      report_(report) {}

template <int N, class GridT>
FmlModel<N, GridT>::FmlModel(Grid demoVelocity, const engine::WorldPoint<N>& goal, const LearnOptions& options,
                      std::optional<Mask> obstacles, std::optional<MetricGrid> metric)
    : FmlModel(std::move(demoVelocity), goal, options, LearnReport{}) {
  checkSaturation(options_.sat);
  requireFieldInRange(demoVelocity_, options_.sat, 1.0, "the demonstration velocity F_demo");
  report_.cells = demoVelocity_.geometry().cellCount();
  metric_ = std::move(metric);
  requireMetricMatchesOptions();
  setObstacles(std::move(obstacles));
}

template <int N, class GridT>
void FmlModel<N, GridT>::requireMetricMatchesOptions() const {
  if (options_.metric == MetricKind::Anisotropic) engine::checkAnisotropyRatio(options_.anisotropy, "anisotropy");
  if (options_.metric == MetricKind::Anisotropic && !metric_) {
    throw InvalidArgument("an anisotropic model needs its metric (learn it from the demonstrations)");
  }
  if (options_.metric == MetricKind::Isotropic && metric_) throw InvalidArgument("an isotropic model has no metric");
  if (metric_ && !(metric_->geometry() == demoVelocity_.geometry())) {
    throw InvalidArgument("the metric's grid differs from the model's");
  }
}

template <int N, class GridT>
void FmlModel<N, GridT>::refreshWaveMetric() {
  waveMetric_.reset();
  if (metric_ && obstacles_) waveMetric_ = metricAvoidingObstacles<GridT>(*metric_, *obstacles_);
}

template <int N, class GridT>
DescentOptions FmlModel<N, GridT>::descentOptions(const DescentOptions& given) const {
  DescentOptions o = given;
  if (!(o.maxSpeed > 0)) o.maxSpeed = 1.0;  // FML velocities never exceed 1
  // alongDirection(u, R) has eigenvalues 1 and R²; cells off the tube are M = I.
  if (metric_ && !(o.metricCondition > 0)) o.metricCondition = options_.anisotropy * options_.anisotropy;
  return o;
}

template <int N, class GridT>
FmlModel<N, GridT> FmlModel<N, GridT>::fromFields(Grid demoVelocity, Grid velocity, Grid arrival, const engine::WorldPoint<N>& goal,
                                    const LearnOptions& options, std::optional<Mask> obstacles,
                                    std::optional<MetricGrid> metric) {
  checkSaturation(options.sat);
  const auto& g = demoVelocity.geometry();
  if (!(velocity.geometry() == g) || !(arrival.geometry() == g) || (obstacles && !(obstacles->geometry() == g))) {
    throw InvalidArgument("stored model fields have different grids");
  }
  requireFieldInRange(demoVelocity, options.sat, 1.0, "the demonstration velocity F_demo");
  requireFieldInRange(velocity, 0.0, 1.0, "the velocity F");
  requireFieldInRange(arrival, 0.0, std::numeric_limits<double>::infinity(), "the arrival field T");
  const engine::Coord<N> goalCell = g.nearestCellOf(goal);
  if (!g.contains(goalCell) || (options.fullArrival && arrival.get(arrival.layout().indexOf(goalCell)) != 0.0)) {
    throw InvalidArgument("the stored arrival field is not 0 at the goal's cell");
  }
  LearnReport report;
  report.cells = g.cellCount();
  FmlModel model(std::move(demoVelocity), goal, options, report);
  model.velocity_ = std::move(velocity);
  model.arrival_ = std::move(arrival);
  model.obstacles_ = std::move(obstacles);
  model.metric_ = std::move(metric);
  model.requireMetricMatchesOptions();
  model.refreshWaveMetric();
  return model;
}

template <int N, class GridT>
double FmlModel<N, GridT>::estimateLearnBytes(const engine::GridGeometry<N>& geometry, const LearnOptions& options,
                                              bool withObstacles, const Experience<N>* experience) {
  if constexpr (!engine::isDenseGrid<GridT>) {
    return 0.0;
  } else {
    const auto info = solvers::Registry::global().info(options.solver);
    const double cells = static_cast<double>(geometry.cellCount());
    // Masks (2 bytes), F_demo, F, T (24), and a wave: its speed, arrival, scratch.
    const bool metric = options.metric == MetricKind::Anisotropic;
    // The learned metric differs from M = I only in the tube.
    double distinctMetrics = -1.0;
    if (metric && experience != nullptr && !(withObstacles && options.variant == Variant::Authors)) {
      double aoi = options.aoi;
      if (options.autoParameters) {
        for (const double a : options.search.aois) aoi = std::max(aoi, a);
      }
      distinctMetrics = tubeCellsBound<N>(*experience, geometry, aoi) + 1.0;
    }
    double bytes = 26.0 * cells + solvers::estimateSolveBytes(info, geometry,
                                                              metric ? solvers::MetricBytes::Scheme
                                                                     : solvers::MetricBytes::None,
                                                              sizeof(double), distinctMetrics);
    if (withObstacles) bytes += 9.0 * cells;  // the mask and the FM² map
    if (metric) {
      // The metric (twice with obstacles: the wave's copy), and while it is built the
      // tangent sums, their count, the wave's speed and the means.
      bytes += cells * (8.0 * engine::SymMatrix<N>::entries * (withObstacles ? 2.0 : 1.0) + 8.0 * (2 * N + 2)) +
               static_cast<double>(solvers::extensionScratchBytesPerCell) * cells;
    }
    // A search holds one learn per fold it runs at once; the final learn comes after them.
    if (options.autoParameters) bytes *= static_cast<double>(std::max(1, searchThreads(options)));
    return bytes;
  }
}

template <int N, class GridT>
FmlModel<N, GridT> FmlModel<N, GridT>::learn(const Experience<N>& experience, const engine::GridGeometry<N>& geometry,
                               const LearnOptions& options, const Mask* obstacles) {
  if (options.autoParameters) {
    // The search learns once per demonstration and setting, then the choice once from them all.
    ParameterSearch search = searchParameters<N, GridT>(experience, geometry, options, obstacles);
    FmlModel model = learn(experience, geometry, withSearchChoice(options, search), obstacles);
    model.report_.searchSeconds = search.seconds;
    model.report_.seconds += search.seconds;
    model.report_.search = std::move(search);
    return model;
  }
  engine::checkAllocation(estimateLearnBytes(geometry, options, obstacles != nullptr, &experience),
                          "learning on the " + engine::shapeString<N>(geometry.shape()) +
                              " grid (masks, F_demo, F, T and the waves' scratch)");
  checkLearnSolver(options, N);
  const engine::Stopwatch watch;
  LearnReport report;
  report.cells = geometry.cellCount();
  Mask cells(geometry, 0);
  rasteriseInto<N>(cells, experience);
  if (obstacles && options.variant == Variant::Authors) {
    if constexpr (engine::isDenseGrid<GridT>) {
      joinAroundObstacles(cells, experience, *obstacles, options);
    } else {
      throw InvalidArgument("the authors' variant joins samples by FM2 paths, which needs a dense grid");
    }
  }
  report.rasteriseSeconds = watch.seconds();

  VelocityOptions vo;
  vo.aoi = options.aoi;
  vo.sat = options.sat;
  vo.firstWave = options.firstWave;
  vo.solver = options.solver;
  vo.solverParams = options.solverParams;
  vo.solveOptions = options.solveOptions;
  VelocityReport vr;
  Grid demoVelocity = demonstrationVelocity<GridT>(cells, vo, &vr);
  report.dilateSeconds = vr.dilateSeconds;
  report.firstWaveSeconds = vr.firstWaveSeconds;
  report.tubeCells = vr.tubeCells;
  report.firstWave = vr.firstWave;

  FmlModel model(std::move(demoVelocity), experience.goal(geometry), options, report);
  if (options.metric == MetricKind::Anisotropic) {
    const engine::Stopwatch directions;
    DirectionOptions d;
    d.anisotropy = options.anisotropy;
    d.solver = options.solver;
    d.solveOptions = options.solveOptions;
    model.metric_ = demonstrationMetric<GridT>(experience, model.demoVelocity_, options.sat, d);
    model.report_.directionSeconds = directions.seconds();
  }
  model.requireMetricMatchesOptions();
  if (obstacles) model.obstacles_ = *obstacles;
  model.update();
  model.report_.seconds = watch.seconds();
  return model;
}

template <int N, class GridT>
void FmlModel<N, GridT>::setSearchRecord(std::optional<ParameterSearch> search) {
  if (search) {
    auto same = [](const char* what, double recorded, double model) {
      if (recorded != model) {
        throw InvalidArgument(std::string("the search record's ") + what + " is " + engine::exactString(recorded) +
                              ", but the model's " + what + " is " + engine::exactString(model));
      }
    };
    same("aoi", search->aoi, options_.aoi);
    same("sat", search->sat, options_.sat);
    if (options_.metric == MetricKind::Anisotropic) same("anisotropy", search->anisotropy, options_.anisotropy);
  }
  report_.search = std::move(search);
}

template <int N, class GridT>
double FmlModel<N, GridT>::obstacleDistance() const {
  if (options_.obstacleDistance > 0) return options_.obstacleDistance;
  double h = geometry().spacing()[0];
  for (int a = 1; a < N; ++a) h = std::min(h, geometry().spacing()[a]);
  return std::max(options_.aoi, 1.0) * h;
}

template <int N, class GridT>
void FmlModel<N, GridT>::setObstacles(std::optional<Mask> obstacles) {
  // All or nothing: a goal inside the new obstacles, a bad mask or a cancelled
  // solve leaves the model as it was (update() writes F before it can fail).
  std::optional<Mask> previous = std::move(obstacles_);
  Grid velocity = velocity_;
  Grid arrival = arrival_;
  std::optional<MetricGrid> waveMetric = waveMetric_;
  const LearnReport report = report_;
  obstacles_ = std::move(obstacles);
  try {
    update();
  } catch (...) {
    obstacles_ = std::move(previous);
    velocity_ = std::move(velocity);
    arrival_ = std::move(arrival);
    waveMetric_ = std::move(waveMetric);
    report_ = report;
    throw;
  }
}

template <int N, class GridT>
void FmlModel<N, GridT>::update() {
  const engine::GridGeometry<N>& g = geometry();
  const engine::Coord<N> goalCell = g.nearestCellOf(goal_);
  if (!g.contains(goalCell)) {
    throw InvalidArgument("the goal " + engine::toString<N>(goalCell) + " is outside the " +
                          engine::shapeString<N>(g.shape()) + " workspace grid");
  }
  if (!(std::isfinite(options_.obstacleDistance) && options_.obstacleDistance >= 0)) {
    throw InvalidArgument("obstacle distance must be finite and non-negative");
  }
  engine::Stopwatch watch;
  const engine::Index goalIndex = demoVelocity_.layout().indexOf(goalCell);
  velocity_ = demoVelocity_;
  if (obstacles_ && options_.variant == Variant::Authors) {
    if (!(obstacles_->geometry() == g)) throw InvalidArgument("obstacle grid does not match the model's grid");
    const Grid fo = fm2Velocity<GridT>(*obstacles_, obstacleDistance(), options_.solveOptions.threads);
    velocity_.layout().forEachIndex([&](engine::Index i) {
      velocity_.set(i, obstacles_->get(i) ? 0.0
                                          : std::min(1.0, options_.sat * fo.get(i) + (demoVelocity_.get(i) - options_.sat)));
    });
    if (velocity_.get(goalIndex) <= 0) {
      throw InvalidArgument("the goal " + engine::toString<N>(goalCell) + " lies in an obstacle");
    }
  } else if (obstacles_) {
    mergeObstacles<GridT>(velocity_, *obstacles_, options_.sat, obstacleDistance(), options_.solveOptions.threads);
    if (velocity_.get(goalIndex) <= 0) {
      throw InvalidArgument("the goal " + engine::toString<N>(goalCell) + " lies in an obstacle");
    }
  }
  refreshWaveMetric();
  report_.obstacleSeconds = watch.seconds();
  watch.restart();
  if (!options_.fullArrival) {
    arrival_.fill(std::numeric_limits<double>::infinity());
    report_.secondWaveSeconds = 0.0;
    return;
  }
  solvers::Problem<Grid> problem(velocity_);
  problem.addSource(goalCell, 0.0);
  if (waveMetric()) problem.setMetric(*waveMetric());
  auto solution = solvers::solve(problem, options_.solver, options_.solverParams, options_.solveOptions);
  arrival_ = std::move(solution.arrival);
  report_.secondWave = solution.report;
  report_.secondWaveSeconds = watch.seconds();
}

template <int N, class GridT>
Reproduction<N> FmlModel<N, GridT>::reproduce(const engine::WorldPoint<N>& start, const DescentOptions& options) const {
  if (!options_.fullArrival) return query(start, options);
  return descend(arrival_, velocity_, goal_, start, descentOptions(options), waveMetric());
}

template <int N, class GridT>
engine::WorldPoint<N> FmlModel<N, GridT>::descentDirection(const engine::WorldPoint<N>& p) const {
  DescentOptions one;
  one.maxSteps = 1;
  const Reproduction<N> r = reproduce(p, one);
  if (r.path.size() < 2) return engine::WorldPoint<N>::Zero();
  const engine::WorldPoint<N> step = r.path[1] - r.path[0];  // an unwrapped path: the short way round
  const double length = step.norm();
  return length > 0 ? engine::WorldPoint<N>(step / length) : engine::WorldPoint<N>::Zero();
}

template <int N, class GridT>
Reproduction<N> FmlModel<N, GridT>::query(const engine::WorldPoint<N>& start, const DescentOptions& options,
                                          QueryReport* report) const {
  const DescentOptions o = descentOptions(options);
  const auto& g = geometry();
  if (!start.allFinite()) throw InvalidArgument("start has a non-finite coordinate");
  const engine::Coord<N> startCell = g.nearestCellOf(start);
  solvers::Problem<Grid> problem(velocity_);
  problem.addSource(goalCell(), 0.0);
  if (waveMetric()) problem.setMetric(*waveMetric());
  const bool usable = g.contains(startCell) && velocity_.get(velocity_.layout().indexOf(startCell)) > 0;
  if (usable) {
    // The descent from the start moves to lower T only, so it needs the cells
    // below T(start): final once the start's cell is accepted. The stencil
    // around the start must be final too, so stop at its corners as well.
    for (int code = 0; code < (1 << N); ++code) {
      engine::Coord<N> c = startCell;
      for (int a = 0; a < N; ++a) {
        c[a] += ((code >> a) & 1) ? 1 : -1;
        // Around a periodic axis (the interpolation reads across it); clamped on the others.
        c[a] = g.periodic(a) ? (c[a] + g.extent(a)) % g.extent(a) : std::clamp<std::int64_t>(c[a], 0, g.extent(a) - 1);
      }
      if (velocity_.get(velocity_.layout().indexOf(c)) > 0) problem.stopWhenAccepted(c);
    }
    problem.stopWhenAccepted(startCell);
  }
  auto solution = solvers::solve(problem, options_.solver, options_.solverParams, options_.solveOptions);
  if (report) {
    report->wave = solution.report;
    if constexpr (engine::isDenseGrid<GridT>) {
      report->touchedFraction = static_cast<double>(solution.report.acceptedCells) / static_cast<double>(g.cellCount());
    } else {
      report->touchedFraction =
          static_cast<double>(solution.arrival.allocatedTiles()) / static_cast<double>(solution.arrival.tileCount());
    }
  }
  return descend(solution.arrival, velocity_, goal_, start, o, waveMetric());
}

template class FmlModel<2>;
template class FmlModel<3>;
template class FmlModel<4>;
template class FmlModel<2, engine::TiledGrid2d>;
template class FmlModel<3, engine::TiledGrid3d>;
template class FmlModel<4, engine::TiledGrid4d>;

}  // namespace eikon::fml
