#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_concept.hpp"
#include "eikon/engine/stencil.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <vector>
#include <type_traits>

using namespace eikon;
using engine::Coord;
using engine::Index;
using Catch::Matchers::Contains;

static_assert(engine::FieldGrid<engine::DenseGrid2d>);
static_assert(engine::FieldGrid<engine::DenseGrid4d>);
static_assert(engine::Grid<engine::DenseGrid<std::uint8_t, 3>>);
static_assert(!engine::FieldGrid<engine::DenseGrid<int, 2>>);

namespace {

// Distinct extents per axis so that a swapped axis or stride shows.
template <int N>
Coord<N> oddShape() {
  Coord<N> s;
  for (int a = 0; a < N; ++a) s[a] = 3 + a;
  return s;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("DenseLayout is row-major and index <-> cell is a bijection", "[engine][dense]",
                       ((int N), N), 2, 3, 4) {
  const engine::GridGeometry<N> g(oddShape<N>());
  const engine::DenseLayout<N> layout(g);
  CHECK(layout.strides()[N - 1] == 1);
  for (int a = N - 2; a >= 0; --a) CHECK(layout.strides()[a] == layout.strides()[a + 1] * g.shape()[a + 1]);
  // Walking cells in C order must visit indices 0, 1, 2, ...
  Coord<N> c{};
  for (Index i = 0; i < g.cellCount(); ++i) {
    REQUIRE(layout.indexOf(c) == i);
    REQUIRE(layout.cellOf(i) == c);
    for (int a = N - 1; a >= 0; --a) {
      if (++c[a] < g.shape()[a]) break;
      c[a] = 0;
    }
  }
}

TEMPLATE_TEST_CASE_SIG("Face neighbours are the 2N axis steps and never wrap around a border",
                       "[engine][dense][stencil]", ((int N), N), 2, 3, 4) {
  const engine::GridGeometry<N> g(oddShape<N>());
  const engine::DenseLayout<N> layout(g);
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    int expected = 0;
    for (int a = 0; a < N; ++a) expected += (c[a] > 0) + (c[a] + 1 < g.shape()[a]);
    std::set<Index> seen;
    engine::forEachFaceNeighbour(layout, i, c, [&](Index j, const Coord<N>& nc, int axis, int side) {
      REQUIRE(g.contains(nc));
      REQUIRE(layout.indexOf(nc) == j);
      REQUIRE(layout.cellOf(j) == nc);
      for (int a = 0; a < N; ++a) REQUIRE(nc[a] - c[a] == (a == axis ? side : 0));
      seen.insert(j);
    });
    REQUIRE(static_cast<int>(seen.size()) == expected);
  });
}

TEST_CASE("DenseGrid stores one value per cell with checked access by cell", "[engine][dense]") {
  engine::DenseGrid<double, 3> grid(engine::GridGeometry<3>({2, 3, 4}), 1.5);
  CHECK(grid.size() == 24);
  CHECK(grid.bytes() == 24 * sizeof(double));
  for (double v : grid.values()) CHECK(v == 1.5);
  grid.at({1, 2, 3}) = 7.0;
  CHECK(grid[23] == 7.0);
  CHECK(grid.get(grid.layout().indexOf({1, 2, 3})) == 7.0);
  grid.set(0, -2.0);
  CHECK(grid.at({0, 0, 0}) == -2.0);
  CHECK_THROWS_WITH(grid.at({2, 0, 0}), Contains("cell (2, 0, 0) is outside the 2x3x4 grid"));
  grid.fill(0.25);
  CHECK(grid[5] == 0.25);
}

TEST_CASE("DenseGrid refuses a grid larger than memory with a clear error", "[engine][dense][errors]") {
  // 2^21 x 2^21 doubles = 32 TiB.
  const std::int64_t n = std::int64_t{1} << 21;
  CHECK_THROWS_AS(engine::DenseGrid2d(engine::GridGeometry<2>({n, n})), ResourceError);
  CHECK_THROWS_WITH(engine::DenseGrid2d(engine::GridGeometry<2>({n, n})),
                    Contains("2097152x2097152 grid of 8-byte values needs 32.00 TiB"));
}

TEST_CASE("Rebind gives a grid of another value type on the same layout", "[engine][dense]") {
  const engine::DenseGrid2d field(engine::GridGeometry<2>({5, 7}));
  using StateGrid = engine::DenseGrid2d::Rebind<std::uint8_t>;
  static_assert(std::is_same_v<StateGrid, engine::DenseGrid<std::uint8_t, 2>>);
  const StateGrid state(field.layout(), 3);
  CHECK(state.layout() == field.layout());
  CHECK(state.bytes() == 35);
}

TEST_CASE("Layouts index beyond 2^31 cells without overflow", "[engine][dense]") {
  // 2^12 x 2^12 x 2^12 x 2^8 = 2^44 cells: only the layout, no values.
  const engine::GridGeometry<4> g({4096, 4096, 4096, 256});
  const engine::DenseLayout<4> layout(g);
  CHECK(layout.indexSpace() == std::int64_t{1} << 44);
  const Coord<4> far{4095, 4000, 3, 255};
  const Index i = layout.indexOf(far);
  CHECK(i > (std::int64_t{1} << 40));
  CHECK(layout.cellOf(i) == far);
  CHECK(layout.step(i, far, 0, -1) == layout.indexOf({4094, 4000, 3, 255}));
}

TEST_CASE("A borrowing DenseGrid reads and writes the caller's values; its copies own theirs", "[engine][dense]") {
  std::vector<double> storage(12, 1.5);
  const engine::DenseLayout<2> layout(engine::GridGeometry<2>({3, 4}));
  auto view = engine::DenseGrid2d::borrow(layout, storage.data());
  CHECK(view.borrowed());
  CHECK(view.data() == storage.data());
  view.at({2, 3}) = 7.0;
  CHECK(storage[11] == 7.0);
  view.fill(2.0);
  CHECK(storage[0] == 2.0);
  CHECK(view.bytes() == 12 * sizeof(double));

  engine::DenseGrid2d copy = view;  // a deep copy
  CHECK_FALSE(copy.borrowed());
  copy.set(0, 9.0);
  CHECK(storage[0] == 2.0);
  CHECK(copy.get(1) == 2.0);

  engine::DenseGrid2d moved = std::move(view);  // still the caller's values
  CHECK(moved.borrowed());
  CHECK(moved.data() == storage.data());

  engine::DenseGrid2d owner(layout, 4.0);
  const double* before = owner.data();
  engine::DenseGrid2d taken = std::move(owner);  // an owning move keeps the buffer
  CHECK_FALSE(taken.borrowed());
  CHECK(taken.data() == before);
  taken = moved;  // copy-assigning a view owns a copy
  CHECK_FALSE(taken.borrowed());
  CHECK(taken.get(5) == 2.0);
}
