// Single-precision fields: every registered solver on float grids (dense and
// tiled, 2-D to 4-D) against the same solver on double grids holding the same
// speeds (values float represents exactly, so that only the fields' precision
// differs), and the range check that keeps a float problem's values normal.

#include "eikon/engine/field_error.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/registry.hpp"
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
using Catch::Matchers::Contains;

namespace {

constexpr double floatUnitRoundoff = 0x1p-24;

// Speeds in [1, 4] on a 1/64 lattice (exact in float), with a wall across
// axis 0 that has a gap (obstacles, and a wave that must go round).
template <int N>
DenseGrid<double, N> speedField(const GridGeometry<N>& g, unsigned seed) {
  DenseGrid<double, N> speed(g, 1.0);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> lattice(64, 256);
  const std::int64_t n = g.shape()[0];
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    const bool wall = c[0] == n / 3 && c[1] < (3 * n) / 4;
    speed[i] = wall ? 0.0 : lattice(rng) / 64.0;
  });
  return speed;
}

template <class GridT, int N>
GridT gridOf(const DenseGrid<double, N>& dense) {
  if constexpr (std::is_same_v<GridT, DenseGrid<double, N>>) {
    return dense;
  } else {
    return engine::convertGrid<GridT>(dense);
  }
}

template <class GridT>
solvers::Solution<GridT> solveOn(const std::string& name, const GridT& speed, const Coord<GridT::dims>& source,
                                 int threads) {
  Problem<GridT> p(speed);
  p.addSource(source);
  solvers::SolveOptions options;
  options.threads = threads;
  return solvers::solve(p, name, {}, options);
}

// Float against double for one solver, grid kind and dimension. Bound: every
// stored value is rounded once (relative 2^-24), and an arrival is built
// along a characteristic of at most L = Σ extents updates, each adding its
// rounding to the error it inherits, so |T_float - T_double| <= L·2^-24·T
// (plus the solver's own tolerance when it iterates, 1e-12 relative).
template <int N, template <class, int> class KindT>
void compareToDouble(const std::string& name, std::int64_t n) {
  using DoubleGrid = KindT<double, N>;
  using FloatGrid = KindT<float, N>;
  const GridGeometry<N> g(test::cube<N>(n));
  const DenseGrid<double, N> dense = speedField<N>(g, 7u + static_cast<unsigned>(N));
  const DoubleGrid speedD = gridOf<DoubleGrid>(dense);
  const FloatGrid speedF = engine::convertGrid<FloatGrid>(dense);
  Coord<N> src;
  src.fill(n / 5);
  const auto d = solveOn(name, speedD, src, 1);
  const auto f = solveOn(name, speedF, src, 1);
  CHECK(f.report.status == d.report.status);
  CHECK(f.report.unreachableCells == d.report.unreachableCells);
  const double pathCells = static_cast<double>(N * n);
  double worst = 0.0;  // in units of the bound
  bool sameReach = true;
  test::forEachCell<N>(g, [&](Index, const Coord<N>& c) {
    const double td = static_cast<double>(d.arrival.get(d.arrival.layout().indexOf(c)));
    const double tf = static_cast<double>(f.arrival.get(f.arrival.layout().indexOf(c)));
    if (std::isfinite(td) != std::isfinite(tf)) sameReach = false;
    if (!std::isfinite(td) || !std::isfinite(tf)) return;
    const double bound = pathCells * floatUnitRoundoff * td + 1e-12 * td + 1e-30;
    worst = std::max(worst, std::abs(tf - td) / bound);
  });
  INFO(name << " " << N << "-D n=" << n << ": worst float error " << worst << " of the bound");
  CHECK(sameReach);
  CHECK(worst <= 1.0);
  // A parallel solver's float field is the same with 1 and 2 threads.
  if (solvers::Registry::global().info(name).traits.parallel) {
    const auto f2 = solveOn(name, speedF, src, 2);
    bool identical = true;
    test::forEachCell<N>(g, [&](Index, const Coord<N>& c) {
      const auto k = f.arrival.layout().indexOf(c);
      const float a = f.arrival.get(k), b = f2.arrival.get(k);
      identical = identical && (a == b || (std::isnan(a) && std::isnan(b)));
    });
    CHECK(identical);
  }
}

template <class T, int N>
using Dense = engine::DenseGrid<T, N>;
template <class T, int N>
using Tiled = engine::TiledGrid<T, N>;

}  // namespace

TEST_CASE("Every solver on float fields agrees with its double solve to float rounding, 2-D to 4-D, dense and tiled",
          "[float][harness]") {
  for (const auto& name : solvers::Registry::global().names()) {
    SECTION(name) {
      compareToDouble<2, Dense>(name, 64);
      compareToDouble<3, Dense>(name, 20);
      compareToDouble<4, Dense>(name, 9);
      compareToDouble<2, Tiled>(name, 64);
      compareToDouble<3, Tiled>(name, 20);
      compareToDouble<4, Tiled>(name, 9);
    }
  }
}

TEST_CASE("A float solve's first-order error equals the double solve's to three digits", "[float][harness]") {
  // Point source, unit speed: the scheme's error against the exact distance
  // is O(h log) ~ a cell; float rounding adds ~1e-5 cells, invisible in the
  // first three digits.
  const GridGeometry<2> g(test::cube<2>(257));
  const DenseGrid<double, 2> speedD(g, 1.0);
  const DenseGrid<float, 2> speedF(g, 1.0f);
  const Coord<2> src{128, 128};
  const std::vector<engine::DistanceSource<2>> at{{src, 0.0}};
  for (const auto& name : solvers::Registry::global().names()) {
    const auto d = solveOn(name, speedD, src, 0);
    const auto f = solveOn(name, speedF, src, 0);
    const auto errD = engine::exactDistanceError(d.arrival, std::span<const engine::DistanceSource<2>>(at), 1.0);
    const auto errF = engine::exactDistanceError(f.arrival, std::span<const engine::DistanceSource<2>>(at), 1.0);
    INFO(name << ": max error " << errD.maxErr << " (double), " << errF.maxErr << " (float); mean " << errD.meanErr
              << ", " << errF.meanErr);
    CHECK(errD.maxErr > 0.1);  // a first-order error of the order of a cell, not rounding
    CHECK(std::abs(errF.maxErr - errD.maxErr) <= 1e-3 * errD.maxErr);
    CHECK(std::abs(errF.meanErr - errD.meanErr) <= 1e-3 * errD.meanErr);
  }
}

TEST_CASE("A float problem whose values float cannot hold is refused, naming the bound", "[float]") {
  const GridGeometry<2> g(test::cube<2>(50));
  SECTION("arrival times beyond 1e30") {
    const DenseGrid<float, 2> slow(g, 1e-28f);
    Problem<DenseGrid<float, 2>> p(slow);
    p.addSource(Coord<2>{0, 0});
    CHECK_THROWS_WITH(solvers::solve(p, "fmm"),
                      Contains("a float field cannot hold this problem's arrival times") && Contains("2500 passable cells") &&
                          Contains("above the float limit 1e+30") && Contains("--precision double"));
    // The same problem in double is within its range.
    const DenseGrid<double, 2> slowD(g, static_cast<double>(1e-28f));
    Problem<DenseGrid<double, 2>> pd(slowD);
    pd.addSource(Coord<2>{0, 0});
    CHECK(std::isfinite(solvers::solve(pd, "fmm").arrival[g.cellCount() - 1]));
  }
  SECTION("cell crossing times below 1e-30") {
    const GridGeometry<2> fine(test::cube<2>(50), {1e-31, 1e-31});
    const DenseGrid<float, 2> unit(fine, 1.0f);
    Problem<DenseGrid<float, 2>> p(unit);
    p.addSource(Coord<2>{0, 0});
    CHECK_THROWS_WITH(solvers::solve(p, "lsm"), Contains("cell crossing time 1e-31") &&
                                                    Contains("below the float limit 1e-30"));
  }
  SECTION("source values beyond the bound") {
    const DenseGrid<float, 2> unit(g, 1.0f);
    Problem<DenseGrid<float, 2>> p(unit);
    p.addSource(Coord<2>{0, 0}, 2e30);
    CHECK_THROWS_WITH(solvers::solve(p, "ufmm"), Contains("largest |source value| 2e+30"));
  }
}
