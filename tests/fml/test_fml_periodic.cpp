// FML on periodic axes (joint angles): the workspace tiles one turn, a
// demonstration crossing the seam is rasterised the short way round, the
// dilation and both waves wrap, the goal is the mean near the seam, and
// reproductions from either side of the seam reach the goal the short way,
// their paths unwrapped. The engine's pieces first: world wrapping and the
// periodic distance transform against brute force.

#include "eikon/engine/distance_transform.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/model_io.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

using namespace eikon;
using Catch::Matchers::Contains;
constexpr double pi = std::numbers::pi;

namespace {

engine::WorldPoint<2> at(double x, double y) { return engine::WorldPoint<2>(x, y); }

// @p count random cells of a 3-D grid (drawn axis by axis from @p seed).
std::vector<engine::Coord<3>> randomCells(const engine::GridGeometry<3>& g, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<engine::Coord<3>> cells;
  for (int k = 0; k < count; ++k) {
    engine::Coord<3> c;
    for (int a = 0; a < 3; ++a) c[a] = static_cast<std::int64_t>(rng() % static_cast<unsigned>(g.extent(a)));
    cells.push_back(c);
  }
  return cells;
}

// The squared world distance from cell @p c to the nearest image of the nearest of @p marked.
double nearestImageSquared(const engine::GridGeometry<3>& g, const std::vector<engine::Coord<3>>& marked,
                           const engine::Coord<3>& c) {
  double best = test::inf;
  for (const auto& m : marked) best = std::min(best, g.worldDelta(g.worldOf(m), g.worldOf(c)).squaredNorm());
  return best;
}

// Angle on axis 0 from 2.7 through the seam at ±pi to -2.7 (wrapped samples,
// as an encoder reports them), while axis 1 goes from 0 to 1.
fml::Experience<2> seamDemos() {
  std::vector<fml::Demonstration<2>> demos;
  for (const double offset : {-0.06, 0.0, 0.06}) {
    fml::Demonstration<2> d;
    for (int k = 0; k <= 40; ++k) {
      const double s = k / 40.0;
      double angle = 2.7 + s * (2 * pi - 5.4) + offset * std::sin(pi * s);
      if (angle >= pi) angle -= 2 * pi;
      d.points.push_back(at(angle, s + offset * std::sin(pi * s)));
    }
    demos.push_back(std::move(d));
  }
  return fml::Experience<2>(std::move(demos));
}

fml::WorkspaceSpec<2> periodicSpec(std::int64_t angleCells) {
  fml::WorkspaceSpec<2> spec;
  spec.cellSize = 2 * pi / static_cast<double>(angleCells);
  spec.periodic[0] = fml::PeriodRange{-pi, pi};
  return spec;
}

}  // namespace

TEST_CASE("geometry: world points wrap into one turn, deltas go the short way, nearest cells wrap", "[engine][periodic]") {
  const engine::GridGeometry<2> g({8, 5}, {0.25, 1.0}, at(0.125, 0.0), {true, false});
  CHECK(g.period(0) == 2.0);
  CHECK(g.periodStart(0) == 0.0);
  CHECK(g.wrapWorld(at(2.5, 7.0))[0] == Approx(0.5));
  CHECK(g.wrapWorld(at(-0.25, 7.0))[0] == Approx(1.75));
  CHECK(g.wrapWorld(at(-0.25, 7.0))[1] == 7.0);  // not periodic: left
  CHECK(g.worldDelta(at(1.9, 0.0), at(0.1, 3.0))[0] == Approx(0.2));
  CHECK(g.worldDelta(at(1.9, 0.0), at(0.1, 3.0))[1] == 3.0);
  CHECK(g.nearestCellOf(at(2.1, 1.0)) == engine::Coord<2>{0, 1});  // nearer the next turn's cell 0
  CHECK(g.nearestCellOf(at(-0.1, 9.0)) == engine::Coord<2>{7, 9});  // the other axis may leave the grid
  CHECK(g.nearestCellOf(at(2e6 + 0.6, 1.0)) == engine::Coord<2>{2, 1});  // a million turns away: its own cell
  CHECK_FALSE(g.contains(g.nearestCellOf(at(std::nan(""), 1.0))));       // NaN stays outside
}

TEST_CASE("distance transform: along a periodic axis the distance is the nearest image's", "[engine][periodic]") {
  const engine::GridGeometry<3> g({9, 7, 6}, {0.5, 1.0, 0.8}, engine::WorldPoint<3>::Zero(), {true, false, true});
  engine::DenseGrid<double, 3> f(g, test::inf);
  const std::vector<engine::Coord<3>> marked = randomCells(g, 4, 2);
  for (const auto& c : marked) f.at(c) = 0.0;
  engine::squaredDistanceTransform(f);
  test::forEachCell<3>(g, [&](engine::Index i, const engine::Coord<3>& c) {
    REQUIRE(f[i] == Approx(nearestImageSquared(g, marked, c)).margin(1e-12));
  });
}

TEST_CASE("periodic workspace: cells tile one turn, the margin only elsewhere; bad requests are errors",
          "[fml][periodic]") {
  const fml::Experience<2> demos = seamDemos();
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(64));
  CHECK(g.periodic(0));
  CHECK_FALSE(g.periodic(1));
  CHECK(g.extent(0) == 64);
  CHECK(g.spacing()[0] == Approx(2 * pi / 64));
  CHECK(g.spacing()[1] == g.spacing()[0]);
  CHECK(g.periodStart(0) == Approx(-pi));
  CHECK(g.period(0) == Approx(2 * pi));
  // Axis 1 spans [0, 1] plus the 10 % margin of its own extent.
  CHECK(g.worldOf({0, 0})[1] <= -0.1 + 1e-12);
  CHECK(g.worldOf({0, g.extent(1) - 1})[1] >= 1.1 - 1e-12);

  fml::WorkspaceSpec<2> two;
  two.cells = engine::Coord<2>{32, 10};
  two.periodic = {fml::PeriodRange{-pi, pi}, fml::PeriodRange{0.0, 1.0}};
  REQUIRE_THROWS_WITH(fml::makeWorkspace<2>(demos.bounds(), two), Contains("cells are square"));
  fml::WorkspaceSpec<2> empty = periodicSpec(64);
  empty.periodic[0] = fml::PeriodRange{1.0, 1.0};
  REQUIRE_THROWS_WITH(fml::makeWorkspace<2>(demos.bounds(), empty), Contains("period of axis 0 [1, 1) is empty"));
  fml::WorkspaceSpec<2> narrow;
  narrow.cells = engine::Coord<2>{64, 3};
  narrow.periodic[0] = fml::PeriodRange{-pi, pi};
  REQUIRE_THROWS_WITH(fml::makeWorkspace<2>(demos.bounds(), narrow), Contains("workspace axis 1 needs cells of"));
}

TEST_CASE("rasterise: a segment across the seam goes the short way round", "[fml][periodic]") {
  const fml::Experience<2> demos = seamDemos();
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(64));
  std::set<std::int64_t> columns;
  fml::forEachCellOnSegment<2>(g, at(3.0, 0.5), at(-3.0, 0.5), [&](const engine::Coord<2>& c) { columns.insert(c[0]); });
  // From cell 62 over the seam to cell 1: 4 cells, not the 60 of the long way.
  CHECK(columns == std::set<std::int64_t>{62, 63, 0, 1});
}

TEST_CASE("fml on a periodic axis: demonstrations across the seam, reproductions from both sides the short way",
          "[fml][periodic]") {
  const fml::Experience<2> demos = seamDemos();
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(96));
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 4;
  const auto model = fml::FmlModel<2>::learn(demos, g, o);
  // The goal is near the seam, at -2.7, not the arithmetic mean of angles.
  CHECK(model.goal()[0] == Approx(-2.7).margin(1e-9));
  // The tube crosses the seam: F is high on both sides of it at the demonstrations' height.
  CHECK(model.demoVelocity().at(g.nearestCellOf(at(3.1, 0.4))) > 0.5);
  CHECK(model.demoVelocity().at(g.nearestCellOf(at(-3.1, 0.6))) > 0.5);
  // T rises from the goal through the seam back to the start, which is closer the short way.
  const double tStart = model.arrival().at(g.nearestCellOf(at(2.7, 0.0)));
  CHECK(tStart < model.arrival().at(g.nearestCellOf(at(0.0, 0.0))));

  for (const auto& start : {at(2.7, 0.0), at(2.5, 0.3), at(-3.0, 0.8), at(3.1, 0.1)}) {
    const auto r = model.reproduce(start);
    INFO("start " << start.transpose());
    REQUIRE(r.reached());
    // Unwrapped: continuous steps of less than a cell or two, no jump of a turn.
    for (std::size_t k = 1; k < r.path.size(); ++k) REQUIRE((r.path[k] - r.path[k - 1]).norm() < 3 * g.spacing()[0]);
    // It ends at an image of the goal, and the short way: well under half a turn along axis 0.
    const auto end = r.path.back();
    CHECK(g.worldDelta(end, model.goal()).norm() < 1e-9);
    CHECK(std::abs(end[0] - start[0]) < pi);
    CHECK(r.length < 3.0);  // the short way is about 0.6 + 1 here; the long way over 5.6
  }
}

TEST_CASE("fml on a periodic axis: tiled equals dense, and a saved model loads with its periodic axes",
          "[fml][periodic]") {
  const fml::Experience<2> demos = seamDemos();
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(64));
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 4;
  const auto dense = fml::FmlModel<2>::learn(demos, g, o);
  const auto tiled = fml::FmlModel<2, engine::TiledGrid<double, 2>>::learn(demos, g, o);
  test::forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    REQUIRE(tiled.arrival().get(tiled.arrival().layout().indexOf(c)) == dense.arrival()[i]);
  });
  const auto dir = test::scratchDir("fml_periodic_model");
  fml_io::saveModel(dense, dir.string(), {"angle", "y"});
  const auto loaded = fml_io::loadModel<2>(dir.string());
  CHECK(loaded.model.arrival().geometry() == g);
  CHECK(loaded.model.reproduce(at(2.7, 0.0)).reached());
}

TEST_CASE("cells near marks on a periodic grid: exactly those within the radius of the nearest image, at its distance",
          "[engine][periodic]") {
  // forEachCellNear extends a periodic line by the radius, not by a whole copy:
  // radii below, near and above half a period give the full transform's cells.
  const engine::GridGeometry<3> g({23, 9, 17}, {0.5, 1.0, 0.8}, engine::WorldPoint<3>::Zero(), {true, false, true});
  engine::DenseGrid<std::uint8_t, 3> mask(g, 0);
  // Spread marks, and marks clustered across both seams (the box is then an
  // arc through the seam, engine::coveringArc, and only a long radius makes it whole).
  const std::vector<engine::Coord<3>> spread = randomCells(g, 3, 8);
  const std::vector<engine::Coord<3>> seam = {{22, 4, 16}, {0, 5, 0}, {21, 3, 1}, {1, 4, 15}};
  const bool clustered = GENERATE(false, true);
  const std::vector<engine::Coord<3>>& marked = clustered ? seam : spread;
  for (const auto& c : marked) mask.at(c) = 1;
  for (double radius : {0.9, 2.3, 4.0, 6.5, 40.0}) {
    engine::DenseGrid<double, 3> found(g, -1.0);
    engine::forEachCellNear(mask.layout(), [&](engine::Index i) { return mask[i] != 0; }, radius,
                            [&](engine::Index i, double d) { found[i] = d; });
    test::forEachCell<3>(g, [&](engine::Index i, const engine::Coord<3>& c) {
      const double best = std::sqrt(nearestImageSquared(g, marked, c));
      INFO("clustered " << clustered << " radius " << radius << " cell " << c[0] << "," << c[1] << "," << c[2] << " exact " << best);
      if (best <= radius * (1 - 1e-12)) {
        REQUIRE(found[i] == Approx(best).margin(1e-12));
      } else if (best > radius * (1 + 1e-12)) {
        REQUIRE(found[i] == -1.0);
      }
    });
  }
}

TEST_CASE("coveringArc: the shortest arc of a periodic axis that holds the grown coordinates", "[engine][periodic]") {
  auto arc = [](std::vector<int> at, engine::Index grow) {
    std::vector<char> occupied(10, 0);
    for (int q : at) occupied[static_cast<std::size_t>(q)] = 1;
    engine::Index lo = -1, hi = -1;
    engine::coveringArc(occupied, grow, lo, hi);
    return std::pair<engine::Index, engine::Index>{lo, hi};
  };
  using Arc = std::pair<engine::Index, engine::Index>;
  CHECK(arc({3, 4}, 0) == Arc{3, 4});
  CHECK(arc({3, 4}, 2) == Arc{1, 6});
  CHECK(arc({0, 9}, 0) == Arc{9, 0});  // across the seam: hi < lo
  CHECK(arc({0, 9}, 1) == Arc{8, 1});
  CHECK(arc({0, 5}, 1) == Arc{4, 1});  // two runs of 4: the first found goes
  CHECK(arc({0, 5}, 2) == Arc{0, 9});  // grown, they leave no gap: the whole axis
  CHECK(arc({2}, 4) == Arc{8, 6});     // one cell of gap left
  CHECK(arc({2}, 5) == Arc{0, 9});
  CHECK(arc({}, 1) == Arc{0, 9});
  CHECK(arc({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 0) == Arc{0, 9});
}

TEST_CASE("fml on a periodic axis: the first wave over a tube across the seam is the whole grid's",
          "[fml][periodic]") {
  // The first wave runs on the tube's box: along the periodic axis the arc
  // through the seam, not the whole turn. Its F must be that of the wave on
  // the whole periodic grid (Solver) and of the exact distance to the
  // nearest image of an outside cell (Exact).
  const fml::Experience<2> demos = seamDemos();
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(64));
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 3;
  o.solver = "fmm";
  for (auto wave : {fml::FirstWave::Exact, fml::FirstWave::Solver}) {
    o.firstWave = wave;
    const auto model = fml::FmlModel<2>::learn(demos, g, o);
    const auto& f = model.velocity();
    engine::DenseGrid<double, 2> speed(g, 0.0);  // the whole grid's wave: the tube, and its outside neighbours as sources
    const auto& layout = speed.layout();
    std::vector<engine::Index> tube, outside;
    test::forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>&) {
      (f[i] > o.sat ? tube : outside).push_back(i);
      if (f[i] > o.sat) speed[i] = 1.0;
    });
    REQUIRE(tube.size() > 100);
    solvers::Problem<engine::DenseGrid<double, 2>> problem(speed);
    for (engine::Index i : tube) {
      engine::forEachFaceNeighbour(layout, i, layout.cellOf(i), [&](engine::Index j, const engine::Coord<2>& nb, int, int) {
        if (speed[j] > 0) return;
        speed[j] = 1.0;
        problem.addSource(nb, 0.0);
      });
    }
    const auto whole = solvers::solve(problem, "fmm");
    std::vector<double> fp;
    for (engine::Index i : tube) {
      double exact = test::inf;
      for (engine::Index j : outside) exact = std::min(exact, g.worldDelta(g.worldOf(layout.cellOf(i)), g.worldOf(layout.cellOf(j))).norm());
      fp.push_back(wave == fml::FirstWave::Exact ? exact : whole.arrival[i]);
    }
    const double peak = *std::max_element(fp.begin(), fp.end());
    for (std::size_t k = 0; k < tube.size(); ++k) {
      const engine::Coord<2> c = layout.cellOf(tube[k]);
      INFO((wave == fml::FirstWave::Exact ? "exact" : "solver") << " cell " << c[0] << "," << c[1]);
      REQUIRE(f[tube[k]] == Approx(o.sat + (1 - o.sat) * fp[k] / peak).epsilon(1e-12));
    }
  }
}

TEST_CASE("cells near marks in 4-D: exact within the radius, and only those, for radii that cut most lines",
          "[engine][distance]") {
  // A radius bound turns values beyond it into +inf between the passes and
  // skips lines of +inf alone; what is reported must not change.
  const engine::GridGeometry<4> g({11, 7, 9, 6}, {0.5, 1.0, 0.8, 0.7}, engine::WorldPoint<4>::Zero(),
                                  {false, true, false, true});
  engine::DenseGrid<std::uint8_t, 4> mask(g, 0);
  std::mt19937 rng(11);
  std::vector<engine::Coord<4>> marked;
  for (int k = 0; k < 5; ++k) {
    engine::Coord<4> c;
    for (int a = 0; a < 4; ++a) c[a] = static_cast<std::int64_t>(rng() % static_cast<unsigned>(g.extent(a)));
    marked.push_back(c);
    mask.at(c) = 1;
  }
  for (double radius : {0.6, 1.3, 2.2, 3.7}) {
    engine::DenseGrid<double, 4> found(g, -1.0);
    engine::forEachCellNear(mask.layout(), [&](engine::Index i) { return mask[i] != 0; }, radius,
                            [&](engine::Index i, double d) { found[i] = d; });
    test::forEachCell<4>(g, [&](engine::Index i, const engine::Coord<4>& c) {
      double best = test::inf;
      for (const auto& m : marked) best = std::min(best, g.worldDelta(g.worldOf(m), g.worldOf(c)).norm());
      INFO("radius " << radius << " exact " << best);
      if (best <= radius * (1 - 1e-12)) {
        REQUIRE(found[i] == Approx(best).margin(1e-12));
      } else if (best > radius * (1 + 1e-12)) {
        REQUIRE(found[i] == -1.0);
      }
    });
  }
}

TEST_CASE("anisotropic fml on a periodic axis: the direction field across the seam is the one half a turn away",
          "[fml][periodic][anisotropic]") {
  // The direction field runs on the box of the tube (an arc through the seam
  // here). Shifted half a turn the same demonstrations lie away from the
  // seam, on a box that does not wrap: the learned metric must be the same,
  // cell for cell, half a turn (32 of 64 cells) along.
  const fml::Experience<2> demos = seamDemos();
  std::vector<fml::Demonstration<2>> moved;
  for (const auto& d : demos.demonstrations()) {
    fml::Demonstration<2> m = d;
    for (auto& p : m.points) p[0] = p[0] < 0 ? p[0] + pi : p[0] - pi;
    moved.push_back(std::move(m));
  }
  const fml::Experience<2> shifted(std::move(moved));
  const auto g = fml::makeWorkspace<2>(demos.bounds(), periodicSpec(64));
  fml::LearnOptions o;
  o.aoi = 3;
  o.sat = 0.05;
  o.metric = fml::MetricKind::Anisotropic;
  o.solver = "fmm";
  const auto across = fml::FmlModel<2>::learn(demos, g, o);
  const auto away = fml::FmlModel<2>::learn(shifted, g, o);
  const auto identity = engine::SymMatrix<2>::scaledIdentity(1.0);
  const auto& a = *across.metric();
  const auto& b = *away.metric();
  const auto& layout = a.layout();
  std::int64_t anisotropic = 0, differ = 0, seamCells = 0;
  test::forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    const engine::Coord<2> there{(c[0] + 32) % 64, c[1]};
    if (!(a[i] == identity)) {
      ++anisotropic;
      if (c[0] < 3 || c[0] >= 61) ++seamCells;
    }
    if (!a[i].sameBits(b[layout.indexOf(there)])) ++differ;
  });
  CHECK(anisotropic > 100);
  CHECK(seamCells > 10);
  CHECK(differ == 0);
}
