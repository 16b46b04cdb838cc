// Locking sweeping against plain fast sweeping: lsm skips a cell only when no
// neighbour it could use changed since its last visit, so it must reach fsm's
// fixed point exactly, with fewer updates.

#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace eikon;
using engine::Coord;
using engine::DenseGrid;
using engine::GridGeometry;
using engine::Index;
using solvers::Problem;

namespace {

// Tolerance 0: both sweep until no value changes at all, so both stop at a
// fixed point of the same floating-point update; they may reach it through
// different roundings of intermediate values, hence a few ulps, not bits.
const solvers::ParamSet exactSweeps = solvers::ParamSet::parse("tolerance=0");

template <int N>
void checkSameFixedPoint(const Problem<DenseGrid<double, N>>& p) {
  solvers::SolveOptions options;
  options.threads = 2;
  const auto lsm = solvers::solve(p, "lsm", exactSweeps, options);
  const auto fsm = solvers::solve(p, "fsm", exactSweeps, options);
  REQUIRE(lsm.report.status == fsm.report.status);
  double worst = 0.0;
  for (Index i = 0; i < lsm.arrival.size(); ++i) {
    const double a = lsm.arrival[i], b = fsm.arrival[i];
    if (std::isinf(a) || std::isinf(b)) {
      REQUIRE(std::isinf(a) == std::isinf(b));
      continue;
    }
    worst = std::max(worst, std::abs(a - b) / std::max(b, 1e-300));
  }
  INFO(N << "-D: lsm " << lsm.report.updates << " updates, fsm " << fsm.report.updates << ", worst relative difference "
         << worst);
  CHECK(worst <= 1e-13);
  CHECK(lsm.report.updates < fsm.report.updates);
}

// Random speeds in [1, 10] with a wall of obstacles (a gap at one end), two sources.
template <int N>
Problem<DenseGrid<double, N>> problemOn(DenseGrid<double, N>& speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  const auto& g = speed.geometry();
  const auto shape = g.shape();
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    speed[i] = u(rng);
    if (c[0] == shape[0] / 2 && c[N - 1] > 1) speed[i] = 0.0;
  });
  Problem<DenseGrid<double, N>> p(speed);
  Coord<N> a{}, b{};
  for (int k = 0; k < N; ++k) {
    a[k] = 1;
    b[k] = shape[k] - 2;
  }
  p.addSource(a).addSource(b, 0.5);
  return p;
}

}  // namespace

TEST_CASE("lsm reaches fsm's fixed point on random speeds behind a wall, in 2-D to 4-D", "[sweeping]") {
  SECTION("2-D") {
    DenseGrid<double, 2> speed(GridGeometry<2>({150, 130}, {1.0, 0.7}));
    checkSameFixedPoint<2>(problemOn<2>(speed, 11));
  }
  SECTION("3-D") {
    DenseGrid<double, 3> speed(GridGeometry<3>({40, 35, 30}));
    checkSameFixedPoint<3>(problemOn<3>(speed, 12));
  }
  SECTION("4-D") {
    DenseGrid<double, 4> speed(GridGeometry<4>({17, 14, 15, 13}));
    checkSameFixedPoint<4>(problemOn<4>(speed, 13));
  }
}

TEST_CASE("lsm updates a 2-D point-source field about 1.25 times a cell", "[sweeping]") {
  // With unlocking restricted to the neighbours that can use a new value,
  // sweep k computes quadrant k once; only the third sweep also passes a
  // provisional value over the last quadrant (its direction agrees with that
  // quadrant on one axis), which the fourth corrects: 5/4 updates a cell plus
  // the axes. Unlocking every neighbour of a changed cell costs 2.25.
  const std::int64_t n = 201;
  const GridGeometry<2> g({n, n});
  const DenseGrid<double, 2> speed(g, 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({n / 2, n / 2});
  const auto s = solvers::solve(p, "lsm");
  const double perCell = static_cast<double>(s.report.updates) / static_cast<double>(g.cellCount());
  INFO("updates a cell " << perCell << ", sweeps " << s.report.iterations);
  CHECK(perCell <= 1.3);
  // Four sweeps, no confirming fifth: lsm ends when no cell is pending.
  CHECK(s.report.iterations == 4);
}
