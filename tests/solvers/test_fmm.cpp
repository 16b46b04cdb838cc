#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace eikon;
using engine::DenseGrid;
using engine::GridGeometry;
using solvers::Problem;

TEST_CASE("Every FMM heap policy accepts cells in the same order and gives the same field", "[solvers][fmm]") {
  const GridGeometry<3> g({30, 24, 20}, {1.0, 0.7, 1.3});
  DenseGrid<double, 3> speed(g);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.5, 4.0);
  for (double& v : speed.values()) v = u(rng);
  speed.at({10, 10, 10}) = 0.0;
  Problem<DenseGrid<double, 3>> p(speed);
  p.addSource({2, 3, 4}).addSource({25, 20, 15}, 1.5);
  const auto reference = solvers::solve(p, "fmm-binary");
  for (const std::string name : {"fmm", "fmm-4ary", "fmm-fib", "fmm-pairing", "fmm-lazy-binary", "fmm-lazy-4ary"}) {
    DYNAMIC_SECTION(name) {
      const auto s = solvers::solve(p, name);
      CHECK(s.report.acceptedCells == reference.report.acceptedCells);
      bool identical = true;
      for (engine::Index i = 0; i < s.arrival.size(); ++i) {
        identical = identical && (s.arrival[i] == reference.arrival[i] ||
                                  (std::isinf(s.arrival[i]) && std::isinf(reference.arrival[i])));
      }
      CHECK(identical);
    }
  }
}

TEST_CASE("FMM reports its work and the scratch it allocated", "[solvers][fmm]") {
  const GridGeometry<2> g({200, 150});
  const DenseGrid<double, 2> speed(g, 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({100, 75});
  const auto mutableHeap = solvers::solve(p, "fmm-binary");
  const auto lazyHeap = solvers::solve(p, "fmm-lazy-binary");
  // State (1 byte a cell) and, for the mutable heap, a handle per cell.
  CHECK(mutableHeap.report.peakBytes > g.cellCount() * (1 + sizeof(void*)));
  CHECK(lazyHeap.report.peakBytes > static_cast<std::size_t>(g.cellCount()));
  CHECK(lazyHeap.report.peakBytes < mutableHeap.report.peakBytes);
  CHECK(mutableHeap.report.iterations == g.cellCount());
  // Each accepted cell updates its non-frozen neighbours: between 1 and 2N per cell.
  CHECK(mutableHeap.report.updates >= g.cellCount() - 1);
  CHECK(mutableHeap.report.updates <= 4 * g.cellCount());
  CHECK(mutableHeap.report.seconds > 0.0);
  CHECK(mutableHeap.report.threads == 1);
}

TEST_CASE("FMM rejects an order other than 1 or 2", "[solvers][fmm][errors]") {
  solvers::ParamSet params;
  params.set("order", "3");
  CHECK_THROWS_WITH(solvers::Registry::global().create<engine::DenseGrid2d>("fmm", params),
                    Catch::Matchers::Contains("order=3 is outside [1, 2]"));
}
