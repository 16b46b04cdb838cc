#include "eikon/engine/dense_layout.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/engine/tiled_grid.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <thread>

using namespace eikon;
using engine::Index;

namespace {

// Every cell maps to a distinct index and back; face steps agree with indexOf.
template <int N, int L>
void checkIndexMaths(const engine::Coord<N>& shape) {
  const engine::GridGeometry<N> g(shape);
  const engine::TiledLayout<N, L> layout(g);
  std::set<Index> seen;
  Index cells = 0;
  test::forEachCell<N>(g, [&](Index, const engine::Coord<N>& c) {
    const Index i = layout.indexOf(c);
    REQUIRE(i >= 0);
    REQUIRE(i < layout.indexSpace());
    REQUIRE(layout.cellOf(i) == c);
    REQUIRE(seen.insert(i).second);
    ++cells;
    for (int a = 0; a < N; ++a) {
      for (int side : {-1, 1}) {
        engine::Coord<N> nb = c;
        nb[a] += side;
        if (!g.contains(nb)) continue;
        REQUIRE(layout.step(i, c, a, side) == layout.indexOf(nb));
      }
    }
  });
  // forEachIndex visits exactly the grid's cells, padding excluded.
  std::set<Index> visited;
  layout.forEachIndex([&](Index i) { REQUIRE(visited.insert(i).second); });
  REQUIRE(visited == seen);
  REQUIRE(cells == g.cellCount());
  Index tiles = 1;
  for (int a = 0; a < N; ++a) tiles *= (shape[a] + (1 << L) - 1) >> L;
  REQUIRE(layout.tileCount() == tiles);
}

}  // namespace

TEST_CASE("tiled layout: index maths, face steps and partial border tiles in 2-D to 4-D", "[engine][tiled]") {
  checkIndexMaths<2, 3>({37, 29});  // partial tiles on both axes
  checkIndexMaths<2, 3>({16, 8});   // whole tiles only
  checkIndexMaths<2, 1>({5, 3});
  checkIndexMaths<3, 3>({19, 9, 17});
  checkIndexMaths<3, 2>({6, 7, 5});
  checkIndexMaths<4, 2>({9, 5, 6, 7});
  checkIndexMaths<4, 3>({9, 3, 10, 2});
}

TEST_CASE("tiled grid: tiles are uniform until written, then dense", "[engine][tiled]") {
  const engine::GridGeometry<3> g({40, 33, 20});
  engine::TiledGrid<double, 3> grid(g, 7.5);
  REQUIRE(grid.allocatedTiles() == 0);
  REQUIRE(grid.get(grid.layout().indexOf({39, 32, 19})) == 7.5);
  grid.set(engine::Coord<3>{1, 2, 3}, 7.5);  // the uniform value: nothing to store
  REQUIRE(grid.allocatedTiles() == 0);
  grid.set(engine::Coord<3>{1, 2, 3}, -1.0);
  REQUIRE(grid.allocatedTiles() == 1);
  REQUIRE(grid.get(engine::Coord<3>{1, 2, 3}) == -1.0);
  REQUIRE(grid.get(engine::Coord<3>{1, 2, 4}) == 7.5);  // the rest of the tile keeps the uniform value
  grid.set(engine::Coord<3>{39, 32, 19}, 2.0);          // a partial border tile
  REQUIRE(grid.allocatedTiles() == 2);
  REQUIRE(grid.allocatedTileList() ==
          std::vector<Index>{0, grid.layout().indexOf({39, 32, 19}) >> grid.layout().tileBits});
  const std::size_t tileBytes = 512 * sizeof(double), table = static_cast<std::size_t>(grid.tileCount()) * sizeof(void*);
  REQUIRE(grid.bytes() >= 2 * tileBytes + table);
  REQUIRE(grid.bytes() <= 64 * tileBytes + table);  // tiles come in chunks of a few
  // Copies are deep; fill releases every tile.
  engine::TiledGrid<double, 3> copy = grid;
  copy.set(engine::Coord<3>{1, 2, 3}, 9.0);
  REQUIRE(grid.get(engine::Coord<3>{1, 2, 3}) == -1.0);
  REQUIRE(copy.allocatedTiles() == 2);
  grid.fill(0.0);
  REQUIRE(grid.allocatedTiles() == 0);
  REQUIRE(grid.get(engine::Coord<3>{1, 2, 3}) == 0.0);
  engine::TiledGrid<double, 3> moved = std::move(copy);
  REQUIRE(moved.get(engine::Coord<3>{1, 2, 3}) == 9.0);
  REQUIRE(moved.allocatedTiles() == 2);
}

TEST_CASE("tiled grid: memory is proportional to the tiles touched", "[engine][tiled]") {
  const engine::GridGeometry<4> g({64, 64, 64, 64});
  engine::TiledGrid<double, 4> grid(g, std::numeric_limits<double>::infinity());
  // A line along axis 3 touches one tile per 4 cells.
  for (int k = 0; k < 64; ++k) grid.set(engine::Coord<4>{10, 20, 30, k}, 1.0);
  REQUIRE(grid.allocatedTiles() == 16);
  REQUIRE(grid.tileCount() == 16 * 16 * 16 * 16);
  REQUIRE(grid.bytes() < 64 * 64 * 64 * 64 * sizeof(double) / 100);
}

TEST_CASE("tiled grid: concurrent writes to one new tile allocate it once", "[engine][tiled]") {
  const engine::GridGeometry<2> g({64, 64});
  for (int round = 0; round < 20; ++round) {
    engine::TiledGrid<double, 2> grid(g, 0.0);
    std::thread a([&] {
      for (int j = 0; j < 8; j += 2) grid.setShared(grid.layout().indexOf({0, j}), 1.0 + j);
    });
    std::thread b([&] {
      for (int j = 1; j < 8; j += 2) grid.setShared(grid.layout().indexOf({0, j}), 1.0 + j);
    });
    a.join();
    b.join();
    REQUIRE(grid.allocatedTiles() == 1);
    for (int j = 0; j < 8; ++j) REQUIRE(grid.get(engine::Coord<2>{0, j}) == 1.0 + j);
  }
}
