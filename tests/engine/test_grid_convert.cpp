#include "eikon/engine/grid_convert.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

using namespace eikon;

namespace {

template <int N>
void checkRoundTrip(const engine::Coord<N>& shape) {
  engine::DenseGrid<double, N> dense(engine::GridGeometry<N>(shape), 2.5);
  std::mt19937_64 rng(7);
  // A uniform background with scattered other values, +inf, -0.0 and a NaN:
  // exactly what a speed or arrival field can hold.
  for (engine::Index i = 1; i < dense.size(); i += 1 + static_cast<engine::Index>(rng() % 4001)) {
    dense[i] = static_cast<double>(rng()) / 3.0;
  }
  dense[dense.size() - 1] = std::numeric_limits<double>::infinity();
  dense[dense.size() / 2] = -0.0;
  dense[dense.size() / 3] = std::numeric_limits<double>::quiet_NaN();
  const engine::TiledGrid<double, N> tiled = engine::toTiled(dense);
  CHECK(tiled.uniformValue() == 2.5);
  CHECK(tiled.allocatedTiles() < tiled.tileCount());  // the uniform tiles stay unallocated
  const engine::DenseGrid<double, N> back = engine::toDense(tiled);
  REQUIRE(back.geometry() == dense.geometry());
  CHECK(std::memcmp(back.data(), dense.data(), dense.bytes()) == 0);  // bitwise, NaN and -0.0 included
  // Each cell, through coordinates.
  const engine::DenseLayout<N> layout(dense.geometry());
  for (engine::Index i = 0; i < dense.size(); i += 13) {
    const double t = tiled.get(layout.cellOf(i));
    CHECK(std::memcmp(&t, &dense[i], sizeof t) == 0);
  }
}

}  // namespace

TEST_CASE("toTiled then toDense gives back the dense grid bitwise in 2-D to 4-D", "[engine][convert]") {
  checkRoundTrip<2>({301, 257});  // extents not multiples of the tile side
  checkRoundTrip<3>({40, 17, 33});
  checkRoundTrip<4>({9, 12, 7, 10});
}

TEST_CASE("convertGrid casts values and takes a tiled target's background", "[engine][convert]") {
  engine::DenseGrid<std::uint8_t, 2> mask(engine::GridGeometry<2>({64, 64}), 0);
  mask.at({0, 0}) = 1;  // the first cell is not the background
  mask.at({40, 50}) = 1;
  const auto tiled = engine::convertGrid<engine::TiledGrid<std::uint8_t, 2>>(mask, std::uint8_t{0});
  CHECK(tiled.uniformValue() == 0);
  CHECK(tiled.allocatedTiles() == 2);
  CHECK(tiled.get(engine::Coord<2>{40, 50}) == 1);
  const auto values = engine::convertGrid<engine::DenseGrid<double, 2>>(tiled);
  CHECK(values.at({0, 0}) == 1.0);
  CHECK(values.at({40, 50}) == 1.0);
  CHECK(values.at({40, 51}) == 0.0);
}

// The trait the conversion (and the apps) branch on.
static_assert(engine::isDenseGrid<engine::DenseGrid2d>);
static_assert(engine::isDenseGrid<engine::DenseGrid<std::uint8_t, 4>>);
static_assert(!engine::isDenseGrid<engine::TiledGrid3d>);
static_assert(!engine::isDenseGrid<engine::TiledGrid<float, 2, 3>>);
