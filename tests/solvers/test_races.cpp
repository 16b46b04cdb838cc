// The parallel code under more threads than it needs, for the race check
// (scripts/test --tsan runs these under ThreadSanitizer; the plain suite runs
// them too). Every parallel solver on dense and tiled grids in 2-D to 4-D,
// with obstacles, with 1, 2 and 4 threads (4 is more than CI's cores: other
// interleavings), small blocks so that blocks and tiles do not line up (two
// blocks of a hyperplane, or the two halves of pufmm, then allocate one tile
// at once); tiles allocated by parallel writes; the registry used from
// several std::threads at once. Each asserts the bits of the serial result.
// No parallel solver takes stop conditions (their traits say so); the serial
// early-stopping ones run with a target in the registry test, several at once.

#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/solvers/block_sweep.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"
#include "../user_solver.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <thread>

using namespace eikon;
using engine::Coord;
using engine::DenseGrid;
using engine::GridGeometry;
using engine::Index;
using engine::TiledGrid;
using solvers::Problem;

namespace {


// Random speeds in [1, 10], a wall across the first axis's middle (where
// pufmm cuts) with a gap, and a box of obstacles enclosing an unreachable
// pocket. Sources in two corners.
template <int N>
DenseGrid<double, N> obstacleSpeed(const GridGeometry<N>& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  DenseGrid<double, N> f(g);
  const auto shape = g.shape();
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    f[i] = u(rng);
    if (c[0] == shape[0] / 2 && c[N - 1] > 1) f[i] = 0.0;  // the wall, open at the low end of the last axis
    bool shell = true, inside = true;
    for (int a = 0; a < N; ++a) {
      shell = shell && c[a] >= 1 && c[a] <= 4;
      inside = inside && c[a] >= 2 && c[a] <= 3;
    }
    if (shell && !inside) f[i] = 0.0;  // an enclosed pocket near the origin
  });
  return f;
}

template <int N>
std::vector<Coord<N>> cornerSources(const GridGeometry<N>& g) {
  Coord<N> a{}, b{};
  for (int k = 0; k < N; ++k) {
    a[k] = g.shape()[k] - 1;
    b[k] = g.shape()[k] - 2;
  }
  a[0] = 0;  // the other side of the wall
  return {a, b};
}

template <int N>
TiledGrid<double, N> toTiled(const DenseGrid<double, N>& dense) {
  TiledGrid<double, N> tiled(dense.geometry(), 1.0);
  test::forEachCell<N>(dense.geometry(), [&](Index i, const Coord<N>& c) { tiled.set(c, dense[i]); });
  return tiled;
}

template <class GridT>
solvers::Solution<GridT> run(const std::string& name, const Problem<GridT>& p, int threads, const std::string& params) {
  solvers::SolveOptions options;
  options.threads = threads;
  return solvers::solve(p, name, solvers::ParamSet::parse(params), options);
}

template <int N>
bool sameBits(const DenseGrid<double, N>& a, const DenseGrid<double, N>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

template <int N>
std::int64_t cellsDiffering(const DenseGrid<double, N>& dense, const TiledGrid<double, N>& tiled) {
  std::int64_t differing = 0;
  test::forEachCell<N>(dense.geometry(), [&](Index i, const Coord<N>& c) {
    const double a = dense[i], b = tiled.get(c);
    if (std::memcmp(&a, &b, sizeof a) != 0) ++differing;
  });
  return differing;
}

// One solver on one grid: dense and tiled, 1, 2 and 4 threads, all the same bits.
template <int N>
void checkAllThreadCounts(const std::string& name, const GridGeometry<N>& g, unsigned seed, const std::string& params) {
  const auto speed = obstacleSpeed<N>(g, seed);
  const auto tiledSpeed = toTiled<N>(speed);
  Problem<DenseGrid<double, N>> dp(speed);
  Problem<TiledGrid<double, N>> tp(tiledSpeed);
  for (const auto& s : cornerSources<N>(g)) {
    dp.addSource(s);
    tp.addSource(s);
  }
  const auto reference = run(name, dp, 1, params);
  INFO(name << " " << N << "-D " << params);
  REQUIRE(reference.report.status == solvers::SolveStatus::Unreachable);  // the pocket
  REQUIRE(reference.report.unreachableCells > 0);
  for (int threads : {2, 4}) {
    INFO(threads << " threads");
    const auto dense = run(name, dp, threads, params);
    const auto tiled = run(name, tp, threads, params);
    CHECK(dense.report.threads == threads);
    CHECK(sameBits<N>(dense.arrival, reference.arrival));
    CHECK(dense.report.acceptedCells == reference.report.acceptedCells);
    CHECK(cellsDiffering<N>(reference.arrival, tiled.arrival) == 0);
    CHECK(tiled.report.acceptedCells == reference.report.acceptedCells);
  }
}

}  // namespace

TEST_CASE("Parallel solvers give the serial bits with 2 and 4 threads, dense and tiled, 2-D to 4-D", "[race]") {
  // Block sides 5 and 3 cut across the tiles (8 cells a side in 2-D and 3-D, 4
  // in 4-D); the default blocks line up with them.
  for (const std::string name : {"fsm", "lsm"}) {
    for (const std::string params : {"", "block=5", "block=3"}) {
      checkAllThreadCounts<2>(name, GridGeometry<2>({61, 47}, {1.0, 0.7}), 1, params);
      checkAllThreadCounts<3>(name, GridGeometry<3>({21, 18, 15}), 2, params);
      checkAllThreadCounts<4>(name, GridGeometry<4>({11, 10, 9, 10}), 3, params);
    }
  }
  // pufmm's cut (at half the first extent) falls inside a tile on these shapes.
  checkAllThreadCounts<2>("pufmm", GridGeometry<2>({61, 47}, {1.0, 0.7}), 1, "");
  checkAllThreadCounts<3>("pufmm", GridGeometry<3>({21, 18, 15}), 2, "");
  checkAllThreadCounts<4>("pufmm", GridGeometry<4>({11, 10, 9, 10}), 3, "");
  checkAllThreadCounts<4>("pufmm", GridGeometry<4>({13, 8, 9, 7}), 4, "width=0.05");
}

TEST_CASE("The sweepers' metric path gives the serial bits with 2 and 4 threads, dense and tiled, on a torus too",
          "[race][metric]") {
  // A metric that turns from cell to cell, over the obstacle speed: every
  // cell has its own constants, lsm marks ring neighbours in other blocks
  // (diagonal ones included) while those blocks' neighbours run.
  for (const bool periodic : {false, true}) {
    const GridGeometry<2> g(Coord<2>{61, 47}, {1.0, 0.7}, engine::WorldPoint<2>::Zero(), {periodic, periodic});
    const auto speed = obstacleSpeed<2>(g, 1);
    const auto tiledSpeed = toTiled<2>(speed);
    DenseGrid<engine::SymMatrix<2>, 2> metric(g, engine::SymMatrix<2>::scaledIdentity(1.0));
    TiledGrid<engine::SymMatrix<2>, 2> tiledMetric(g, engine::SymMatrix<2>::scaledIdentity(1.0));
    for (Index i = 0; i < g.cellCount(); ++i) {
      const Coord<2> c = metric.layout().cellOf(i);
      const double angle = 0.21 * static_cast<double>(c[0]) + 0.05 * static_cast<double>(c[1]);
      metric[i] = engine::alongDirection<2>({std::cos(angle), std::sin(angle)}, 8.0);
      tiledMetric.set(c, metric[i]);
    }
    Problem<DenseGrid<double, 2>> dp(speed);
    Problem<TiledGrid<double, 2>> tp(tiledSpeed);
    dp.setMetric(metric);
    tp.setMetric(tiledMetric);
    for (const auto& s : cornerSources<2>(g)) {
      dp.addSource(s);
      tp.addSource(s);
    }
    for (const std::string name : {"fsm", "lsm"}) {
      for (const std::string params : {"", "block=5", "block=3"}) {
        const auto reference = run(name, dp, 1, params);
        INFO(name << " " << params << (periodic ? " torus" : ""));
        REQUIRE(reference.report.status == solvers::SolveStatus::Unreachable);  // the pocket
        for (int threads : {2, 4}) {
          INFO(threads << " threads");
          CHECK(sameBits<2>(run(name, dp, threads, params).arrival, reference.arrival));
          CHECK(cellsDiffering<2>(reference.arrival, run(name, tp, threads, params).arrival) == 0);
        }
      }
    }
  }
}

TEST_CASE("fim's parallel loops give the serial bits with 2 and 4 threads", "[race]") {
  // fim goes parallel from an active list of 4096 cells: a 3-D front that wide.
  checkAllThreadCounts<3>("fim", GridGeometry<3>({44, 40, 42}), 5, "");
  checkAllThreadCounts<4>("fim", GridGeometry<4>({16, 15, 14, 13}), 6, "");
}

TEST_CASE("Tiles allocated by parallel writes hold every value once", "[race][engine][tiled]") {
  // Thread k writes the cells k, k + threads, ... in row-major order: every
  // tile is allocated by whichever thread comes first while the others write
  // into it.
  const GridGeometry<3> g({37, 29, 23});
  const engine::DenseLayout<3> rowMajor(g);
  const Index cells = g.cellCount();
  for (int threads : {2, 4}) {
    TiledGrid<double, 3> grid(g, -1.0);
#pragma omp parallel num_threads(threads)
    {
      const int k = omp_get_thread_num();
      for (Index i = k; i < cells; i += omp_get_num_threads()) {
        grid.setShared(grid.layout().indexOf(rowMajor.cellOf(i)), static_cast<double>(i));
      }
    }
    Index wrong = 0;
    for (Index i = 0; i < cells; ++i) wrong += grid.get(rowMajor.cellOf(i)) != static_cast<double>(i);
    CHECK(wrong == 0);
    CHECK(grid.allocatedTiles() == grid.tileCount());
  }
}

TEST_CASE("The registry creates and runs solvers from several threads at once, each with the serial bits",
          "[race][registry]") {
  // Four std::threads, each creating solvers by name from the global registry
  // (and listing it) while the others do, and running them with 2 OpenMP
  // threads of their own; a private registry gains a solver meanwhile.
  const GridGeometry<2> g({48, 41});
  const auto speed = obstacleSpeed<2>(g, 7);
  Problem<DenseGrid<double, 2>> p(speed);
  for (const auto& s : cornerSources<2>(g)) p.addSource(s);
  Problem<DenseGrid<double, 2>> stopped(speed);
  stopped.addSource(cornerSources<2>(g)[0]).stopWhenAccepted({10, 10});
  const std::vector<std::string> names = {"lsm", "fsm", "fim", "pufmm", "fmm", "ufmm"};
  std::vector<DenseGrid<double, 2>> reference, referenceStopped;
  for (const auto& name : names) {
    reference.push_back(run(name, p, 1, "").arrival);
    const bool earlyStop = solvers::Registry::global().info(name).traits.earlyStop;
    referenceStopped.push_back(earlyStop ? run(name, stopped, 1, "").arrival : reference.back());
  }

  const std::size_t builtins = solvers::Registry::global().list().size();
  solvers::Registry mine;
  constexpr int workers = 4;
  constexpr int rounds = 3;
  std::vector<int> identical(workers, 0), listed(workers, 0);
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      for (int r = 0; r < rounds; ++r) {
        for (std::size_t k = 0; k < names.size(); ++k) {
          // Each worker starts at another solver: different solvers run at once.
          const std::size_t s = (k + static_cast<std::size_t>(w)) % names.size();
          auto solver = solvers::Registry::global().create<DenseGrid<double, 2>>(names[s]);
          const bool earlyStop = solver->info().traits.earlyStop;
          DenseGrid<double, 2> arrival(g, test::inf);
          solvers::SolveOptions options;
          options.threads = 2;
          solver->solve(earlyStop && r % 2 ? stopped : p, arrival, options);
          identical[static_cast<std::size_t>(w)] +=
              sameBits<2>(arrival, earlyStop && r % 2 ? referenceStopped[s] : reference[s]);
          // The private registry is seen before or after its addition, never in between.
          const auto mineNames = mine.names();
          listed[static_cast<std::size_t>(w)] +=
              solvers::Registry::global().list().size() == builtins &&
              (mineNames.empty() || (mineNames.size() == 1 && mineNames[0] == "mine" && mine.contains("mine")));
        }
      }
    });
  }
  mine.add<test::UserSolver>({"mine", "fmm again", {}, {}});
  for (auto& t : threads) t.join();
  const int perWorker = rounds * static_cast<int>(names.size());
  for (int w = 0; w < workers; ++w) {
    INFO("worker " << w);
    CHECK(identical[static_cast<std::size_t>(w)] == perWorker);
    CHECK(listed[static_cast<std::size_t>(w)] == perWorker);
  }
  CHECK(mine.contains("mine"));
}

TEST_CASE("Archer is loaded: an OpenMP reduction under the race check", "[.archer]") {
  // scripts/test --tsan runs this alone with ARCHER_OPTIONS=verbose=1 and
  // expects Archer's greeting: without it ThreadSanitizer would not see
  // libomp's barriers and would report false races.
  std::int64_t sum = 0;
#pragma omp parallel for num_threads(4) reduction(+ : sum)
  for (int i = 0; i < 1000; ++i) sum += i;
  CHECK(sum == 999 * 1000 / 2);
}

TEST_CASE("The ring's block plan keeps blocks that touch across a periodic border in different hyperplanes", "[race][metric]") {
  using Plan = solvers::BlockSweepPlan<2>;
  // Three blocks along a periodic axis 0: blocks (2, j) and (0, j + 1) touch
  // across the border, and with weights (1, 2) their offset (−2, 1) sums to 0.
  CHECK(Plan::diagonalsMeetAcrossBorder({48, 40}, 16, {true, false}));
  CHECK_FALSE(Plan::diagonalsMeetAcrossBorder({48, 40}, 16, {false, false}));
  CHECK_FALSE(Plan::diagonalsMeetAcrossBorder({48, 40}, 24, {true, false}));  // two blocks: no offset of 2
  // Both periodic, B0 − 1 = 2 (B1 − 1): 5 and 3 blocks.
  CHECK(Plan::diagonalsMeetAcrossBorder({80, 48}, 16, {true, true}));
  CHECK_FALSE(Plan::diagonalsMeetAcrossBorder({80, 48}, 16, {false, true}));
  // Every block pair of the plan that shares a hyperplane is apart by more than one block on some axis, wrap included.
  for (const auto& [shape, side] : std::vector<std::pair<Coord<2>, std::int64_t>>{{{48, 40}, 12}, {{61, 47}, 5}, {{80, 48}, 20}}) {
    REQUIRE_FALSE(Plan::diagonalsMeetAcrossBorder(shape, side, {true, true}));
    const Plan plan(shape, side, true);
    for (std::size_t k = 0; k < plan.hyperplaneCount(); ++k) {
      const auto blocks = plan.hyperplane(k);
      for (std::size_t p = 0; p < blocks.size(); ++p) {
        for (std::size_t q = p + 1; q < blocks.size(); ++q) {
          bool apart = false;
          for (int a = 0; a < 2; ++a) {
            const std::int64_t d = std::abs(blocks[p][a] - blocks[q][a]);
            apart = apart || std::min(d, plan.blocks()[a] - d) > 1;
          }
          INFO(shape[0] << "x" << shape[1] << " side " << side << " hyperplane " << k);
          CHECK(apart);
        }
      }
    }
  }
}
