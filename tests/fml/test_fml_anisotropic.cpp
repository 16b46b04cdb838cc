// Direction-aware FML (fml/direction_field.hpp): the second wave on a metric
// that travels along the demonstrated direction; reproductions along −M⁻¹∇T.

#include "eikon/error.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/model_io.hpp"
#include "eikon/fml_io/npy_io.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <utility>

using namespace eikon;
using Catch::Matchers::Contains;
using P2 = engine::WorldPoint<2>;

namespace {

// Seven straight demonstrations along −x from x = 10 to 0, y = 0.05 (d − 3):
// a tube whose ridge of highest speed lies between them.
fml::Experience<2> parallelLines() {
  std::vector<fml::Demonstration<2>> demos;
  for (int d = 0; d < 7; ++d) {
    fml::Demonstration<2> demo;
    for (int k = 0; k <= 100; ++k) {
      demo.points.push_back(P2(10.0 - 0.1 * k, 0.05 * (d - 3)));
      demo.times.push_back(0.1 * k);
    }
    demos.push_back(std::move(demo));
  }
  return fml::Experience<2>(std::move(demos));
}

template <int N>
fml::WorkspaceSpec<N> cubeCells(std::int64_t n) {
  fml::WorkspaceSpec<N> spec;
  spec.cells = test::cube<N>(n);
  return spec;
}

fml::LearnOptions anisotropic(double aoi, double sat, double ratio = 10.0) {
  fml::LearnOptions o;
  o.aoi = aoi;
  o.sat = sat;
  o.metric = fml::MetricKind::Anisotropic;
  o.anisotropy = ratio;
  return o;
}

// The largest and the mean angle (degrees) between the descent direction and −x over the
// demonstrations' points with 1 < x < 9.
std::pair<double, double> lean(const fml::FmlModel<2>& model, const fml::Experience<2>& e) {
  double worst = 0, sum = 0;
  int n = 0;
  for (const auto& d : e.demonstrations()) {
    for (const P2& p : d.points) {
      if (p[0] <= 1.0 || p[0] >= 9.0) continue;
      const P2 u = model.descentDirection(p);
      const double angle = std::acos(std::clamp(-u[0], -1.0, 1.0)) * 180.0 / M_PI;
      worst = std::max(worst, angle);
      sum += angle;
      ++n;
    }
  }
  return {worst, sum / n};
}

}  // namespace

TEST_CASE("anisotropic fml: the motion follows the demonstrated direction where isotropic T leans to the ridge",
          "[fml][anisotropic]") {
  const fml::Experience<2> e = parallelLines();
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{120, 40};
  const auto g = fml::makeWorkspace<2>(e.bounds(), spec);
  fml::LearnOptions iso = fml::LearnOptions::paper();
  iso.aoi = 5;
  iso.sat = 0.05;
  const auto isotropic = fml::FmlModel<2>::learn(e, g, iso);
  const auto directed = fml::FmlModel<2>::learn(e, g, anisotropic(5, 0.05));
  REQUIRE(directed.metric());
  CHECK_FALSE(isotropic.metric());
  // −M⁻¹∇T divides T's transverse slope by R² (measured: 3.3° mean, 9.8° worst); the isotropic
  // gradient points at the ridge (measured: 18.7° mean, 32.7° on the rows beside it).
  const auto [directedWorst, directedMean] = lean(directed, e);
  const auto [isotropicWorst, isotropicMean] = lean(isotropic, e);
  CHECK(directedMean < 5.0);
  CHECK(directedWorst < 12.0);
  CHECK(isotropicMean > 12.0);
  CHECK(isotropicWorst > 25.0);
  // Off the tube the metric is the identity; on the demonstrations it has the ratio R: eigenvalues 1 and R².
  const auto& m = *directed.metric();
  const auto on = m.at(g.nearestCellOf(P2(5.0, 0.0)));
  CHECK(on(0, 0) == Approx(1.0).margin(1e-9));
  CHECK(on(1, 1) == Approx(100.0).epsilon(1e-9));
  CHECK(m.at(engine::Coord<2>{0, 0}) == engine::SymMatrix<2>::scaledIdentity(1.0));
  CHECK(directed.report().directionSeconds > 0);
}

TEMPLATE_TEST_CASE_SIG("anisotropic fml: every reproduction reaches the goal, from the demonstrations and a lattice",
                       "[fml][anisotropic]", ((int N), N), 2, 3, 4) {
  const auto experience = fml::syntheticDemonstrations<N>(4, 300, 7);
  const auto g = fml::makeWorkspace<N>(experience.bounds(), cubeCells<N>(N == 2 ? 120 : (N == 3 ? 36 : 16)));
  const auto model = fml::FmlModel<N>::learn(experience, g, anisotropic(N == 2 ? 6 : 3, 0.02));
  REQUIRE(model.report().secondWave.status == solvers::SolveStatus::Converged);
  REQUIRE(model.arrival().at(model.goalCell()) == 0.0);
  for (const auto& demo : experience.demonstrations()) {
    const auto r = model.reproduce(demo.points.front());
    REQUIRE(r.status == fml::ReproductionStatus::Reached);
    REQUIRE((r.path.back() - model.goal()).norm() == 0.0);
  }
  const int perAxis = N == 2 ? 9 : 4;
  engine::Coord<N> k{};
  for (;;) {
    engine::Coord<N> cell;
    for (int a = 0; a < N; ++a) cell[a] = (g.extent(a) - 1) * k[a] / (perAxis - 1);
    const auto r = model.reproduce(g.worldOf(cell));
    INFO("start cell " << engine::toString<N>(cell));
    REQUIRE(r.status == fml::ReproductionStatus::Reached);
    int a = 0;
    while (a < N && ++k[a] == perAxis) k[a++] = 0;
    if (a == N) break;
  }
}

TEST_CASE("anisotropic fml: tiled and dense grids give the same metric, F, T and reproductions", "[fml][anisotropic]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 300, 7);
  const auto g = fml::makeWorkspace<2>(experience.bounds(), cubeCells<2>(150));
  const auto o = anisotropic(8, 0.05);
  const auto dense = fml::FmlModel<2>::learn(experience, g, o);
  const auto tiled = fml::FmlModel<2, engine::TiledGrid2d>::learn(experience, g, o);
  std::int64_t differing = 0;
  test::forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    const engine::Index t = tiled.velocity().layout().indexOf(c);
    differing += dense.arrival()[i] != tiled.arrival().get(t);
    differing += !(dense.metric()->get(i) == tiled.metric()->get(t));
  });
  CHECK(differing == 0);
  CHECK(tiled.metric()->allocatedTiles() < tiled.metric()->tileCount());  // the identity off the tube
  for (const auto& demo : experience.demonstrations()) {
    CHECK(dense.reproduce(demo.points.front()).path == tiled.reproduce(demo.points.front()).path);
  }
  // A query's own early-stopped wave on the metric descends the same way.
  auto perQuery = o;
  perQuery.fullArrival = false;
  const auto lazy = fml::FmlModel<2>::learn(experience, g, perQuery);
  const auto start = experience.demonstrations()[2].points.front();
  CHECK(lazy.query(start).reached());
}

TEST_CASE("anisotropic fml: bad options and mismatched models are errors", "[fml][anisotropic][errors]") {
  const auto experience = fml::syntheticDemonstrations<2>(3, 200, 3);
  const auto g = fml::makeWorkspace<2>(experience.bounds(), cubeCells<2>(60));
  auto o = anisotropic(5, 0.05, 0.5);
  CHECK_THROWS_WITH(fml::FmlModel<2>::learn(experience, g, o), Contains("anisotropy is 0.5; it must lie in [1, 10000]"));
  o = anisotropic(5, 0.05);
  o.solver = "ufmm";  // isotropic only
  CHECK_THROWS_WITH(fml::FmlModel<2>::learn(experience, g, o), Contains("fmm"));
  CHECK(fml::parseMetricKind("anisotropic") == fml::MetricKind::Anisotropic);
  CHECK_THROWS_WITH(fml::parseMetricKind("curved", "--metric"),
                    Contains("--metric must be 'isotropic' or 'anisotropic', got 'curved'"));
  const auto model = fml::FmlModel<2>::learn(experience, g, anisotropic(5, 0.05));
  // Rebuilt from F_demo: an anisotropic model needs its metric, an isotropic one has none.
  CHECK_THROWS_WITH(fml::FmlModel<2>(model.demoVelocity(), model.goal(), model.options()),
                    Contains("an anisotropic model needs its metric"));
  fml::LearnOptions iso = model.options();
  iso.metric = fml::MetricKind::Isotropic;
  CHECK_THROWS_WITH(fml::FmlModel<2>(model.demoVelocity(), model.goal(), iso, std::nullopt, *model.metric()),
                    Contains("an isotropic model has no metric"));
  const fml::FmlModel<2> rebuilt(model.demoVelocity(), model.goal(), model.options(), std::nullopt, *model.metric());
  const auto start = experience.demonstrations()[0].points.front();
  CHECK(rebuilt.reproduce(start).path == model.reproduce(start).path);
}

TEST_CASE("anisotropic fml: a saved model loads with its metric and descends the same way", "[fml_io][anisotropic]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 200, 5);
  const auto g = fml::makeWorkspace<2>(experience.bounds(), cubeCells<2>(64));
  const auto saved = fml::FmlModel<2>::learn(experience, g, anisotropic(5, 0.05, 7.5));
  const auto dir = test::scratchDir("anisotropic-model") / "m";
  fml_io::saveModel(saved, dir.string());
  for (const char* f : {"metric_00.npy", "metric_01.npy", "metric_11.npy"}) {
    CHECK(std::filesystem::is_regular_file(dir / f));
    CHECK(fml_io::isModelEntry(f));
  }
  const auto loaded = fml_io::loadModel<2>(dir.string()).model;
  CHECK(loaded.options().metric == fml::MetricKind::Anisotropic);
  CHECK(loaded.options().anisotropy == 7.5);
  REQUIRE(loaded.metric());
  saved.metric()->layout().forEachIndex([&](engine::Index i) {
    if (!(saved.metric()->get(i) == loaded.metric()->get(i))) FAIL("the metric differs at index " << i);
  });
  for (const auto& demo : experience.demonstrations()) {
    CHECK(loaded.reproduce(demo.points.front()).path == saved.reproduce(demo.points.front()).path);
  }
  // An entry that makes a cell's matrix indefinite is refused, naming the cell.
  auto m01 = fml_io::readNpy((dir / "metric_01.npy").string());
  m01.values[0] = 5.0;  // m00 = m11 = 1 off the tube: det 1 - 25 < 0
  fml_io::writeNpy((dir / "metric_01.npy").string(), m01.shape, m01.values.data());
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()),
                    Contains("the metric (fields metric_IJ) at cell (0, 0): is not positive definite"));
  std::filesystem::remove(dir / "metric_11.npy");
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()), Contains("metric_11.npy"));
  std::filesystem::remove_all(dir.parent_path());
}

TEST_CASE("anisotropic fml: an obstacle on the demonstrations: every start still reaches the goal, around it",
          "[fml][anisotropic]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 300, 7);
  const auto g = fml::makeWorkspace<2>(experience.bounds(), cubeCells<2>(120));
  const auto& demo = experience.demonstrations()[1].points;
  const P2 centre = demo[demo.size() / 2];  // on the tube's ridge, where the stencils are longest
  fml::FmlModel<2>::Mask mask(g, 0);
  fml::rasteriseObstaclesInto<2>(mask, {}, {{centre, 3.0}});
  const auto model = fml::FmlModel<2>::learn(experience, g, anisotropic(8, 0.02), &mask);
  REQUIRE(model.waveMetric());
  REQUIRE(model.waveMetric() != &*model.metric());  // a copy without stencils across the ball
  // Cells whose stencil reaches into the ball lost their anisotropy; the learned metric kept it.
  std::int64_t cleared = 0;
  model.metric()->layout().forEachIndex([&](engine::Index i) {
    cleared += !(model.metric()->get(i) == model.waveMetric()->get(i)) ? 1 : 0;
  });
  CHECK(cleared > 0);
  std::int64_t reached = 0, starts = 0;
  for (std::int64_t i = 0; i < 12; ++i) {
    for (std::int64_t j = 0; j < 12; ++j) {
      const engine::Coord<2> c{(g.extent(0) - 1) * i / 11, (g.extent(1) - 1) * j / 11};
      if (mask.at(c)) continue;
      const auto r = model.reproduce(g.worldOf(c));
      ++starts;
      reached += r.reached() ? 1 : 0;
      for (const P2& p : r.path) REQUIRE((p - centre).norm() > 3.0 - g.spacing()[0]);  // never through the ball
    }
  }
  CHECK(reached == starts);
  for (const auto& d : experience.demonstrations()) CHECK(model.reproduce(d.points.front()).reached());
  // Without the obstacle the learned metric is used as it is.
  auto free = model;
  free.setObstacles(std::nullopt);
  CHECK(free.waveMetric() == &*free.metric());
}

namespace {

// Learns @p e anisotropically at each aoi; the tube and the cells whose
// learned metric is not the identity stay within tubeCellsBound, and the
// memory estimate that uses the bound lies below the worst case's.
template <int N>
void checkTubeBound(const fml::Experience<N>& e, const engine::GridGeometry<N>& g) {
  const engine::SymMatrix<N> identity = engine::SymMatrix<N>::scaledIdentity(1.0);
  for (const double aoi : {1.0, 2.5, 6.0}) {
    INFO(N << "-D, aoi " << aoi);
    const auto options = anisotropic(aoi, 0.05);
    const auto model = fml::FmlModel<N>::learn(e, g, options);
    const double bound = fml::tubeCellsBound<N>(e, g, aoi);
    CHECK(static_cast<double>(model.report().tubeCells) <= bound);
    double anisotropicCells = 0;
    const auto& metric = *model.metric();
    for (engine::Index i = 0; i < g.cellCount(); ++i) anisotropicCells += metric[i] == identity ? 0.0 : 1.0;
    CHECK(anisotropicCells > 0);
    CHECK(anisotropicCells <= bound);
    const double bounded = fml::FmlModel<N>::estimateLearnBytes(g, options, false, &e);
    const double worst = fml::FmlModel<N>::estimateLearnBytes(g, options, false);
    if (bound < 0.5 * static_cast<double>(g.cellCount())) CHECK(bounded < worst);
    CHECK(bounded <= worst);
    // An isotropic learn has no metric to bound.
    const auto isotropic = fml::FmlModel<N>::estimateLearnBytes(g, fml::LearnOptions{}, false, &e);
    CHECK(isotropic == fml::FmlModel<N>::estimateLearnBytes(g, fml::LearnOptions{}, false));
  }
}

}  // namespace

TEST_CASE("anisotropic fml: the memory estimate bounds the learned metric's values by the tube's cells",
          "[fml][anisotropic][memory]") {
  checkTubeBound<2>(parallelLines(), fml::makeWorkspace<2>(parallelLines().bounds(), cubeCells<2>(120)));
  const auto e3 = fml::syntheticDemonstrations<3>(3, 120);
  checkTubeBound<3>(e3, fml::makeWorkspace<3>(e3.bounds(), cubeCells<3>(40)));
  const auto e4 = fml::syntheticDemonstrations<4>(3, 80);
  checkTubeBound<4>(e4, fml::makeWorkspace<4>(e4.bounds(), cubeCells<4>(14)));
  // A tube that covers most of the grid: the bound is every cell.
  const auto g = fml::makeWorkspace<2>(parallelLines().bounds(), cubeCells<2>(12));
  CHECK(fml::tubeCellsBound<2>(parallelLines(), g, 6.0) == static_cast<double>(g.cellCount()));
}
