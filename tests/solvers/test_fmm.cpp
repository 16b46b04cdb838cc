#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/heap_variants.hpp"
#include "eikon/solvers/radix_heap.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>
#include <cmath>
#include <random>
#include <set>
#include <utility>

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
  const int order = GENERATE(1, 2);
  solvers::ParamSet params;
  params.set("order", std::to_string(order));
  const auto reference = solvers::solve(p, "fmm-binary", params);
  // The heap benchmark's own list (heap_variants.hpp), the global fmm and fmm-binary among them.
  const auto variants = solvers::heapVariants<DenseGrid<double, 3>>();
  REQUIRE(variants.size() == 7);
  for (const auto& variant : variants) {
    DYNAMIC_SECTION(variant.info.name << " order " << order) {
      solvers::Solution<DenseGrid<double, 3>> s{DenseGrid<double, 3>(g), {}};
      s.report = variant.create(params)->solve(p, s.arrival);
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

TEST_CASE("The radix heap orders negative values below positive ones", "[solvers][fmm]") {
  using Node = solvers::HeapNode;
  solvers::RadixHeap<std::allocator<Node>> heap;
  const std::vector<double> values{0.3, -1.0, -2.5, 0.0, -0.0, 7.0, -1e-300, 1e-300, -1e100};
  std::vector<std::pair<double, engine::Index>> expected;
  for (std::size_t k = 0; k < values.size(); ++k) {
    heap.push(Node{values[k], static_cast<engine::Index>(k)});
    expected.emplace_back(values[k] + 0.0, static_cast<engine::Index>(k));
  }
  std::sort(expected.begin(), expected.end());
  for (const auto& [v, i] : expected) {
    REQUIRE_FALSE(heap.empty());
    const Node n = heap.top();
    heap.pop();
    CHECK(n.value + 0.0 == v);
    CHECK(n.index == i);
  }
  CHECK(heap.empty());
}

TEST_CASE("The radix heap pops in (value, index) order, keys below its last minimum included", "[solvers][fmm]") {
  using Node = solvers::HeapNode;
  solvers::RadixHeap<std::allocator<Node>> heap;
  std::multiset<std::pair<double, engine::Index>> reference;  // what a total-order heap would hold
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.0, 3.0);
  std::uniform_int_distribution<engine::Index> index(0, 40);  // small: many equal values and indices
  std::bernoulli_distribution below(0.05);
  double last = 0.0;
  auto push = [&](double v, engine::Index i) {
    heap.push(Node{v, i});
    reference.emplace(v + 0.0, i);
  };
  push(-0.0, 3);  // -0.0 orders as +0.0
  push(0.0, 1);
  std::size_t popped = 0;
  for (int round = 0; round < 4000; ++round) {
    // Mostly monotone keys, as marching gives; sometimes one below the last
    // minimum (the second-order update can propose one), sometimes a tie.
    const int pushes = round % 3 == 0 ? 3 : 1;
    for (int k = 0; k < pushes; ++k) {
      const double v = below(rng) ? last * 0.5 : std::floor((last + step(rng)) * 4.0) / 4.0;
      push(v, index(rng));
    }
    const int pops = round % 5 == 0 ? 0 : 2;
    for (int k = 0; k < pops && !reference.empty(); ++k) {
      REQUIRE_FALSE(heap.empty());
      const Node top = heap.top();
      const auto expected = *reference.begin();
      reference.erase(reference.begin());
      REQUIRE(top.value == expected.first);
      REQUIRE(top.index == expected.second);
      heap.pop();
      last = top.value;
      ++popped;
    }
    REQUIRE(heap.size() == reference.size());
  }
  std::vector<std::pair<double, engine::Index>> left;
  heap.forEach([&](const Node& n) { left.emplace_back(n.value + 0.0, n.index); });
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::pair<double, engine::Index>>(reference.begin(), reference.end()));
  CHECK(popped > 3000);
}

TEST_CASE("The radix heap's filtered top drops dead entries and reports when none is live", "[solvers][fmm]") {
  using Node = solvers::HeapNode;
  solvers::RadixHeap<std::allocator<Node>> heap;
  for (engine::Index i = 0; i < 100; ++i) heap.push(Node{1.0 + static_cast<double>(i % 10), i});
  auto odd = [](const Node& n) { return n.index % 2 == 1; };
  std::vector<engine::Index> seen;
  while (const Node* top = heap.top(odd)) {
    seen.push_back(top->index);
    heap.pop();
  }
  CHECK(heap.empty());
  REQUIRE(seen.size() == 50);
  // Live entries still come out in (value, index) order: value 1 + i % 10 for odd i.
  CHECK(std::is_sorted(seen.begin(), seen.end(), [](engine::Index a, engine::Index b) {
    return std::pair(a % 10, a) < std::pair(b % 10, b);
  }));
}

TEST_CASE("FMM reports its work and the scratch it allocated", "[solvers][fmm]") {
  const GridGeometry<2> g({200, 150});
  const DenseGrid<double, 2> speed(g, 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({100, 75});
  const auto mutableHeap = solvers::solve(p, "fmm-binary");
  // fmm's radix heap deletes lazily: no handles.
  const auto lazyHeap = solvers::solve(p, "fmm");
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
