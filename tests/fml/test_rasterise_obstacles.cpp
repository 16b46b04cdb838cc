// Boxes and balls rasterised into occupancy masks (fml/rasterise.hpp).

#include "eikon/fml/rasterise.hpp"

#include "eikon/engine/tiled_grid.hpp"
#include "eikon/error.hpp"

#include <catch2/catch.hpp>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

template <class MaskT>
std::int64_t occupied(const MaskT& mask) {
  std::int64_t n = 0;
  mask.layout().forEachIndex([&](engine::Index i) { n += mask.get(i) != 0 ? 1 : 0; });
  return n;
}

}  // namespace

TEST_CASE("obstacle boxes and balls mark exactly the cells whose centres they contain", "[fml][rasterise]") {
  const engine::GridGeometry<2> g({11, 11});  // cell (i, j) has its centre at (i, j)
  // Corners in either order; both boxes' faces and the ball's surface count as inside.
  const std::vector<fml::Box<2>> boxes{{engine::WorldPoint<2>{4, 3}, engine::WorldPoint<2>{2, 2}}};
  const std::vector<fml::Ball<2>> balls{{engine::WorldPoint<2>{8, 8}, 1.5}};
  const auto mask = fml::rasteriseObstacles<2>(g, boxes, balls);
  CHECK(occupied(mask) == 6 + 9);  // 3 x 2 box cells; the ball's 3 x 3 block (corners at sqrt(2) <= 1.5)
  CHECK(mask.at({2, 2}) == 1);
  CHECK(mask.at({4, 3}) == 1);
  CHECK(mask.at({5, 3}) == 0);
  CHECK(mask.at({9, 9}) == 1);
  CHECK(mask.at({10, 8}) == 0);
  // The same cells on a tiled mask.
  engine::TiledGrid<std::uint8_t, 2> tiled(g, 0);
  fml::rasteriseObstaclesInto<2>(tiled, boxes, balls);
  CHECK(occupied(tiled) == 15);
  CHECK(tiled.get(tiled.layout().indexOf({9, 7})) == 1);
}

TEST_CASE("obstacle shapes out of range are refused before any cell is set", "[fml][rasterise][errors]") {
  const engine::GridGeometry<2> g({5, 5});
  engine::DenseGrid<std::uint8_t, 2> mask(g, 0);
  const std::vector<fml::Box<2>> box{{engine::WorldPoint<2>{0, 0}, engine::WorldPoint<2>{4, 4}}};
  CHECK_THROWS_WITH(fml::rasteriseObstaclesInto<2>(mask, box, {{engine::WorldPoint<2>{1, 1}, 0.0}}),
                    Contains("obstacle ball radius is 0; it must lie in"));
  CHECK_THROWS_WITH(fml::rasteriseObstaclesInto<2>(mask, {{engine::WorldPoint<2>{0, 0}, engine::WorldPoint<2>{1e200, 1}}}, {}),
                    Contains("obstacle box corner is 1e+200; it must lie in"));
  CHECK(occupied(mask) == 0);
}
