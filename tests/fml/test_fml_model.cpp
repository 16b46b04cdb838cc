#include "eikon/engine/distance_transform.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace eikon;
using eikon::test::forEachCell;

namespace {

template <int N>
engine::WorldPoint<N> point(std::initializer_list<double> xs) {
  engine::WorldPoint<N> p;
  int a = 0;
  for (double x : xs) p[a++] = x;
  return p;
}

// Largest distance from a point of `path` to the nearest point of `reference`.
template <int N>
double directedHausdorff(const std::vector<engine::WorldPoint<N>>& path,
                         const std::vector<engine::WorldPoint<N>>& reference) {
  double worst = 0;
  for (const auto& p : path) {
    double best = test::inf;
    for (const auto& q : reference) best = std::min(best, (p - q).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

// Every cell centre of a lattice over the grid, as starts.
template <int N>
std::vector<engine::WorldPoint<N>> lattice(const engine::GridGeometry<N>& g, int perAxis) {
  std::vector<engine::WorldPoint<N>> starts;
  engine::Coord<N> k{};
  for (;;) {
    engine::Coord<N> cell;
    for (int a = 0; a < N; ++a) cell[a] = (g.extent(a) - 1) * k[a] / (perAxis - 1);
    starts.push_back(g.worldOf(cell));
    int a = 0;
    while (a < N && ++k[a] == perAxis) k[a++] = 0;
    if (a == N) break;
  }
  return starts;
}

}  // namespace

TEST_CASE("rasterise: a segment visits a face-connected chain of cells from end to end", "[fml][rasterise]") {
  const engine::GridGeometry<2> g({50, 40}, {0.5, 0.5}, point<2>({-3.0, 2.0}));
  const auto a = point<2>({-2.9, 2.3}), b = point<2>({17.2, 19.1});
  std::vector<engine::Coord<2>> cells;
  fml::forEachCellOnSegment<2>(g, a, b, [&](const engine::Coord<2>& c) { cells.push_back(c); });
  REQUIRE(cells.front() == g.nearestCellOf(a));
  REQUIRE(cells.back() == g.nearestCellOf(b));
  for (std::size_t k = 1; k < cells.size(); ++k) {
    REQUIRE(std::abs(cells[k][0] - cells[k - 1][0]) + std::abs(cells[k][1] - cells[k - 1][1]) == 1);
  }
  // Every cell the segment passes through densely sampled is in the chain.
  std::set<engine::Coord<2>> chain(cells.begin(), cells.end());
  REQUIRE(chain.size() == cells.size());
  for (int k = 0; k <= 10000; ++k) {
    const auto p = a + (b - a) * (k / 10000.0);
    REQUIRE(chain.count(g.nearestCellOf(p)) == 1);
  }
}

TEST_CASE("rasterise: sparse demonstrations leave no gap in 4-D", "[fml][rasterise]") {
  const engine::GridGeometry<4> g({12, 12, 12, 12});
  fml::Demonstration<4> demo;
  demo.points = {point<4>({0.2, 0.1, 0.0, 0.3}), point<4>({10.8, 7.3, 3.1, 11.0}), point<4>({1.0, 11.0, 9.0, 2.0})};
  const auto mask = fml::rasteriseDemonstrations(fml::Experience<4>({demo}), g);
  for (int k = 0; k <= 4000; ++k) {
    const double s = k / 2000.0;
    const auto p = s <= 1 ? demo.points[0] + (demo.points[1] - demo.points[0]) * s
                          : demo.points[1] + (demo.points[2] - demo.points[1]) * (s - 1);
    REQUIRE(mask.at(g.nearestCellOf(p)) == 1);
  }
}

TEST_CASE("workspace: box plus margin on square cells", "[fml][workspace]") {
  const std::pair<engine::WorldPoint<2>, engine::WorldPoint<2>> box{point<2>({-50, -10}), point<2>({0, 30})};
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{250, 185};
  spec.margin = 5.0;
  const auto g = fml::makeWorkspace<2>(box, spec);
  REQUIRE(g.shape() == engine::Coord<2>{250, 185});
  REQUIRE(g.spacing()[0] == g.spacing()[1]);
  for (int a = 0; a < 2; ++a) {
    REQUIRE(g.origin()[a] <= box.first[a] - 5.0 + 1e-9);
    REQUIRE(g.origin()[a] + g.spacing()[a] * static_cast<double>(g.extent(a) - 1) >= box.second[a] + 5.0 - 1e-9);
  }
  fml::WorkspaceSpec<2> bySize;
  bySize.cellSize = 0.5;
  bySize.margin = 0.0;
  const auto h = fml::makeWorkspace<2>(box, bySize);
  REQUIRE(h.shape() == engine::Coord<2>{101, 81});
  REQUIRE_THROWS_WITH(fml::makeWorkspace<2>(box, {}), Catch::Contains("either as cells per axis or as a cell size"));
  fml::WorkspaceSpec<2> tiny;
  tiny.cells = engine::Coord<2>{1, 10};
  REQUIRE_THROWS_WITH(fml::makeWorkspace<2>(box, tiny), Catch::Contains("at least 2 cells"));
}

TEST_CASE("velocity map: sat outside the tube, 1 on its medial line, exact ball radius", "[fml][velocity]") {
  const engine::GridGeometry<2> g({81, 61}, {0.5, 0.5});
  engine::DenseGrid<std::uint8_t, 2> cells(g, 0);
  for (int i = 10; i <= 70; ++i) cells.at({i, 30}) = 1;  // a horizontal line
  fml::VelocityOptions o;
  o.aoi = 8;
  o.sat = 0.2;
  for (auto wave : {fml::FirstWave::Exact, fml::FirstWave::Solver}) {
    o.firstWave = wave;
    fml::VelocityReport report;
    const auto f = fml::demonstrationVelocity(cells, o, &report);
    const auto d = engine::distanceToMask(cells);
    std::int64_t tube = 0;
    forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>&) {
      REQUIRE(f[i] >= o.sat);
      REQUIRE(f[i] <= 1.0);
      if (d[i] > 8 * 0.5 + 1e-9) REQUIRE(f[i] == o.sat);
      if (d[i] <= 8 * 0.5 + 1e-9) ++tube;
      if (d[i] <= 8 * 0.5 + 1e-9 && d[i] > 0) REQUIRE(f[i] > o.sat);
    });
    REQUIRE(report.tubeCells == tube);
    // Far from the ends the tube is a band: F_p is the distance to its edge
    // (exact here up to the scheme's first-order error), peaked on the line.
    REQUIRE(f.at({40, 30}) == Approx(1.0));
    const double slope = (1.0 - o.sat) / (f.at({40, 30}) - o.sat);
    for (int j = 23; j <= 37; ++j) {
      const double expected = o.sat + (1.0 - o.sat) * (9.0 - std::abs(j - 30)) / 9.0;
      REQUIRE(f.at({40, j}) == Approx(expected).margin(wave == fml::FirstWave::Exact ? 1e-12 : 0.02 * slope));
    }
  }
  fml::VelocityOptions bad = o;
  bad.sat = 1.0;
  REQUIRE_THROWS_WITH(fml::demonstrationVelocity(cells, bad), Catch::Contains("sat is 1; it must lie in [1e-06, 1)"));
  bad = o;
  bad.aoi = -1;
  REQUIRE_THROWS_WITH(fml::demonstrationVelocity(cells, bad), Catch::Contains("aoi"));
  bad = o;
  bad.aoi = 500;
  REQUIRE_THROWS_WITH(fml::demonstrationVelocity(cells, bad), Catch::Contains("covers the whole workspace"));
  bad = o;
  bad.solver = "no-such-solver";
  REQUIRE_THROWS_WITH(fml::demonstrationVelocity(cells, bad), Catch::Contains("no-such-solver"));
  engine::DenseGrid<std::uint8_t, 2> empty(g, 0);
  REQUIRE_THROWS_WITH(fml::demonstrationVelocity(empty, o), Catch::Contains("no grid cell is on a demonstration"));
}

TEST_CASE("velocity map: obstacles merge as min(F_o,sat, F) near them only", "[fml][velocity]") {
  const engine::GridGeometry<2> g({60, 60});
  engine::DenseGrid<double, 2> f(g, 0.7);
  engine::DenseGrid<std::uint8_t, 2> obstacles(g, 0);
  obstacles.at({30, 30}) = 1;
  fml::mergeObstacles(f, obstacles, 0.1, 5.0);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    const double d = (g.worldOf(c) - g.worldOf({30, 30})).norm();
    const double expected = d < 5.0 ? 0.1 * d / 5.0 : 0.7;
    REQUIRE(f[i] == Approx(expected).margin(1e-12));
  });
  engine::DenseGrid<std::uint8_t, 2> other(engine::GridGeometry<2>({10, 10}), 0);
  REQUIRE_THROWS_WITH(fml::mergeObstacles(f, other, 0.1, 5.0), Catch::Contains("does not match"));
  REQUIRE_THROWS_WITH(fml::mergeObstacles(f, obstacles, 0.1, 0.0), Catch::Contains("distance"));
}

TEMPLATE_TEST_CASE_SIG("fml: every reproduction reaches the goal, from the demonstrations and a lattice",
                       "[fml][model]", ((int N), N), 2, 3, 4) {
  const auto experience = fml::syntheticDemonstrations<N>(4, 300, 7);
  fml::WorkspaceSpec<N> spec;
  engine::Coord<N> cells;
  cells.fill(N == 2 ? 120 : (N == 3 ? 40 : 18));
  spec.cells = cells;
  const auto g = fml::makeWorkspace<N>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = N == 2 ? 10 : 3;
  o.sat = 0.1;
  const auto model = fml::FmlModel<N>::learn(experience, g, o);
  REQUIRE(model.report().secondWave.status == solvers::SolveStatus::Converged);
  REQUIRE(model.arrival().at(model.goalCell()) == 0.0);
  const double h = g.spacing()[0];
  for (const auto& demo : experience.demonstrations()) {
    const auto r = model.reproduce(demo.points.front());
    REQUIRE(r.status == fml::ReproductionStatus::Reached);
    REQUIRE((r.path.back() - model.goal()).norm() == 0.0);
    // Reproductions follow the demonstrations: within the tube of all demos.
    std::vector<engine::WorldPoint<N>> all;
    for (const auto& other : experience.demonstrations()) all.insert(all.end(), other.points.begin(), other.points.end());
    REQUIRE(directedHausdorff<N>(r.path, all) < o.aoi * h);
  }
  for (const auto& start : lattice<N>(g, N == 2 ? 9 : 4)) {
    const auto r = model.reproduce(start);
    INFO("start " << start.transpose());
    REQUIRE(r.status == fml::ReproductionStatus::Reached);
    REQUIRE(r.steps > 0);
    for (std::size_t k = 1; k < r.path.size(); ++k) REQUIRE((r.path[k] - r.path[k - 1]).norm() <= 1.5 * h * std::sqrt(N));
  }
}

TEST_CASE("fml: an added obstacle updates F and T, and reproductions go around it", "[fml][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(5, 400, 3);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{150, 120};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 12;
  auto model = fml::FmlModel<2>::learn(experience, g, o);
  const auto before = model.reproduce(experience.demonstrations()[0].points.front());
  REQUIRE(before.reached());
  // A disc on the middle of the first reproduction's path.
  const auto centre = before.path[before.path.size() / 2];
  engine::DenseGrid<std::uint8_t, 2> obstacles(g, 0);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    if ((g.worldOf(c) - centre).norm() < 4.0) obstacles[i] = 1;
  });
  model.setObstacles(obstacles);
  REQUIRE(model.demoVelocity().at(g.nearestCellOf(centre)) > 0.1);
  REQUIRE(model.velocity().at(g.nearestCellOf(centre)) == 0.0);
  REQUIRE(std::isinf(model.arrival().at(g.nearestCellOf(centre))));
  const auto after = model.reproduce(experience.demonstrations()[0].points.front());
  REQUIRE(after.reached());
  for (const auto& p : after.path) REQUIRE(obstacles.at(g.nearestCellOf(p)) == 0);
  REQUIRE(after.length > before.length);
  // Removing it restores the original field exactly.
  model.setObstacles(std::nullopt);
  REQUIRE(model.reproduce(experience.demonstrations()[0].points.front()).path == before.path);

  // Obstacles over the goal are refused, and the model stays as it was.
  engine::DenseGrid<std::uint8_t, 2> overGoal(g, 0);
  overGoal.at(model.goalCell()) = 1;
  const auto velocity = model.velocity();
  REQUIRE_THROWS_WITH(model.setObstacles(overGoal), Catch::Matchers::Contains("lies in an obstacle"));
  CHECK_FALSE(model.obstacles());
  CHECK(std::equal(velocity.values().begin(), velocity.values().end(), model.velocity().values().begin()));
  CHECK(model.reproduce(experience.demonstrations()[0].points.front()).path == before.path);
}

TEST_CASE("fml: starts that cannot reach the goal get a status, bad input an error", "[fml][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(3, 200, 5);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{100, 80};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  // A closed ring around one corner region.
  engine::DenseGrid<std::uint8_t, 2> obstacles(g, 0);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    const double r = std::hypot(static_cast<double>(c[0] - 90), static_cast<double>(c[1] - 70));
    if (r > 4 && r < 6.5) obstacles[i] = 1;
  });
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 8;
  const auto model = fml::FmlModel<2>::learn(experience, g, o, &obstacles);
  REQUIRE(model.report().secondWave.status == solvers::SolveStatus::Unreachable);
  REQUIRE(model.reproduce(g.worldOf({90, 70})).status == fml::ReproductionStatus::Unreachable);
  REQUIRE(model.reproduce(g.worldOf({95, 70})).status == fml::ReproductionStatus::InObstacle);
  REQUIRE(model.reproduce(g.worldOf({500, 70})).status == fml::ReproductionStatus::OutsideWorkspace);
  REQUIRE(model.reproduce(g.worldOf({10, 10})).reached());
  engine::WorldPoint<2> nan = g.worldOf({10, 10});
  nan[1] = std::nan("");
  REQUIRE_THROWS_WITH(model.reproduce(nan), Catch::Contains("start has a non-finite coordinate"));
  fml::DescentOptions big;
  big.stepFraction = 2;
  REQUIRE_THROWS_WITH(model.reproduce(g.worldOf({10, 10}), big), Catch::Contains("descent step"));
  engine::DenseGrid<std::uint8_t, 2> onGoal(g, 0);
  onGoal.at(model.goalCell()) = 1;
  REQUIRE_THROWS_WITH(fml::FmlModel<2>::learn(experience, g, o, &onGoal), Catch::Contains("goal"));
  fml::LearnOptions badSolver = o;
  badSolver.solver = "dijkstra-please";
  REQUIRE_THROWS_WITH(fml::FmlModel<2>::learn(experience, g, badSolver), Catch::Contains("dijkstra-please"));
}

TEST_CASE("fml: solvers agree on the learned arrival field", "[fml][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 300, 11);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{120, 100};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 10;
  o.solver = "fmm";
  const auto reference = fml::FmlModel<2>::learn(experience, g, o);
  for (const char* name : {"lsm", "fsm", "fim", "ufmm", "pufmm", "auto"}) {
    fml::LearnOptions other = o;
    other.solver = name;
    const auto m = fml::FmlModel<2>::learn(experience, g, other);
    double worst = 0;
    for (engine::Index i = 0; i < g.cellCount(); ++i) {
      worst = std::max(worst, std::abs(m.arrival()[i] - reference.arrival()[i]) / std::max(1.0, reference.arrival()[i]));
    }
    INFO(name);
    // Exact solvers converge to the same discrete solution; the untidy queues stay within 1 %.
    const bool untidy = std::string(name) == "ufmm" || std::string(name) == "pufmm" || std::string(name) == "auto";
    REQUIRE(worst < (untidy ? 1e-2 : 1e-6));
    for (const auto& demo : experience.demonstrations()) REQUIRE(m.reproduce(demo.points.front()).reached());
  }
}

TEST_CASE("fml: the authors' variant adds the tube to the obstacle map and joins around obstacles", "[fml][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 400, 9);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{140, 110};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  fml::LearnOptions paper = fml::LearnOptions::paper();
  paper.aoi = 10;
  fml::LearnOptions authors = paper;
  authors.variant = fml::Variant::Authors;
  // Without obstacles both are the same algorithm.
  const auto a0 = fml::FmlModel<2>::learn(experience, g, paper);
  const auto b0 = fml::FmlModel<2>::learn(experience, g, authors);
  REQUIRE(std::equal(a0.arrival().values().begin(), a0.arrival().values().end(), b0.arrival().values().begin()));
  // A disc across every demonstration's middle.
  const auto centre = experience.demonstrations()[0].points[200];
  engine::DenseGrid<std::uint8_t, 2> disc(g, 0);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    if ((g.worldOf(c) - centre).norm() < 3.0) disc[i] = 1;
  });
  const auto a = fml::FmlModel<2>::learn(experience, g, paper, &disc);
  const auto b = fml::FmlModel<2>::learn(experience, g, authors, &disc);
  // On the same tube, adding never undercuts the paper's minimum.
  auto minimum = b.demoVelocity();
  fml::mergeObstacles(minimum, disc, authors.sat, b.obstacleDistance());
  std::int64_t faster = 0;
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>&) {
    if (disc[i]) {
      REQUIRE(a.velocity()[i] == 0.0);
      REQUIRE(b.velocity()[i] == 0.0);
    } else {
      REQUIRE(b.velocity()[i] >= minimum[i] - 1e-12);
      faster += b.velocity()[i] > minimum[i] + 1e-9 ? 1 : 0;
    }
  });
  REQUIRE(faster > 0);
  for (const auto& demo : experience.demonstrations()) {
    for (const auto* m : {&a, &b}) {
      const auto r = m->reproduce(demo.points.front());
      REQUIRE(r.reached());
      for (const auto& p : r.path) REQUIRE(disc.at(g.nearestCellOf(p)) == 0);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("fml on tiled grids: the same F and T as on dense grids, and every reproduction reaches the goal",
                       "[fml][tiled]", ((int N), N), 2, 4) {
  using Tiled = engine::TiledGrid<double, N>;
  const auto experience = fml::syntheticDemonstrations<N>(4, 300, 7);
  fml::WorkspaceSpec<N> spec;
  engine::Coord<N> cells;
  cells.fill(N == 2 ? 150 : 24);
  spec.cells = cells;
  const auto g = fml::makeWorkspace<N>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = N == 2 ? 12 : 3;
  for (auto wave : {fml::FirstWave::Solver, fml::FirstWave::Exact}) {
    o.firstWave = wave;
    const auto dense = fml::FmlModel<N>::learn(experience, g, o);
    const auto tiled = fml::FmlModel<N, Tiled>::learn(experience, g, o);
    std::int64_t differing = 0;
    test::forEachCell<N>(g, [&](engine::Index i, const engine::Coord<N>& c) {
      const engine::Index t = tiled.velocity().layout().indexOf(c);
      differing += dense.velocity()[i] != tiled.velocity().get(t);
      differing += dense.arrival()[i] != tiled.arrival().get(t);
    });
    REQUIRE(differing == 0);
    // F is stored only where it differs from sat: the tube's tiles.
    REQUIRE(tiled.velocity().allocatedTiles() < tiled.velocity().tileCount());
    for (const auto& demo : experience.demonstrations()) {
      const auto a = dense.reproduce(demo.points.front());
      const auto b = tiled.reproduce(demo.points.front());
      REQUIRE(b.reached());
      REQUIRE(a.path == b.path);
    }
  }
}

TEST_CASE("fml: a query's own early-stopped wave reaches the goal and touches part of the grid", "[fml][tiled]") {
  using Tiled = engine::TiledGrid<double, 4>;
  const auto experience = fml::syntheticDemonstrations<4>(4, 300, 21);
  fml::WorkspaceSpec<4> spec;
  spec.cells = engine::Coord<4>{24, 24, 24, 24};
  const auto g = fml::makeWorkspace<4>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 3;
  o.fullArrival = false;
  const auto model = fml::FmlModel<4, Tiled>::learn(experience, g, o);
  REQUIRE(model.arrival().allocatedTiles() == 0);  // no T until a query asks
  // A start halfway along a demonstration: its query stops well before the wave covers the grid.
  const auto& demo = experience.demonstrations()[0].points;
  fml::QueryReport report;
  const auto r = model.query(demo[demo.size() / 2], {}, &report);
  REQUIRE(r.reached());
  REQUIRE(report.wave.status == solvers::SolveStatus::StoppedEarly);
  REQUIRE(report.touchedFraction > 0.0);
  REQUIRE(report.touchedFraction < 0.5);
  // reproduce() uses the same per-query wave, and the starts of every demonstration reach the goal.
  for (const auto& d : experience.demonstrations()) REQUIRE(model.reproduce(d.points.front()).reached());
}

TEST_CASE("LearnOptions: direction-aware by default, the paper's settings one call away, one check of a choice",
          "[fml][options]") {
  const fml::LearnOptions d;
  CHECK(d.metric == fml::MetricKind::Anisotropic);
  CHECK((d.aoi == 3.0 && d.sat == 0.005 && d.anisotropy == 10.0 && !d.autoParameters));
  const fml::LearnOptions p = fml::LearnOptions::paper();
  CHECK(p.metric == fml::MetricKind::Isotropic);
  CHECK((p.aoi == 25.0 && p.sat == 0.1));
  fml::LearnChoice c;
  c.paper = true;
  CHECK(fml::chooseLearnOptions(c).aoi == 25.0);
  c.sat = 0.2;
  CHECK_THROWS_WITH(fml::chooseLearnOptions(c, "--"), Catch::Contains("--paper sets --aoi, --sat and --metric"));
  c.paper = false;
  const fml::LearnOptions chosen = fml::chooseLearnOptions(c);
  CHECK((chosen.sat == 0.2 && chosen.aoi == 3.0 && chosen.metric == fml::MetricKind::Anisotropic));
  c.aoi = -2;
  CHECK_THROWS_WITH(fml::chooseLearnOptions(c, "--"), Catch::Contains("--aoi is -2"));
  c.aoi.reset();
  c.anisotropy = 0.5;
  CHECK_THROWS_WITH(fml::chooseLearnOptions(c), Catch::Contains("anisotropy is 0.5"));
  // The default metric needs a riemannian solver: refused before any work, naming those that are.
  fml::LearnOptions ufmm;
  ufmm.solver = "ufmm";
  CHECK_THROWS_WITH(fml::checkLearnSolver(ufmm, 2), Catch::Contains("'ufmm' solves isotropic problems only") && Catch::Contains("fmm"));
  ufmm.metric = fml::MetricKind::Isotropic;
  CHECK_NOTHROW(fml::checkLearnSolver(ufmm, 2));
  // lsm solves a metric in 2-D only: a 4-D learn (the arm's) is refused, naming the solvers that do.
  fml::LearnOptions lsm;
  lsm.solver = "lsm";
  CHECK_NOTHROW(fml::checkLearnSolver(lsm, 2));
  CHECK_THROWS_WITH(fml::checkLearnSolver(lsm, 4), Catch::Contains("'lsm' solves Riemannian problems in up to 2 dimensions") &&
                                                       Catch::Contains("in 4-D: fmm, fmm-binary, fim"));
}
