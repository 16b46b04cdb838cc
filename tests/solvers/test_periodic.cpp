// Periodic axes through every registered solver: on a torus the discrete
// solution is that of the unrolled grid (three periods on each periodic axis)
// with the source at each of its images, restricted to the middle period; the
// distance is the minimum over the images within the first-order bound; a
// source beside one border reaches the cells across it first.

#include "eikon/engine/metric_fields.hpp"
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
using engine::Periodicity;
using solvers::Problem;
using solvers::SolveStatus;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> allSolvers() { return solvers::Registry::global().names(); }

template <class GridT>
solvers::Solution<GridT> run(const std::string& name, const Problem<GridT>& p, int threads = 0) {
  solvers::SolveOptions options;
  options.threads = threads;
  return solvers::solve(p, name, {}, options);
}

// Every offset k in [-reach, reach] on the periodic axes (0 elsewhere).
template <int N, class FnT>
void forEachImage(const Periodicity<N>& periodic, int reach, FnT&& fn) {
  Coord<N> k{};
  for (int a = 0; a < N; ++a) k[a] = periodic[a] ? -reach : 0;
  while (true) {
    fn(k);
    int a = N - 1;
    for (; a >= 0 && (!periodic[a] || k[a] == reach); --a) {
      if (periodic[a]) k[a] = -reach;
    }
    if (a < 0) return;
    ++k[a];
  }
}

// The speed field @p speed on a grid of 2 reach + 1 periods along the periodic axes.
template <int N>
DenseGrid<double, N> unrolled(const DenseGrid<double, N>& speed, int reach) {
  const GridGeometry<N>& g = speed.geometry();
  Coord<N> shape = g.shape();
  for (int a = 0; a < N; ++a) shape[a] *= g.periodic(a) ? 2 * reach + 1 : 1;
  DenseGrid<double, N> big(GridGeometry<N>(shape, g.spacing()));
  test::forEachCell<N>(big.geometry(), [&](Index i, const Coord<N>& c) {
    Coord<N> w = c;
    g.wrap(w);
    big[i] = speed.at(w);
  });
  return big;
}

// Solves on the torus and on the unrolled grid, and compares the middle
// period; with @p metric, a constant metric on both. Strong anisotropy makes
// images two periods away the nearest along the slow direction: @p reach.
template <int N>
void checkAgainstUnrolled(const std::string& name, const DenseGrid<double, N>& speed, const Coord<N>& src,
                          const engine::SymMatrix<N>* metric = nullptr, int reach = 1) {
  const GridGeometry<N>& g = speed.geometry();
  Problem<DenseGrid<double, N>> torus(speed);
  torus.addSource(src);
  const DenseGrid<engine::SymMatrix<N>, N> torusMetric(g, metric != nullptr ? *metric : engine::SymMatrix<N>{});
  if (metric != nullptr) torus.setMetric(torusMetric);
  const auto periodic = run(name, torus);
  REQUIRE(periodic.report.status == SolveStatus::Converged);

  const DenseGrid<double, N> bigSpeed = unrolled<N>(speed, reach);
  Problem<DenseGrid<double, N>> flat(bigSpeed);
  const DenseGrid<engine::SymMatrix<N>, N> flatMetric(bigSpeed.geometry(),
                                                      metric != nullptr ? *metric : engine::SymMatrix<N>{});
  if (metric != nullptr) flat.setMetric(flatMetric);
  forEachImage<N>(g.periodicity(), reach, [&](const Coord<N>& k) {
    Coord<N> image = src;
    for (int a = 0; a < N; ++a) image[a] += (k[a] + (g.periodic(a) ? reach : 0)) * g.extent(a);
    flat.addSource(image);
  });
  const auto& info = solvers::Registry::global().info(name);
  // The reference is fmm's field, or with a metric the solver's own scheme's
  // where it is not fmm's (the sweepers' Hopf-Lax ring).
  const bool ownScheme = metric != nullptr && info.traits.metricScheme != solvers::MetricSchemeKind::AdaptiveStencils;
  const auto reference = run(ownScheme ? name : std::string("fmm"), flat);

  double largest = 0.0, worst = 0.0;
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    Coord<N> middle = c;
    for (int a = 0; a < N; ++a) middle[a] += g.periodic(a) ? reach * g.extent(a) : 0;
    const double want = reference.arrival.at(middle);
    largest = std::max(largest, want);
    worst = std::max(worst, std::abs(periodic.arrival[i] - want));
  });
  // Exact solvers reach the same discrete solution (sweepers up to their
  // tolerance); untidy queues agree within their documented error.
  const double tolerance = info.traits.exact ? 1e-9 : 1e-2;
  INFO(name << " " << N << "-D torus: largest difference from the unrolled grid " << worst << " of " << largest);
  CHECK(worst <= tolerance * largest);
}

// The torus distance: the smallest Euclidean distance to an image of the source.
template <int N>
double torusDistance(const GridGeometry<N>& g, const Coord<N>& c, const Coord<N>& src) {
  double best = std::numeric_limits<double>::infinity();
  forEachImage<N>(g.periodicity(), 1, [&](const Coord<N>& k) {
    double d2 = 0.0;
    for (int a = 0; a < N; ++a) {
      const double d = (static_cast<double>(c[a] - src[a] - k[a] * g.extent(a))) * g.spacing()[a];
      d2 += d * d;
    }
    best = std::min(best, std::sqrt(d2));
  });
  return best;
}

template <int N>
void checkTorusDistance(const std::string& name, const GridGeometry<N>& g, const Coord<N>& src) {
  const DenseGrid<double, N> speed(g, 1.0);
  Problem<DenseGrid<double, N>> p(speed);
  p.addSource(src);
  const auto s = run(name, p);
  REQUIRE(s.report.status == SolveStatus::Converged);
  CHECK(s.report.acceptedCells == g.cellCount());
  double radius = 0.0, worstOver = 0.0, worstUnder = 0.0;
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    const double exact = torusDistance<N>(g, c, src);
    radius = std::max(radius, exact);
    worstOver = std::max(worstOver, s.arrival[i] - exact);
    worstUnder = std::max(worstUnder, exact - s.arrival[i]);
  });
  const double h = *std::max_element(g.spacing().begin(), g.spacing().end());
  // The first-order bound of the harness (h log(R/h)); the images' fronts meet
  // in kinks the scheme rounds off from above, never below.
  const double bound = h * (1.0 + 0.5 * (N - 1) * std::log(std::max(radius / h, 1.0)));
  INFO(name << " " << N << "-D torus distance: over " << worstOver << ", under " << worstUnder << ", bound " << bound);
  CHECK(worstUnder <= 1e-9 * radius);
  CHECK(worstOver <= bound);
}

template <int N>
DenseGrid<double, N> randomSpeed(const GridGeometry<N>& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  DenseGrid<double, N> f(g);
  for (Index i = 0; i < f.size(); ++i) f[i] = u(rng);
  return f;
}

}  // namespace

TEST_CASE("Every solver on a torus solves the unrolled grid with the source's images", "[harness][periodic]") {
  const GridGeometry<2> g2({41, 37}, {1.0, 0.7}, engine::WorldPoint<2>::Zero(), {true, true});
  const GridGeometry<2> g2x({30, 26}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {false, true});
  const GridGeometry<3> g3({15, 13, 11}, {1.0, 1.0, 0.5}, engine::WorldPoint<3>::Zero(), {true, false, true});
  const GridGeometry<4> g4({9, 8, 7, 9}, GridGeometry<4>::unitSpacing(), engine::WorldPoint<4>::Zero(),
                           {true, true, true, true});
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name << " in 2-D, both axes periodic, random speeds") {
      checkAgainstUnrolled<2>(name, randomSpeed<2>(g2, 1), {2, 34});
    }
    DYNAMIC_SECTION(name << " in 2-D, the second axis periodic") {
      checkAgainstUnrolled<2>(name, randomSpeed<2>(g2x, 2), {28, 1});
    }
    DYNAMIC_SECTION(name << " in 3-D, two axes periodic") {
      checkAgainstUnrolled<3>(name, randomSpeed<3>(g3, 3), {1, 6, 9});
    }
    DYNAMIC_SECTION(name << " in 4-D, every axis periodic") {
      checkAgainstUnrolled<4>(name, randomSpeed<4>(g4, 4), {0, 7, 3, 8});
    }
  }
}

TEST_CASE("Every Riemannian solver on a torus solves the unrolled grid with the source's images", "[harness][periodic][metric]") {
  const GridGeometry<2> g2({40, 36}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, true});
  const GridGeometry<3> g3({14, 13, 12}, GridGeometry<3>::unitSpacing(), engine::WorldPoint<3>::Zero(), {true, false, true});
  const auto m2 = engine::alongDirection<2>(engine::planeDirection<2>(30.0), 5.0);
  const auto m3 = engine::alongDirection<3>({1.0, 2.0, -1.0}, 4.0);
  for (const auto& name : allSolvers()) {
    if (!solvers::Registry::global().info(name).traits.riemannian) continue;
    DYNAMIC_SECTION(name << " in 2-D, ratio 5 at 30 degrees") {
      checkAgainstUnrolled<2>(name, DenseGrid<double, 2>(g2, 1.0), {1, 34}, &m2, 2);
    }
    if (solvers::Registry::global().info(name).traits.riemannianDims < 3) continue;
    DYNAMIC_SECTION(name << " in 3-D, ratio 4, two axes periodic") {
      checkAgainstUnrolled<3>(name, DenseGrid<double, 3>(g3, 1.0), {12, 6, 0}, &m3, 2);
    }
  }
}

TEST_CASE("Every solver's torus distance is the nearest image's within the first-order bound", "[harness][periodic]") {
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name << " in 2-D, anisotropic spacing") {
      checkTorusDistance<2>(name, GridGeometry<2>({64, 50}, {1.0, 0.5}, engine::WorldPoint<2>::Zero(), {true, true}),
                            {3, 45});
    }
    DYNAMIC_SECTION(name << " in 3-D, one axis periodic") {
      checkTorusDistance<3>(name, GridGeometry<3>({24, 20, 22}, GridGeometry<3>::unitSpacing(),
                                                  engine::WorldPoint<3>::Zero(), {false, true, false}),
                            {12, 1, 11});
    }
    DYNAMIC_SECTION(name << " in 4-D, every axis periodic") {
      checkTorusDistance<4>(name, GridGeometry<4>({12, 11, 10, 12}, GridGeometry<4>::unitSpacing(),
                                                  engine::WorldPoint<4>::Zero(), {true, true, true, true}),
                            {11, 0, 5, 1});
    }
  }
}

TEST_CASE("A source beside a periodic border reaches the cells across it first", "[harness][periodic]") {
  const GridGeometry<2> g({40, 20}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, false});
  const DenseGrid<double, 2> speed(g, 1.0);
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({1, 10});
      const auto s = run(name, p);
      // Two cells back across the border, 37 forward.
      CHECK(s.arrival.at({39, 10}) == Approx(2.0).margin(1e-9));
      CHECK(s.arrival.at({38, 10}) == Approx(3.0).margin(1e-9));
      CHECK(s.arrival.at({20, 10}) == Approx(19.0).margin(1e-9));
      // The non-periodic axis still stops at its border.
      CHECK(s.arrival.at({1, 19}) == Approx(9.0).margin(1e-9));
    }
  }
}

TEST_CASE("Every solver on a torus gives the same field with 1 and 2 threads, dense and tiled", "[harness][periodic][threads]") {
  const GridGeometry<2> g2({70, 45}, {1.0, 0.5}, engine::WorldPoint<2>::Zero(), {true, true});
  const GridGeometry<4> g4({16, 9, 14, 13}, GridGeometry<4>::unitSpacing(), engine::WorldPoint<4>::Zero(),
                           {true, false, true, true});
  const auto speed2 = randomSpeed<2>(g2, 5);
  const auto speed4 = randomSpeed<4>(g4, 6);
  auto check = [](const std::string& name, const auto& speed, const auto& src) {
    using Dense = std::decay_t<decltype(speed)>;
    constexpr int n = Dense::dims;
    engine::TiledGrid<double, n> tiled(speed.geometry(), 1.0);
    test::forEachCell<n>(speed.geometry(), [&](Index i, const Coord<n>& c) { tiled.set(c, speed[i]); });
    Problem<Dense> dp(speed);
    Problem<engine::TiledGrid<double, n>> tp(tiled);
    dp.addSource(src);
    tp.addSource(src);
    const auto one = run(name, dp, 1);
    const auto two = run(name, dp, 2);
    const auto tiledTwo = run(name, tp, 2);
    std::int64_t differing = 0;
    test::forEachCell<n>(speed.geometry(), [&](Index i, const Coord<n>& c) {
      differing += !(one.arrival[i] == two.arrival[i]) + !(one.arrival[i] == tiledTwo.arrival.get(c));
    });
    INFO(name << " " << n << "-D");
    CHECK(one.report.status == SolveStatus::Converged);
    CHECK(differing == 0);
  };
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name << " in 2-D") { check(name, speed2, Coord<2>{69, 0}); }
    DYNAMIC_SECTION(name << " in 4-D") { check(name, speed4, Coord<4>{0, 4, 13, 0}); }
  }
}

TEST_CASE("An early stop on a torus stops at a target across the border", "[harness][periodic][stop]") {
  const GridGeometry<2> g({100, 80}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, true});
  const DenseGrid<double, 2> speed(g, 1.0);
  for (const auto& name : allSolvers()) {
    if (!solvers::Registry::global().info(name).traits.earlyStop) continue;
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({0, 0}).stopWhenAccepted({97, 78});
      const auto s = run(name, p);
      CHECK(s.report.stopReason == solvers::StopReason::TargetReached);
      // sqrt(13) across both borders (first order rounds it up, by at most
      // the harness's bound); 125 the long way.
      CHECK(s.arrival.at({97, 78}) >= std::sqrt(13.0) - 1e-9);
      CHECK(s.arrival.at({97, 78}) <= std::sqrt(13.0) + 1.0);
      // Far cells (about 50 from the source either way) were never reached.
      CHECK(std::isinf(s.arrival.at({50, 40})));
    }
  }
}

TEST_CASE("A periodic axis needs three cells", "[periodic][errors]") {
  CHECK_THROWS_WITH((GridGeometry<2>({2, 10}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, false})),
                    Contains("grid extent along periodic axis 0 is 2") && Contains("at least 3 cells"));
  CHECK_THROWS_WITH((GridGeometry<3>({5, 5, 1}, GridGeometry<3>::unitSpacing(), engine::WorldPoint<3>::Zero(),
                                     {false, false, true})),
                    Contains("periodic axis 2 is 1"));
  CHECK_NOTHROW(GridGeometry<2>({3, 1}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, false}));
}

TEST_CASE("A periodic grid and a plain one of the same shape do not match", "[periodic][errors]") {
  const GridGeometry<2> plain({10, 10});
  const DenseGrid<double, 2> speed(plain.withPeriodicity({true, false}), 1.0);
  DenseGrid<double, 2> arrival(plain);
  Problem<DenseGrid<double, 2>> p(speed);
  p.addSource({5, 5});
  auto solver = solvers::Registry::global().create<DenseGrid<double, 2>>("fmm");
  CHECK_THROWS_WITH(solver->solve(p, arrival), Contains("periodic"));
}
