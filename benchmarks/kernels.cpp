// Micro-benchmarks of the inner kernels (Catch2 BENCHMARK), so that a change to
// the local update or a queue can be measured in isolation:
//   ./build/benchmarks/eikon_kernels            (all)
//   ./build/benchmarks/eikon_kernels "[heap]"   (the queues only)
#define CATCH_CONFIG_MAIN
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#include <catch2/catch.hpp>

#include "eikon/engine/dense_grid.hpp"
#include "eikon/solvers/heap_policy.hpp"
#include "eikon/solvers/local_update.hpp"

#include <random>

using namespace eikon;

TEST_CASE("local update", "[update]") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<solvers::UpwindTerm> pool(4096);
  for (auto& t : pool) t = {u(rng), 1.0};
  BENCHMARK("solveUpwind, 2 terms") {
    double sum = 0;
    for (std::size_t k = 0; k + 2 <= pool.size(); k += 2) {
      solvers::UpwindTerm t[2] = {pool[k], pool[k + 1]};
      sum += solvers::solveUpwind(t, 2, 1.0);
    }
    return sum;
  };
  BENCHMARK("solveUpwind, 4 terms") {
    double sum = 0;
    for (std::size_t k = 0; k + 4 <= pool.size(); k += 4) {
      solvers::UpwindTerm t[4] = {pool[k], pool[k + 1], pool[k + 2], pool[k + 3]};
      sum += solvers::solveUpwind(t, 4, 1.0);
    }
    return sum;
  };
  const engine::GridGeometry<2> g({64, 64});
  const engine::DenseLayout<2> layout(g);
  engine::DenseGrid2d t(g);
  for (double& v : t.values()) v = u(rng) * 10;
  const std::array<double, 2> invH2{1.0, 1.0};
  auto value = [&](engine::Index j) { return t[j]; };
  auto known = [](engine::Index) { return true; };
  for (int order : {1, 2}) {
    BENCHMARK("upwindUpdate 2-D, 62x62 interior cells, order " + std::to_string(order)) {
      double sum = 0;
      for (std::int64_t i = 1; i < 63; ++i) {
        for (std::int64_t j = 1; j < 63; ++j) {
          sum += solvers::upwindUpdate(layout, layout.indexOf({i, j}), {i, j}, 1.0, invH2, order, value, known);
        }
      }
      return sum;
    };
  }
}

namespace {

// 4096 pushes with ascending keys around a moving front, then pops: the access
// pattern of a marching front.
template <class PolicyT>
double churn() {
  using Heap = typename PolicyT::template Heap<solvers::HeapNode, solvers::HeapNodeCompare,
                                               std::allocator<solvers::HeapNode>>;
  Heap heap;
  double sum = 0;
  std::uint64_t x = 12345;
  for (engine::Index k = 0; k < 4096; ++k) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    heap.push({static_cast<double>(k / 4) + static_cast<double>(x >> 40) * 1e-7, k});
    if (k % 2 == 1) {
      sum += heap.top().value;
      heap.pop();
    }
  }
  while (!heap.empty()) {
    sum += heap.top().value;
    heap.pop();
  }
  return sum;
}

}  // namespace

TEST_CASE("queues", "[heap]") {
  BENCHMARK("binary heap (mutable)") { return churn<solvers::BinaryHeapPolicy>(); };
  BENCHMARK("4-ary heap (mutable)") { return churn<solvers::QuaternaryHeapPolicy>(); };
  BENCHMARK("Fibonacci heap") { return churn<solvers::FibonacciHeapPolicy>(); };
  BENCHMARK("pairing heap") { return churn<solvers::PairingHeapPolicy>(); };
  BENCHMARK("binary heap (lazy)") { return churn<solvers::LazyBinaryHeapPolicy>(); };
  BENCHMARK("4-ary heap (lazy)") { return churn<solvers::LazyQuaternaryHeapPolicy>(); };
}
