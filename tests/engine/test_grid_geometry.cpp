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
  CHECK_THROWS_MATCHES(GridGeometry<2>({5, 5}, {std::nan(""), 1.0}), InvalidArgument, Catch::Matchers::Message(
      "grid spacing along axis 0 is nan; it must lie in [1e-50, 1e+50]"));
  // The supported range's ends are in, the next doubles out (ranges.hpp).
  CHECK_NOTHROW(GridGeometry<2>({5, 5}, {engine::minSpacing, engine::maxSpacing}));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {1.0, std::nextafter(engine::maxSpacing, 2e50)}),
                    Contains("spacing along axis 1 is 1.0000000000000003e+50"));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {std::nextafter(engine::minSpacing, 0.0), 1.0}),
                    Contains("spacing along axis 0 is 9.999999999999999e-51"));
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {1.0, 1.0}, engine::WorldPoint<2>(2e100, 0.0)),
                    Contains("origin along axis 0 is 2e+100"));
  engine::WorldPoint<2> badOrigin(0.0, std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(GridGeometry<2>({5, 5}, {1.0, 1.0}, badOrigin), Contains("origin along axis 1"));
  const std::int64_t big = std::int64_t{1} << 40;
  CHECK_THROWS_WITH(GridGeometry<2>({big, big}), Contains("more cells than a 64-bit index"));
}

TEST_CASE("nearestCellOf far outside the grid gives a far cell, not undefined behaviour", "[engine][geometry][errors]") {
  const GridGeometry<2> g({5, 5}, {engine::minSpacing, engine::minSpacing});
  const auto c = g.nearestCellOf(engine::WorldPoint<2>(1e100, -1e100));
  CHECK(c[0] == std::int64_t{1} << 62);
  CHECK(c[1] == -(std::int64_t{1} << 62));
  CHECK_FALSE(g.contains(c));
  CHECK_FALSE(g.contains(g.nearestCellOf(engine::WorldPoint<2>(std::nan(""), 0.0))));
}

TEST_CASE("exactString prints the shortest text that reads back as the same double", "[engine][ranges]") {
  CHECK(engine::exactString(1.0000000000000002) == "1.0000000000000002");
  CHECK(engine::exactString(0.1) == "0.1");
  CHECK(engine::exactString(-1e-300) == "-1e-300");
  CHECK(engine::exactString(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(engine::exactString(std::nan("")) == "nan");
  CHECK_THROWS_MATCHES(engine::requireInRange(1.0000000000000002, 0.0, 1.0, "F"), InvalidArgument,
                       Catch::Matchers::Message("F is 1.0000000000000002; it must lie in [0, 1]"));
  CHECK_THROWS_MATCHES(engine::requireInRange(std::int64_t{-3}, 1, 5, "--reps"), InvalidArgument,
                       Catch::Matchers::Message("--reps is -3; it must lie in [1, 5]"));
}

TEST_CASE("GridGeometry equality covers shape, spacing and origin", "[engine][geometry]") {
  const GridGeometry<2> a({4, 4});
  CHECK(a == GridGeometry<2>({4, 4}));
  CHECK_FALSE(a == GridGeometry<2>({4, 5}));
  CHECK_FALSE(a == GridGeometry<2>({4, 4}, {1.0, 2.0}));
  CHECK_FALSE(a == GridGeometry<2>({4, 4}, {1.0, 1.0}, engine::WorldPoint<2>(1.0, 0.0)));
}
