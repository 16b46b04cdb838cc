// Every registered solver on tiled grids: the same field as on dense grids,
// bitwise, and the same report. The dense results are checked against exact
// solutions by the shared harness (test_solver_harness.cpp).

#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace eikon;

// The marching solvers' dense fast path and the engine agree on what is dense.
static_assert(solvers::isDenseGrid<engine::DenseGrid2d> && engine::isDenseGrid<engine::DenseGrid2d>);
static_assert(!solvers::isDenseGrid<engine::TiledGrid4d> && !engine::isDenseGrid<engine::TiledGrid4d>);
using engine::Index;

namespace {

template <int N>
engine::TiledGrid<double, N> toTiled(const engine::DenseGrid<double, N>& dense, double uniform) {
  engine::TiledGrid<double, N> tiled(dense.geometry(), uniform);
  test::forEachCell<N>(dense.geometry(), [&](Index i, const engine::Coord<N>& c) { tiled.set(c, dense[i]); });
  return tiled;
}

template <int N>
void compare(const std::string& name, const engine::DenseGrid<double, N>& speed, const std::vector<engine::Coord<N>>& sources,
             int threads, std::optional<engine::Coord<N>> target = std::nullopt) {
  const auto tiledSpeed = toTiled<N>(speed, 1.0);
  solvers::Problem<engine::DenseGrid<double, N>> dp(speed);
  solvers::Problem<engine::TiledGrid<double, N>> tp(tiledSpeed);
  for (const auto& s : sources) {
    dp.addSource(s, 0.0);
    tp.addSource(s, 0.0);
  }
  if (target) {
    dp.stopWhenAccepted(*target);
    tp.stopWhenAccepted(*target);
  }
  solvers::SolveOptions o;
  o.threads = threads;
  const auto d = solvers::solve(dp, name, {}, o);
  const auto t = solvers::solve(tp, name, {}, o);
  INFO(name << " " << N << "-D, " << threads << " threads");
  REQUIRE(t.report.status == d.report.status);
  REQUIRE(t.report.acceptedCells == d.report.acceptedCells);
  REQUIRE(t.report.unreachableCells == d.report.unreachableCells);
  std::int64_t differing = 0;
  test::forEachCell<N>(speed.geometry(), [&](Index i, const engine::Coord<N>& c) {
    const double a = d.arrival[i], b = t.arrival.get(c);
    if (!(a == b || (std::isinf(a) && std::isinf(b)))) ++differing;
  });
  REQUIRE(differing == 0);
}

template <int N>
engine::DenseGrid<double, N> randomSpeed(const engine::GridGeometry<N>& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  engine::DenseGrid<double, N> f(g);
  for (Index i = 0; i < f.size(); ++i) f[i] = u(rng);
  return f;
}

}  // namespace

TEST_CASE("Every solver gives the same field on tiled and dense grids", "[harness][tiled]") {
  // Shapes with partial border tiles on every axis.
  const engine::GridGeometry<2> g2({45, 38}, {1.0, 0.7});
  auto walls = randomSpeed<2>(g2, 1);
  for (int j = 0; j < 38; ++j) {
    if (j < 30) walls.at({20, j}) = 0.0;  // a wall with a gap
  }
  for (int i = 30; i < 36; ++i) {  // an enclosed box
    walls.at({i, 5}) = walls.at({i, 12}) = 0.0;
  }
  for (int j = 5; j <= 12; ++j) walls.at({30, j}) = walls.at({35, j}) = 0.0;
  const auto r3 = randomSpeed<3>(engine::GridGeometry<3>({19, 23, 13}), 2);
  const auto r4 = randomSpeed<4>(engine::GridGeometry<4>({9, 7, 10, 6}, {1.0, 0.5, 1.0, 2.0}), 3);
  for (const auto& name : solvers::Registry::global().names()) {
    for (int threads : {1, 2}) {
      compare<2>(name, walls, {{3, 4}, {40, 30}}, threads);
      compare<3>(name, r3, {{9, 11, 6}}, threads);
      compare<4>(name, r4, {{1, 2, 3, 4}}, threads);
    }
    if (solvers::Registry::global().info(name).traits.earlyStop) {
      compare<2>(name, walls, {{3, 4}}, 1, engine::Coord<2>{10, 10});
    }
  }
}

TEST_CASE("An early-stopped solve on a tiled grid touches a fraction of its tiles", "[harness][tiled]") {
  const engine::GridGeometry<2> g({512, 512});
  const engine::TiledGrid<double, 2> speed(g, 1.0);
  solvers::Problem<engine::TiledGrid<double, 2>> p(speed);
  p.addSource({10, 10}).stopWhenAccepted({40, 40});
  const auto s = solvers::solve(p, "fmm");
  REQUIRE(s.report.status == solvers::SolveStatus::StoppedEarly);
  REQUIRE(speed.allocatedTiles() == 0);  // a uniform speed needs no storage
  REQUIRE(s.arrival.allocatedTiles() > 0);
  REQUIRE(s.arrival.allocatedTiles() < s.arrival.tileCount() / 20);
  REQUIRE(s.arrival.get(engine::Coord<2>{40, 40}) == Approx(30 * std::sqrt(2.0)).epsilon(0.05));
  REQUIRE(std::isinf(s.arrival.get(engine::Coord<2>{500, 500})));
}
