// Extension velocities (solvers/extension.hpp) through every registered
// solver: a linear function extended from a plane source stays linear (the
// upwind scheme is exact there), the extension from a circle converges to
// the function of the angle at first order, tiled equals dense, threads do
// not change a bit, a torus wraps, and bad input is a clear error.

#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/extension.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace eikon;
using engine::Coord;
using engine::DenseGrid;
using engine::GridGeometry;
using engine::Index;
using solvers::Problem;
using Catch::Matchers::Contains;

namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

std::vector<std::string> allSolvers() { return solvers::Registry::global().names(); }

solvers::ParamSet orderParams(const std::string& name, int order) {
  solvers::ParamSet params;
  solvers::requestOrder(solvers::Registry::global().info(name), params, order);
  return params;
}

template <int N>
double dot(const std::array<double, N>& u, const Coord<N>& c) {
  double s = 0.0;
  for (int a = 0; a < N; ++a) s += u[a] * static_cast<double>(c[a]);
  return s;
}

// A plane wave T = n·x (unit n, positive components) from the cells with
// n·x < 1.5 and those on a lower border (where the upwind neighbour along
// that axis is missing), their exact values as sources, and E = m·x with
// m ⊥ n there:
// both are exact solutions of the discrete schemes at either order, so the
// extension must be m·x wherever the solve reached.
template <int N>
void checkLinear(const std::string& name, int order, const std::array<double, N>& normal,
                 const std::array<double, N>& along) {
  const GridGeometry<N> g(test::cube<N>(N == 2 ? 40 : N == 3 ? 16 : 9));
  const DenseGrid<double, N> speed(g, 1.0);
  Problem<DenseGrid<double, N>> p(speed);
  DenseGrid<double, N> values(g, 0.0);
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    if (dot<N>(normal, c) < 1.5 || *std::min_element(c.begin(), c.end()) == 0) {
      p.addSource(c, dot<N>(normal, c));
      values[i] = dot<N>(along, c) + 3.0;
    }
  });
  const auto s = solvers::solveExtended(p, values, name, orderParams(name, order));
  const auto& info = solvers::Registry::global().info(name);
  // Exact solvers give T = n·x to round-off, untidy ones to their tolerance.
  const double tol = info.traits.exact ? 1e-11 : 0.05;
  std::int64_t checked = 0;
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    REQUIRE(std::isfinite(s.arrival[i]));
    INFO(name << " order " << order << " cell " << engine::toString<N>(c));
    REQUIRE(s.extension[i] == Approx(dot<N>(along, c) + 3.0).margin(tol));
    ++checked;
  });
  CHECK(s.extensionReport.extendedCells == checked);
}

}  // namespace

TEST_CASE("A linear function extended from a plane source stays linear, every solver, 2-D to 4-D", "[extension]") {
  for (const auto& name : allSolvers()) {
    const int maxOrder = solvers::Registry::global().info(name).traits.order;
    for (int order = 1; order <= maxOrder; ++order) {
      checkLinear<2>(name, order, {0.6, 0.8}, {0.8, -0.6});
      checkLinear<3>(name, order, {2.0 / 3, 1.0 / 3, 2.0 / 3}, {1.0 / std::sqrt(2.0), 0.0, -1.0 / std::sqrt(2.0)});
      checkLinear<4>(name, order, {0.5, 0.5, 0.5, 0.5}, {0.5, -0.5, 0.5, -0.5});
    }
  }
}

TEST_CASE("The extension from a circle converges to the function of the angle at first order", "[extension]") {
  // phi = r - R, the band of cells within a cell of the circle as sources
  // (exact signed distances, so that a second-order stencil reaching across
  // extrapolates the right way), E = cos 3θ there. Outside the circle the exact
  // extension is cos 3θ(x); the error, over R + 2h ≤ r ≤ 2R, is O(h).
  auto maxError = [](std::int64_t cells, int order) {
    const double h = 2.0 / static_cast<double>(cells - 1);
    const double radius = 0.4;
    const GridGeometry<2> g({cells, cells}, {h, h});
    const DenseGrid<double, 2> speed(g, 1.0);
    Problem<DenseGrid<double, 2>> p(speed);
    DenseGrid<double, 2> values(g, 0.0);
    auto polar = [&](const Coord<2>& c) {
      const double x = -1.0 + h * static_cast<double>(c[0]);
      const double y = -1.0 + h * static_cast<double>(c[1]);
      return std::pair{std::hypot(x, y), std::atan2(y, x)};
    };
    test::forEachCell<2>(g, [&](Index i, const Coord<2>& c) {
      const auto [r, theta] = polar(c);
      if (std::abs(r - radius) < h) {
        p.addSource(c, r - radius);
        values[i] = std::cos(3.0 * theta);
      }
    });
    const auto s = solvers::solveExtended(p, values, "fmm", orderParams("fmm", order));
    double worst = 0.0;
    test::forEachCell<2>(g, [&](Index i, const Coord<2>& c) {
      const auto [r, theta] = polar(c);
      if (r >= radius + 2 * h && r <= 2 * radius) worst = std::max(worst, std::abs(s.extension[i] - std::cos(3.0 * theta)));
    });
    return worst;
  };
  for (const int order : {1, 2}) {
    const double coarse = maxError(101, order);
    const double fine = maxError(201, order);
    INFO("order " << order << ": max error " << coarse << " at h = 0.02, " << fine << " at h = 0.01");
    CHECK(coarse < (order == 1 ? 0.1 : 0.035));  // measured 0.067, 0.022
    CHECK(fine < 0.6 * coarse);  // first order: halves with h (the source band's estimate is first order)
  }
}

TEST_CASE("Extension: tiled equals dense, and 1 thread equals 2, bit for bit", "[extension]") {
  const GridGeometry<3> g({23, 19, 21}, {0.5, 0.7, 0.6});
  DenseGrid<double, 3> speed(g, 1.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dist(0.3, 2.0);
  for (Index i = 0; i < g.cellCount(); ++i) speed[i] = dist(rng);
  speed.at({11, 9, 10}) = 0.0;
  DenseGrid<double, 3> values(g, 0.0);
  Problem<DenseGrid<double, 3>> p(speed);
  const std::vector<Coord<3>> sources{{2, 3, 4}, {20, 15, 3}, {5, 17, 19}};
  for (std::size_t k = 0; k < sources.size(); ++k) {
    p.addSource(sources[k], 0.1 * static_cast<double>(k));
    values.at(sources[k]) = std::pow(-2.0, static_cast<double>(k));
  }
  const auto tiledSpeed = engine::toTiled(speed);
  Problem<engine::TiledGrid<double, 3>> tp(tiledSpeed);
  for (std::size_t k = 0; k < sources.size(); ++k) tp.addSource(sources[k], 0.1 * static_cast<double>(k));
  for (const auto& name : allSolvers()) {
    const int maxOrder = solvers::Registry::global().info(name).traits.order;
    for (int order = 1; order <= maxOrder; ++order) {
      INFO(name << " order " << order);
      solvers::SolveOptions one;
      one.threads = 1;
      solvers::SolveOptions two;
      two.threads = 2;
      const auto params = orderParams(name, order);
      const auto a = solvers::solveExtended(p, values, name, params, one);
      const auto b = solvers::solveExtended(p, values, name, params, two);
      const auto t = solvers::solveExtended(tp, engine::toTiled(values), name, params, two);
      const auto td = engine::toDense(t.extension);
      for (Index i = 0; i < g.cellCount(); ++i) {
        const bool reached = std::isfinite(a.arrival[i]);
        REQUIRE(reached == std::isfinite(a.extension[i]));
        if (!reached) continue;
        REQUIRE(sameBits(a.extension[i], b.extension[i]));
        REQUIRE(sameBits(a.extension[i], td[i]));
      }
      // Between the sources' values: a weighted mean at first order.
      if (order == 1) {
        for (Index i = 0; i < g.cellCount(); ++i) {
          if (std::isfinite(a.extension[i])) REQUIRE((a.extension[i] >= -2.0 && a.extension[i] <= 4.0));
        }
      }
    }
  }
}

TEST_CASE("Extension wraps on periodic axes: a source beside the border carries its value across", "[extension]") {
  // Two sources on a ring of cells (axis 1 periodic): each cell takes the
  // value of the source it is nearer to around the ring, the seam included.
  const GridGeometry<2> g({3, 30}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {false, true});
  const DenseGrid<double, 2> speed(g, 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  DenseGrid<double, 2> values(g, 0.0);
  for (std::int64_t r = 0; r < 3; ++r) {
    p.addSource({r, 1});
    values.at({r, 1}) = 10.0;
    p.addSource({r, 14});
    values.at({r, 14}) = 20.0;
  }
  for (const auto& name : allSolvers()) {
    INFO(name);
    const auto s = solvers::solveExtended(p, values, name);
    for (std::int64_t r = 0; r < 3; ++r) {
      for (std::int64_t c = 0; c < 30; ++c) {
        // Distance around the ring to each source.
        const auto around = [&](std::int64_t at) { return std::min(std::abs(c - at), 30 - std::abs(c - at)); };
        if (around(1) == around(14)) continue;
        REQUIRE(s.extension.at({r, c}) == (around(1) < around(14) ? 10.0 : 20.0));
      }
    }
    CHECK(s.extension.at({1, 28}) == 10.0);  // reached across the seam from column 1
  }
}

TEST_CASE("Extension: bad input is a clear error", "[extension]") {
  const GridGeometry<2> g({10, 12});
  const DenseGrid<double, 2> speed(g, 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({3, 4});
  DenseGrid<double, 2> values(g, 1.0);
  SECTION("a grid of another shape") {
    const DenseGrid<double, 2> other(GridGeometry<2>({12, 10}), 1.0);
    REQUIRE_THROWS_WITH(solvers::solveExtended(p, other), Contains("extension grid 12x10") && Contains("10x12"));
  }
  SECTION("a value at a source out of range") {
    values.at({3, 4}) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_WITH(solvers::solveExtended(p, values),
                        Contains("the extension value at source (3, 4) is nan; it must lie in [-1e+100, 1e+100]"));
    values.at({3, 4}) = 2e100;
    REQUIRE_THROWS_WITH(solvers::solveExtended(p, values), Contains("is 2e+100"));
  }
  SECTION("a Riemannian problem") {
    const DenseGrid<engine::SymMatrix<2>, 2> metric(g, engine::SymMatrix<2>::scaledIdentity(1.0));
    p.setMetric(metric);
    REQUIRE_THROWS_WITH(solvers::solveExtended(p, values), Contains("isotropic problems"));
  }
  SECTION("an order the schemes do not have, an arrival that is no solution, aliased grids") {
    auto s = solvers::solve(p);
    REQUIRE_THROWS_WITH(solvers::extendFromSources(p, s.arrival, values, 3),
                        Contains("extension order is 3; it must lie in [1, 2]"));
    s.arrival.at({7, 7}) = -1.0;
    REQUIRE_THROWS_WITH(solvers::extendFromSources(p, s.arrival, values),
                        Contains("arrival at cell (7, 7) is -1, below its neighbours'"));
    REQUIRE_THROWS_WITH(solvers::extendFromSources(p, s.arrival, s.arrival), Contains("is the arrival grid"));
  }
}
