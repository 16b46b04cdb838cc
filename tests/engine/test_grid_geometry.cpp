#include "eikon/engine/grid_geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace eikon;
using engine::GridGeometry;
using Catch::Matchers::Contains;

TEST_CASE("GridGeometry counts cells and tests containment", "[engine][geometry]") {
  const GridGeometry<3> g({4, 5, 6});
  CHECK(g.cellCount() == 120);
  CHECK(g.contains({0, 0, 0}));
  CHECK(g.contains({3, 4, 5}));
  CHECK_FALSE(g.contains({4, 0, 0}));
  CHECK_FALSE(g.contains({0, -1, 0}));
  CHECK_FALSE(g.contains({0, 0, 6}));
}

TEST_CASE("GridGeometry maps cells to world points and back with per-axis spacing", "[engine][geometry]") {
  engine::WorldPoint<2> origin(-1.0, 2.5);
  const GridGeometry<2> g({10, 20}, {0.5, 0.25}, origin);
  const auto p = g.worldOf({3, 7});
  CHECK(p[0] == Approx(-1.0 + 1.5));
  CHECK(p[1] == Approx(2.5 + 1.75));
  const auto c = g.continuousCellOf(p);
  CHECK(c[0] == Approx(3.0));
  CHECK(c[1] == Approx(7.0));
  engine::WorldPoint<2> q = p;
  q[0] += 0.2;   // less than half a cell (0.25) along axis 0
  q[1] -= 0.12;  // less than half a cell (0.125) along axis 1
  CHECK(g.nearestCellOf(q) == engine::Coord<2>{3, 7});
  q[0] += 0.1;
  CHECK(g.nearestCellOf(q) == engine::Coord<2>{4, 7});
}

TEST_CASE("GridGeometry rejects bad shapes, spacings and origins by name", "[engine][geometry][errors]") {
  CHECK_THROWS_MATCHES(GridGeometry<2>({0, 5}), InvalidArgument, Catch::Matchers::Message(
      "grid extent along axis 0 is 0; every axis needs at least 1 cell"));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {1.0, 0.0}), Contains("spacing along axis 1"));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {-1.0, 1.0}), Contains("spacing along axis 0"));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {std::nan(""), 1.0}), Contains("finite and positive"));
  engine::WorldPoint<2> badOrigin(0.0, std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {1.0, 1.0}, badOrigin), Contains("origin along axis 1"));
  const std::int64_t big = std::int64_t{1} << 40;
  CHECK_THROWS_WITH(GridGeometry<2>({big, big}), Contains("more cells than a 64-bit index"));
}

TEST_CASE("GridGeometry equality covers shape, spacing and origin", "[engine][geometry]") {
  const GridGeometry<2> a({4, 4});
  CHECK(a == GridGeometry<2>({4, 4}));
  CHECK_FALSE(a == GridGeometry<2>({4, 5}));
  CHECK_FALSE(a == GridGeometry<2>({4, 4}, {1.0, 2.0}));
  CHECK_FALSE(a == GridGeometry<2>({4, 4}, {1.0, 1.0}, engine::WorldPoint<2>(1.0, 0.0)));
}
