// pufmm: ufmm's queue on two halves of the grid at once. Beyond the shared
// harness: the cut itself (sources on it and on both sides, a wall across it,
// grids too thin to cut, far-apart source values through the overflow queues),
// each against fmm within ufmm's documented bound and with 1 and 2 threads alike.

#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

using namespace eikon;
using engine::Coord;
using engine::DenseGrid;
using engine::GridGeometry;
using engine::Index;
using solvers::Problem;

namespace {

template <int N>
solvers::Solution<DenseGrid<double, N>> run(const char* name, const Problem<DenseGrid<double, N>>& p, int threads,
                                            const std::string& params = "") {
  solvers::SolveOptions options;
  options.threads = threads;
  return solvers::solve(p, name, solvers::ParamSet::parse(params), options);
}

// Largest relative difference of pufmm to fmm; REQUIREs the same reached cells,
// and bitwise the same field with 1 and 2 threads.
template <int N>
double worstAgainstFmm(const Problem<DenseGrid<double, N>>& p, const std::string& params = "") {
  const auto one = run<N>("pufmm", p, 1, params);
  const auto two = run<N>("pufmm", p, 2, params);
  const auto ref = run<N>("fmm", p, 1);
  REQUIRE(two.report.status == ref.report.status);
  REQUIRE(two.report.acceptedCells == ref.report.acceptedCells);
  double worst = 0.0;
  for (Index i = 0; i < ref.arrival.size(); ++i) {
    REQUIRE(std::memcmp(&one.arrival[i], &two.arrival[i], sizeof(double)) == 0);
    const double a = two.arrival[i], b = ref.arrival[i];
    REQUIRE(std::isinf(a) == std::isinf(b));
    if (std::isfinite(b) && b > 0) worst = std::max(worst, std::abs(a - b) / b);
  }
  return worst;
}

}  // namespace

TEST_CASE("pufmm agrees with fmm across the cut on hard speeds", "[solvers][pufmm]") {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  SECTION("1:100 checkerboard, sources on the cut and on both sides") {
    const GridGeometry<2> g({91, 77});
    DenseGrid<double, 2> speed(g);
    test::forEachCell<2>(g, [&](Index i, const Coord<2>& c) {
      speed[i] = ((c[0] / 6 + c[1] / 6) % 2 == 0) ? 1.0 : 100.0;
    });
    Problem<DenseGrid<double, 2>> p(speed);
    p.addSource({45, 10}).addSource({44, 60}).addSource({5, 70}).addSource({88, 3}, 2.0);
    const double worst = worstAgainstFmm<2>(p);
    INFO("worst relative difference " << worst);
    CHECK(worst < 1e-2);
  }
  SECTION("random U[1,10] in 3-D, anisotropic spacing") {
    const GridGeometry<3> g({31, 24, 19}, {0.5, 1.0, 1.5});
    DenseGrid<double, 3> speed(g);
    for (double& v : speed.values()) v = u(rng);
    Problem<DenseGrid<double, 3>> p(speed);
    p.addSource({2, 12, 9});
    const double worst = worstAgainstFmm<3>(p);
    INFO("worst relative difference " << worst);
    CHECK(worst < 1e-2);
  }
  SECTION("random U[1,10] in 4-D") {
    const GridGeometry<4> g({14, 11, 12, 10});
    DenseGrid<double, 4> speed(g);
    for (double& v : speed.values()) v = u(rng);
    Problem<DenseGrid<double, 4>> p(speed);
    p.addSource({7, 5, 6, 5});
    const double worst = worstAgainstFmm<4>(p);
    INFO("worst relative difference " << worst);
    CHECK(worst < 1e-2);
  }
}

TEST_CASE("pufmm goes around a wall that crosses the cut", "[solvers][pufmm][obstacles]") {
  // The wall runs along the first axis through both halves and both cut
  // layers; the only way round is its gap at the far end of half 1.
  const GridGeometry<2> g({60, 50});
  DenseGrid<double, 2> speed(g, 1.0);
  test::forEachCell<2>(g, [&](Index i, const Coord<2>& c) {
    if (c[1] == 25 && c[0] < 56) speed[i] = 0.0;
  });
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({10, 10});
  const double worst = worstAgainstFmm<2>(p);
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-2);
  const auto s = run<2>("pufmm", p, 2);
  // Around the wall: at least down to its gap and back (46 + 46 cells) plus across.
  CHECK(s.arrival.at({10, 40}) > 92.0);
}

TEST_CASE("pufmm on grids too thin to cut, or just thick enough", "[solvers][pufmm]") {
  for (const std::int64_t extent : {1, 2, 3, 4, 5}) {
    DYNAMIC_SECTION("first extent " << extent) {
      const GridGeometry<2> g({extent, 40});
      DenseGrid<double, 2> speed(g);
      std::mt19937_64 rng(static_cast<std::uint64_t>(extent));
      std::uniform_real_distribution<double> u(1.0, 10.0);
      for (double& v : speed.values()) v = u(rng);
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({extent - 1, 3});
      const double worst = worstAgainstFmm<2>(p);
      INFO("worst relative difference " << worst);
      CHECK(worst < 1e-2);
    }
  }
}

TEST_CASE("pufmm keeps far-apart source values in different halves", "[solvers][pufmm]") {
  // 1000 time units apart: far beyond the bucket array's span, so the second
  // source waits in its half's overflow heap while the other half is empty.
  const DenseGrid<double, 2> speed(GridGeometry<2>({50, 50}), 1.0);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({5, 5}, 0.0).addSource({45, 45}, 1000.0);
  const auto s = run<2>("pufmm", p, 2);
  CHECK(s.report.status == solvers::SolveStatus::Converged);
  CHECK(s.arrival.at({45, 45}) == 1000.0);
  CHECK(worstAgainstFmm<2>(p) < 1e-2);
}

TEST_CASE("A narrower pufmm bucket is closer to fmm", "[solvers][pufmm]") {
  const GridGeometry<2> g({120, 90});
  DenseGrid<double, 2> speed(g);
  for (Index i = 0; i < speed.size(); ++i) speed[i] = 1.0 + 9.0 * static_cast<double>((i * 7919) % 101) / 100.0;
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({60, 45});
  const double wide = worstAgainstFmm<2>(p, "width=4");
  const double narrow = worstAgainstFmm<2>(p, "width=0.1");
  INFO("width 4: " << wide << ", width 0.1: " << narrow);
  CHECK(narrow < wide);
  CHECK(narrow < 1e-3);
}
