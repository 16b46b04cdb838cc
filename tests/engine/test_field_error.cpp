#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/field_error.hpp"
#include "eikon/engine/tiled_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace eikon;

TEST_CASE("fieldError: max, mean, over and under over the finite cells", "[engine][error]") {
  engine::DenseGrid<double, 2> t(engine::GridGeometry<2>({2, 3}), 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  t[1] = 1.5;  // 0.5 above
  t[2] = 0.0;  // 1 below
  t[3] = inf;  // not reached
  const auto e = engine::fieldError(t, [](engine::Index, const engine::Coord<2>&) { return 1.0; });
  CHECK(e.compared == 5);
  CHECK(e.missed == 1);
  CHECK(e.maxErr == 1.0);
  CHECK(e.maxOver == 0.5);
  CHECK(e.maxUnder == 1.0);
  CHECK(e.meanErr == Approx(1.5 / 5.0));
  // A finite value where the reference is +inf is an infinite error; both +inf agree.
  const auto f = engine::fieldError(t, [&](engine::Index i, const engine::Coord<2>&) { return i <= 3 ? inf : 1.0; });
  CHECK(std::isinf(f.maxErr));
  CHECK(f.missed == 0);
}

TEST_CASE("exactDistanceError: zero on the exact field, dense or tiled, with source values", "[engine][error]") {
  const engine::GridGeometry<2> g({50, 40}, {0.5, 0.25});
  const std::vector<engine::DistanceSource<2>> sources = {{{10, 10}, 0.0}, {{40, 30}, 2.0}};
  const double speed = 2.0;
  engine::DenseGrid<double, 2> exact(g);
  engine::TiledGrid<double, 2> tiled(g);
  const engine::DenseLayout<2> layout(g);
  for (engine::Index i = 0; i < exact.size(); ++i) {
    const auto x = g.worldOf(layout.cellOf(i));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : sources) best = std::min(best, s.value + (x - g.worldOf(s.cell)).norm() / speed);
    exact[i] = best;
    tiled.set(layout.cellOf(i), best);
  }
  const auto e = engine::exactDistanceError(exact, std::span(sources), speed);
  CHECK(e.maxErr == 0.0);
  CHECK(e.compared == g.cellCount());
  CHECK(engine::exactDistanceError(tiled, std::span(sources), speed).maxErr == 0.0);
  exact[7] += 0.25;
  const auto off = engine::exactDistanceError(exact, std::span(sources), speed);
  CHECK(off.maxErr == Approx(0.25));
  CHECK(off.maxOver == Approx(0.25));
  CHECK(off.meanErr == Approx(0.25 / static_cast<double>(g.cellCount())));
}
