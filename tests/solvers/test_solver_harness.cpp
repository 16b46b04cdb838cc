// The shared solver harness: every registered solver runs through the same
// problems, so a solver is tested the moment it is registered. Expectations
// depend only on the solver's declared traits (exact, order, early stop).

#include "eikon/engine/field_error.hpp"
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
using solvers::SolveStatus;
using solvers::StopReason;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> allSolvers() { return solvers::Registry::global().names(); }

template <int N>
solvers::Solution<DenseGrid<double, N>> run(const std::string& name, const Problem<DenseGrid<double, N>>& p,
                                            const solvers::ParamSet& params = {}, int threads = 0) {
  solvers::SolveOptions options;
  options.threads = threads;
  return solvers::solve(p, name, params, options);
}

// Tolerance for agreement with the reference `fmm`: an exact solver converges to
// the same discrete solution (up to its stopping tolerance); an approximate one
// only to within its documented error.
double agreementTolerance(const solvers::SolverInfo& info) { return info.traits.exact ? 1e-6 : 1e-2; }

// First-order upwind error from a point source: O(h log(R/h)), the log from the
// source singularity (Zhao, "A fast sweeping method for Eikonal equations",
// Math. Comp. 74, 2005). Theory gives the rate, not the constant: the constant
// here is a regression limit with about 2x headroom over the errors measured in
// 2-D to 4-D, far below the O(R) error of an inconsistent update (the L1 metric
// is 0.29 R off on a diagonal).
double firstOrderBound(double h, double radius, int dims) {
  return h * (1.0 + 0.5 * (dims - 1) * std::log(std::max(radius / h, 1.0)));
}

template <int N>
void checkPointSource(const std::string& name, std::int64_t n, const std::array<double, N>& spacing) {
  const GridGeometry<N> g(test::cube<N>(n), spacing);
  const DenseGrid<double, N> speed(g, 1.0);
  Coord<N> src;
  src.fill(n / 2);
  Problem<DenseGrid<double, N>> p(speed);
  p.addSource(src);
  const auto s = run<N>(name, p);
  CHECK(s.report.status == SolveStatus::Converged);
  CHECK(s.report.acceptedCells == g.cellCount());
  CHECK(s.report.unreachableCells == 0);

  const double hMax = *std::max_element(spacing.begin(), spacing.end());
  double radius = 0.0;
  for (int a = 0; a < N; ++a) radius += std::pow(spacing[a] * static_cast<double>(n / 2), 2);
  radius = std::sqrt(radius);
  const double bound = firstOrderBound(hMax, radius, N);
  bool allFinite = true;
  double worstOver = 0.0, worstUnder = 0.0, worstAxis = 0.0;
  test::forEachCell<N>(g, [&](Index i, const Coord<N>& c) {
    const double exact = test::distance<N>(g, c, src);
    const double t = s.arrival[i];
    allFinite = allFinite && std::isfinite(t);
    worstOver = std::max(worstOver, t - exact);
    worstUnder = std::max(worstUnder, exact - t);
    int offAxis = 0;
    for (int a = 0; a < N; ++a) offAxis += c[a] != src[a];
    // On an axis through the source every update is one-dimensional: exact.
    if (offAxis <= 1) worstAxis = std::max(worstAxis, std::abs(t - exact));
  });
  INFO(name << " " << N << "-D point source: max over " << worstOver << ", max under " << worstUnder
            << ", bound " << bound << " (h " << hMax << ", R " << radius << ")");
  CHECK(allFinite);
  // The monotone first-order scheme never undercuts the Euclidean distance.
  CHECK(worstUnder <= 1e-9 * radius);
  CHECK(worstOver <= bound);
  CHECK(worstAxis <= 1e-9 * radius);
}

}  // namespace

TEST_CASE("Every solver reproduces point-source distances within the first-order bound", "[harness]") {
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name << " in 2-D") { checkPointSource<2>(name, 101, {1.0, 1.0}); }
    DYNAMIC_SECTION(name << " in 3-D") { checkPointSource<3>(name, 33, {1.0, 1.0, 1.0}); }
    DYNAMIC_SECTION(name << " in 4-D") { checkPointSource<4>(name, 15, {1.0, 1.0, 1.0, 1.0}); }
    DYNAMIC_SECTION(name << " with anisotropic spacing in 2-D") { checkPointSource<2>(name, 81, {1.0, 0.5}); }
    DYNAMIC_SECTION(name << " with anisotropic spacing in 3-D") {
      checkPointSource<3>(name, 25, {0.5, 1.0, 0.25});
    }
  }
}

TEST_CASE("Every solver's first-order error shrinks like h log(1/h) under refinement", "[harness]") {
  // On the unit square the world error is h (a + b log(1/h)); refining h by 4
  // divides it by about 3 (4 times a log ratio). An O(1) error would not shrink.
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      double errors[2];
      const std::int64_t sizes[2] = {41, 161};
      for (int k = 0; k < 2; ++k) {
        const double h = 1.0 / static_cast<double>(sizes[k] - 1);
        const GridGeometry<2> g({sizes[k], sizes[k]}, {h, h});
        const DenseGrid<double, 2> speed(g, 1.0);
        Problem<DenseGrid<double, 2>> p(speed);
        p.addSource({sizes[k] / 4, sizes[k] / 2});
        const auto s = run<2>(name, p);
        const Coord<2> src{sizes[k] / 4, sizes[k] / 2};
        const std::vector<engine::DistanceSource<2>> at = {{src, 0.0}};
        errors[k] = engine::exactDistanceError(s.arrival, std::span(at), 1.0).maxErr;
      }
      INFO("errors " << errors[0] << " -> " << errors[1]);
      CHECK(errors[0] / errors[1] >= 2.5);
    }
  }
}

namespace {

// Max error outside a ball of radius 0.1 around the centre of the unit cube,
// the ball's cells given exact distances as sources: smooth data, so the error
// is O(h^order), free of the point-source singularity.
template <int N>
double ballError(const std::string& name, std::int64_t n, int order) {
  const double h = 1.0 / static_cast<double>(n - 1);
  std::array<double, N> spacing;
  spacing.fill(h);
  const GridGeometry<N> g(test::cube<N>(n), spacing);
  const DenseGrid<double, N> speed(g, 1.0);
  Problem<DenseGrid<double, N>> p(speed);
  engine::WorldPoint<N> centre;
  centre.fill(0.5);
  test::forEachCell<N>(g, [&](Index, const Coord<N>& c) {
    const double r = (g.worldOf(c) - centre).norm();
    if (r <= 0.1) p.addSource(c, r);
  });
  solvers::ParamSet params;
  params.set("order", std::to_string(order));
  const auto s = run<N>(name, p, params);
  return engine::fieldError(s.arrival, [&](Index, const Coord<N>& c) { return (g.worldOf(c) - centre).norm(); }).maxErr;
}

}  // namespace

TEST_CASE("Every second-order solver converges at second order on smooth data", "[harness][order]") {
  for (const auto& name : allSolvers()) {
    if (solvers::Registry::global().info(name).traits.order < 2) continue;
    DYNAMIC_SECTION(name) {
      const double first = ballError<2>(name, 201, 1);
      const double coarse = ballError<2>(name, 101, 2);
      const double fine = ballError<2>(name, 201, 2);
      INFO("first order " << first << "; second order " << coarse << " -> " << fine);
      // Halving h divides an O(h^2) error by 4 (measured 4.0-4.5); the limits
      // (3, and 5x below first order) leave room for the first-order updates
      // the scheme falls back to where a second neighbour is missing.
      CHECK(coarse / fine >= 3.0);
      CHECK(fine <= first / 5.0);
    }
    DYNAMIC_SECTION(name << " in 3-D") {
      const double first = ballError<3>(name, 61, 1);
      const double coarse = ballError<3>(name, 31, 2);
      const double fine = ballError<3>(name, 61, 2);
      INFO("first order " << first << "; second order " << coarse << " -> " << fine);
      // Pre-asymptotic on grids this coarse (the ball is 3 cells wide at n = 31):
      // measured 3.2 per halving and 12x below first order.
      CHECK(coarse / fine >= 2.5);
      CHECK(fine <= first / 5.0);
    }
  }
}

TEST_CASE("Every solver takes the minimum over several sources with their initial values", "[harness]") {
  const GridGeometry<2> g({81, 61});
  const DenseGrid<double, 2> speed(g, 2.0);
  struct Src { Coord<2> cell; double value; };
  // Compatible values: the source given 7 is farther than 7 time units (14 cells at F = 2) from the others.
  const std::vector<Src> sources = {{{10, 10}, 0.0}, {{60, 50}, 0.0}, {{40, 5}, 7.0}};
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      for (const auto& s : sources) p.addSource(s.cell, s.value);
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::Converged);
      std::vector<engine::DistanceSource<2>> at;
      for (const auto& src : sources) at.push_back({src.cell, src.value});
      const auto err = engine::exactDistanceError(s.arrival, std::span(at), 2.0);
      INFO("over " << err.maxOver << ", under " << err.maxUnder);
      // Where two waves meet, the update combines an axis from each and can
      // undercut both: by at most (1 - 1/sqrt 2) h / F, two neighbours one
      // cell upwind giving h / (F sqrt 2) where each wave alone gives h / F.
      CHECK(err.maxUnder <= (1.0 - std::sqrt(0.5)) * 1.0 / 2.0);
      CHECK(err.maxOver <= firstOrderBound(1.0, 60.0, 2) / 2.0);
      CHECK(s.arrival.at({40, 5}) == 7.0);
      CHECK(s.arrival.at({10, 12}) == Approx(1.0));
    }
  }
}

TEST_CASE("Every solver keeps source values as given (Dirichlet data)", "[harness]") {
  const GridGeometry<2> g({30, 30});
  const DenseGrid<double, 2> speed(g, 1.0);
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      // The second source is reached from the first after 1, but keeps its 50;
      // a duplicate of the first keeps the smaller of its two values.
      p.addSource({10, 10}, 0.5).addSource({10, 10}, 0.0).addSource({10, 11}, 50.0);
      const auto s = run<2>(name, p);
      CHECK(s.arrival.at({10, 10}) == 0.0);
      CHECK(s.arrival.at({10, 11}) == 50.0);
      // Beyond the fixed cell, the wave comes around it, not through it.
      CHECK(s.arrival.at({10, 12}) > 2.0);
      CHECK(s.arrival.at({10, 12}) < 5.0);
      CHECK(s.arrival.at({10, 9}) == Approx(1.0));
    }
  }
}

TEST_CASE("Every solver orders negative source values below positive ones", "[harness]") {
  // Source values may be negative (a signed band, a shifted level set): the
  // arrival is min over sources of (value + distance) whatever their signs.
  // fmm's radix heap once keyed on raw bit patterns, which order negatives in
  // reverse: the -1 source was popped after the 0.3 one.
  const GridGeometry<2> g({9, 9});
  const DenseGrid<double, 2> speed(g, 1.0);
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({2, 2}, -1.0).addSource({2, 3}, 0.3).addSource({8, 8}, -5.0);
      const auto s = run<2>(name, p);
      CHECK(s.arrival.at({2, 2}) == -1.0);
      CHECK(s.arrival.at({2, 3}) == 0.3);
      // Along an axis from a single source the upwind schemes are exact.
      CHECK(s.arrival.at({2, 1}) == Approx(0.0).margin(1e-12));
      CHECK(s.arrival.at({2, 0}) == Approx(1.0));
      CHECK(s.arrival.at({0, 2}) == Approx(1.0));
      CHECK(s.arrival.at({8, 7}) == Approx(-4.0));
      CHECK(s.arrival.at({5, 8}) == Approx(-2.0));
    }
  }
}

TEST_CASE("Every solver goes around a wall through its gap", "[harness][obstacles]") {
  // A one-cell wall at column 50 over rows 0..79; the gap is rows 80..100.
  const GridGeometry<2> g({101, 101});
  DenseGrid<double, 2> speed(g, 1.0);
  for (std::int64_t i = 0; i < 80; ++i) speed.at({i, 50}) = 0.0;
  const Coord<2> src{20, 20};
  const Coord<2> behind{20, 80};
  // Continuous geodesic around the wall's end (the corners of the obstacle
  // cells at (79.5, 49.5) and (79.5, 50.5)).
  const double leg = std::hypot(79.5 - 20.0, 49.5 - 20.0);
  const double geodesic = 2.0 * leg + 1.0;
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource(src);
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::Converged);
      CHECK(s.report.acceptedCells == g.cellCount() - 80);
      for (std::int64_t i = 0; i < 80; ++i) CHECK(std::isinf(s.arrival.at({i, 50})));
      const double t = s.arrival.at(behind);
      INFO("arrival behind the wall " << t << ", geodesic " << geodesic << ", straight line 60");
      // The monotone scheme stays above the continuous geodesic up to where the
      // discrete wall ends: the corner lies between the last wall centre (79)
      // and the first gap centre (80), half a cell either way.
      CHECK(t >= geodesic - 0.5);
      CHECK(t <= geodesic + firstOrderBound(1.0, geodesic, 2));
      // On the source's side, nothing changes: the distance is Euclidean to first order.
      CHECK(s.arrival.at({20, 40}) == Approx(20.0));
    }
  }
}

TEST_CASE("Every solver leaves an enclosed region at +inf and reports it unreachable", "[harness][obstacles]") {
  const GridGeometry<2> g({40, 40});
  DenseGrid<double, 2> speed(g, 1.0);
  for (std::int64_t k = 10; k <= 20; ++k) {
    speed.at({10, k}) = speed.at({20, k}) = speed.at({k, 10}) = speed.at({k, 20}) = 0.0;
  }
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({2, 2});
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::Unreachable);
      CHECK(s.report.unreachableCells == 81);
      std::int64_t finite = 0;
      test::forEachCell<2>(g, [&](Index i, const Coord<2>& c) {
        const bool inside = c[0] > 10 && c[0] < 20 && c[1] > 10 && c[1] < 20;
        if (inside || speed[i] == 0.0) {
          CHECK(std::isinf(s.arrival[i]));
        } else {
          ++finite;
          CHECK(std::isfinite(s.arrival[i]));
        }
      });
      CHECK(finite == 1600 - 81 - 40);
    }
  }
}

TEST_CASE("Every solver reports a problem without sources", "[harness]") {
  const DenseGrid<double, 3> speed(GridGeometry<3>({5, 6, 7}), 1.0);
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      const auto s = run<3>(name, Problem<DenseGrid<double, 3>>(speed));
      CHECK(s.report.status == SolveStatus::NoSources);
      CHECK(s.report.acceptedCells == 0);
      for (double t : s.arrival.values()) CHECK(std::isinf(t));
    }
  }
}

TEST_CASE("Every solver agrees with fmm on varying speeds", "[harness][agreement]") {
  const GridGeometry<2> g2({90, 70});
  DenseGrid<double, 2> checker(g2), random2(g2);
  test::forEachCell<2>(g2, [&](Index i, const Coord<2>& c) {
    checker[i] = ((c[0] / 7 + c[1] / 7) % 2 == 0) ? 1.0 : 10.0;
  });
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  for (double& v : random2.values()) v = u(rng);
  const GridGeometry<3> g3({20, 25, 18}, {1.0, 0.5, 2.0});
  DenseGrid<double, 3> random3(g3);
  for (double& v : random3.values()) v = u(rng);

  auto agree = [](const auto& a, const auto& b, double tol) {
    double worst = 0.0;
    for (Index i = 0; i < a.size(); ++i) {
      if (std::isinf(a[i]) || std::isinf(b[i])) {
        REQUIRE(std::isinf(a[i]) == std::isinf(b[i]));
        continue;
      }
      worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), 1e-300));
    }
    INFO("worst relative difference " << worst);
    CHECK(worst <= tol);
  };
  for (const auto& name : allSolvers()) {
    const double tol = agreementTolerance(solvers::Registry::global().info(name));
    DYNAMIC_SECTION(name << " on a 1:10 checkerboard") {
      Problem<DenseGrid<double, 2>> p(checker);
      p.addSource({45, 35});
      agree(run<2>(name, p).arrival, run<2>("fmm", p).arrival, tol);
    }
    DYNAMIC_SECTION(name << " on random speeds in 2-D") {
      Problem<DenseGrid<double, 2>> p(random2);
      p.addSource({3, 60}).addSource({80, 10});
      agree(run<2>(name, p).arrival, run<2>("fmm", p).arrival, tol);
    }
    DYNAMIC_SECTION(name << " on random speeds in 3-D with anisotropic spacing") {
      Problem<DenseGrid<double, 3>> p(random3);
      p.addSource({10, 12, 9});
      agree(run<3>(name, p).arrival, run<3>("fmm", p).arrival, tol);
    }
  }
}

TEST_CASE("Every solver gives the same field with 1 and 2 threads", "[harness][threads]") {
  const GridGeometry<2> g({120, 100});
  DenseGrid<double, 2> speed(g);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  for (double& v : speed.values()) v = u(rng);
  // Large enough in 4-D for every solver's parallel path (fim's active list
  // passes the size at which it goes parallel).
  const GridGeometry<4> g4({16, 15, 14, 13});
  DenseGrid<double, 4> speed4(g4);
  for (double& v : speed4.values()) v = u(rng);
  auto identical = [](const auto& a, const auto& b) {
    for (Index i = 0; i < a.size(); ++i) {
      if (!(a[i] == b[i])) return false;
    }
    return true;
  };
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name << " in 2-D") {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({60, 50});
      const auto one = run<2>(name, p, {}, 1);
      const auto two = run<2>(name, p, {}, 2);
      CHECK(identical(one.arrival, two.arrival));
      if (!solvers::Registry::global().info(name).traits.parallel) CHECK(two.report.threads == 1);
    }
    DYNAMIC_SECTION(name << " in 4-D") {
      Problem<DenseGrid<double, 4>> p(speed4);
      p.addSource({8, 7, 7, 6}).addSource({0, 0, 0, 0});
      const auto one = run<4>(name, p, {}, 1);
      const auto two = run<4>(name, p, {}, 2);
      CHECK(identical(one.arrival, two.arrival));
      CHECK(one.report.status == SolveStatus::Converged);
    }
  }
}

TEST_CASE("Every early-stopping solver honours targets, arrival limits and time budgets", "[harness][stop]") {
  const GridGeometry<2> g({101, 101});
  DenseGrid<double, 2> speed(g);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(1.0, 3.0);
  for (double& v : speed.values()) v = u(rng);
  for (const auto& name : allSolvers()) {
    const auto info = solvers::Registry::global().info(name);
    if (!info.traits.earlyStop) continue;
    Problem<DenseGrid<double, 2>> full(speed);
    full.addSource({50, 50});
    // auto: the full solve by the marcher it hands stopped solves to (its
    // full solve may go to a sweeper, whose values are not a marcher's bits).
    const auto stopping = run<2>(name, Problem<DenseGrid<double, 2>>(speed).addSource({50, 50}).setArrivalLimit(1.0));
    const auto reference = run<2>(stopping.report.solver, full);
    // Early-stopped values are final: they equal the full solve's.
    auto checkFinalValues = [&](const DenseGrid<double, 2>& t) {
      for (Index i = 0; i < t.size(); ++i) {
        if (std::isfinite(t[i])) REQUIRE(t[i] == Approx(reference.arrival[i]).epsilon(1e-9));
      }
    };
    DYNAMIC_SECTION(name << ": stop at a target cell") {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({50, 50}).stopWhenAccepted({60, 55});
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::StoppedEarly);
      CHECK(s.report.stopReason == StopReason::TargetReached);
      CHECK(s.report.acceptedCells < g.cellCount());
      CHECK(s.arrival.at({60, 55}) == Approx(reference.arrival.at({60, 55})).epsilon(1e-9));
      checkFinalValues(s.arrival);
    }
    DYNAMIC_SECTION(name << ": stop once every one of several targets is accepted") {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({50, 50}).stopWhenAccepted({55, 50}).stopWhenAccepted({50, 80});
      const auto s = run<2>(name, p);
      CHECK(s.report.stopReason == StopReason::TargetReached);
      CHECK(std::isfinite(s.arrival.at({55, 50})));
      CHECK(std::isfinite(s.arrival.at({50, 80})));
      checkFinalValues(s.arrival);
    }
    // A solve from the centre with an arrival limit: stopped for it, nothing
    // above it; with reachedBelow, every cell the reference puts below it reached.
    auto checkArrivalLimit = [&](double limit, bool reachedBelow) {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({50, 50}).setArrivalLimit(limit);
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::StoppedEarly);
      CHECK(s.report.stopReason == StopReason::ArrivalLimit);
      for (Index i = 0; i < s.arrival.size(); ++i) {
        if (std::isfinite(s.arrival[i])) REQUIRE(s.arrival[i] <= limit);
        if (reachedBelow && reference.arrival[i] < limit - 1e-9) REQUIRE(std::isfinite(s.arrival[i]));
      }
      checkFinalValues(s.arrival);
    };
    DYNAMIC_SECTION(name << ": arrival limit") { checkArrivalLimit(15.0, true); }
    DYNAMIC_SECTION(name << ": arrival limit just below the largest arrival") {
      // The last cells are left over in the last queue entries (ufmm: the
      // bucket straddling the limit), so the queue empties without the limit
      // check at its head ever firing: the solve must still say it stopped.
      double largest = 0.0;
      for (Index i = 0; i < reference.arrival.size(); ++i) {
        if (std::isfinite(reference.arrival[i])) largest = std::max(largest, reference.arrival[i]);
      }
      checkArrivalLimit(largest - 1e-3, false);
    }
    DYNAMIC_SECTION(name << ": time budget") {
      const GridGeometry<2> big({301, 301});
      const DenseGrid<double, 2> unit(big, 1.0);
      Problem<DenseGrid<double, 2>> p(unit);
      p.addSource({150, 150}).setTimeBudget(1e-9);
      const auto s = run<2>(name, p);
      CHECK(s.report.status == SolveStatus::StoppedEarly);
      CHECK(s.report.stopReason == StopReason::TimeBudget);
      CHECK(s.report.acceptedCells < big.cellCount());
      Problem<DenseGrid<double, 2>> full301(unit);
      full301.addSource({150, 150});
      // The solver that did the work (auto hands a stopped solve to a marcher,
      // the full one on this smooth speed perhaps to a sweeper).
      const auto whole = run<2>(s.report.solver, full301);
      for (Index i = 0; i < s.arrival.size(); ++i) {
        if (std::isfinite(s.arrival[i])) REQUIRE(s.arrival[i] == whole.arrival[i]);
      }
      // A budget that cannot run out changes nothing.
      Problem<DenseGrid<double, 2>> generous(unit);
      generous.addSource({150, 150}).setTimeBudget(1e6);
      const auto g2 = run<2>(name, generous);
      CHECK(g2.report.status == SolveStatus::Converged);
      CHECK(g2.report.acceptedCells == big.cellCount());
    }
    DYNAMIC_SECTION(name << ": sources not yet reached keep their values after an early stop") {
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({50, 50}).addSource({5, 5}, 40.0).stopWhenAccepted({52, 50});
      const auto s = run<2>(name, p);
      CHECK(s.report.stopReason == StopReason::TargetReached);
      CHECK(s.arrival.at({5, 5}) == 40.0);
      CHECK(std::isinf(s.arrival.at({5, 6})));
    }
  }
}

TEST_CASE("Solvers without early stop reject stop conditions by name", "[harness][stop][errors]") {
  const DenseGrid<double, 2> speed(GridGeometry<2>({20, 20}), 1.0);
  for (const auto& name : allSolvers()) {
    if (solvers::Registry::global().info(name).traits.earlyStop) continue;
    DYNAMIC_SECTION(name) {
      Problem<DenseGrid<double, 2>> target(speed), budget(speed), limit(speed);
      target.addSource({1, 1}).stopWhenAccepted({5, 5});
      budget.addSource({1, 1}).setTimeBudget(10.0);
      limit.addSource({1, 1}).setArrivalLimit(3.0);
      for (const auto* p : {&target, &budget, &limit}) {
        CHECK_THROWS_WITH(run<2>(name, *p), Contains("solver '" + name + "' does not support stop conditions"));
      }
    }
  }
}

TEST_CASE("Every solver rejects bad speeds, sources on obstacles and mismatched grids", "[harness][errors]") {
  const GridGeometry<2> g({10, 12});
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      auto solver = solvers::Registry::global().create<engine::DenseGrid2d>(name);
      DenseGrid<double, 2> arrival(g);
      auto attempt = [&](DenseGrid<double, 2>& speed) {
        Problem<DenseGrid<double, 2>> p(speed);
        p.addSource({1, 1});
        solver->solve(p, arrival);
      };
      DenseGrid<double, 2> speed(g, 1.0);
      speed.at({3, 4}) = std::nan("");
      CHECK_THROWS_WITH(attempt(speed), Contains("speed at cell (3, 4) is NaN"));
      speed.at({3, 4}) = -0.5;
      CHECK_THROWS_WITH(attempt(speed), Contains("speed at cell (3, 4) is negative"));
      speed.at({3, 4}) = test::inf;
      CHECK_THROWS_WITH(attempt(speed), Contains("speed at cell (3, 4) is inf; supported speeds are 0"));
      speed.at({3, 4}) = 1e155;  // 1/F² underflowed: every cell arrived at 0 or was "unreachable"
      CHECK_THROWS_WITH(attempt(speed), Contains("speed at cell (3, 4) is 1e+155; supported speeds are 0 (an obstacle) "
                                                 "and [1e-50, 1e+50]"));
      speed.at({3, 4}) = 1.0;
      speed.at({1, 1}) = 0.0;
      CHECK_THROWS_WITH(attempt(speed), Contains("source (1, 1) lies on an obstacle"));
      speed.at({1, 1}) = 1.0;
      speed.at({3, 4}) = 1e-200;
      CHECK_THROWS_WITH(attempt(speed), Contains("speed at cell (3, 4) is 1e-200; supported speeds"));
      speed.at({3, 4}) = 1.0;
      DenseGrid<double, 2> wrong(GridGeometry<2>({12, 10}));
      Problem<DenseGrid<double, 2>> p(speed);
      p.addSource({1, 1});
      CHECK_THROWS_WITH(solver->solve(p, wrong), Contains("does not match the speed grid"));
      CHECK_THROWS_WITH(solver->solve(p, speed), Contains("the arrival grid is the speed grid"));
      solvers::SolveOptions negative;
      negative.threads = -1;
      CHECK_THROWS_WITH(solver->solve(p, arrival, negative), Contains("thread count is -1; it must lie in [0, 256]"));
      solvers::SolveOptions tooMany;
      tooMany.threads = solvers::maxThreads + 1;
      CHECK_THROWS_WITH(solver->solve(p, arrival, tooMany), Contains("thread count is 257"));
      CHECK_NOTHROW(solver->solve(p, arrival));
      if (solver->traits().earlyStop) {
        speed.at({6, 6}) = 0.0;
        Problem<DenseGrid<double, 2>> q(speed);
        q.addSource({1, 1}).stopWhenAccepted({6, 6});
        CHECK_THROWS_WITH(solver->solve(q, arrival), Contains("stop target (6, 6) lies on an obstacle"));
      }
    }
  }
}

static_assert(!std::is_constructible_v<Problem<DenseGrid<double, 2>>, DenseGrid<double, 2>&&>,
              "a Problem must not bind to a temporary speed grid");

TEST_CASE("Problems reject sources and targets outside the grid", "[harness][errors]") {
  const DenseGrid<double, 3> speed(GridGeometry<3>({4, 5, 6}), 1.0);
  Problem<DenseGrid<double, 3>> p(speed);
  CHECK_THROWS_WITH(p.addSource({4, 0, 0}), Contains("source (4, 0, 0) is outside the 4x5x6 grid"));
  CHECK_THROWS_WITH(p.addSource({0, -1, 0}), Contains("outside"));
  CHECK_THROWS_WITH(p.addSource({0, 0, 0}, std::nan("")), Contains("the value of source (0, 0, 0) is nan; it must lie in [-1e+100, 1e+100]"));
  CHECK_THROWS_WITH(p.stopWhenAccepted({0, 5, 0}), Contains("stop target (0, 5, 0) is outside"));
  CHECK_THROWS_WITH(p.setTimeBudget(0.0), Contains("positive number of seconds"));
  CHECK_THROWS_WITH(p.setArrivalLimit(std::nan("")), Contains("NaN"));
  CHECK(p.sources().empty());
}

// The supported ranges (ranges.hpp, problem.hpp) promise full precision at
// their ends: T scales exactly with h / F, so the field at the extremes, divided
// by h / F, must be the unit field to round-off. Outside them 1/F² underflowed
// (F = 1e155 gave 80 "unreachable" cells on an open grid) or overflowed.
TEST_CASE("Every solver is exact at the ends of the supported speed and spacing ranges", "[harness][ranges]") {
  struct Scale {
    double h, f;
  };
  const Scale scales[] = {{engine::minSpacing, solvers::maximumSpeed}, {engine::maxSpacing, solvers::minimumSpeed},
                          {engine::maxSpacing, solvers::maximumSpeed}, {engine::minSpacing, solvers::minimumSpeed}};
  for (const auto& name : allSolvers()) {
    DYNAMIC_SECTION(name) {
      const GridGeometry<3> unitGrid({9, 8, 7});
      DenseGrid<double, 3> unitSpeed(unitGrid, 1.0);
      unitSpeed.at({4, 2, 3}) = 0.0;  // an obstacle, so that the wave bends
      Problem<DenseGrid<double, 3>> unit(unitSpeed);
      unit.addSource({1, 1, 1});
      const auto reference = run<3>(name, unit);
      for (const Scale& s : scales) {
        INFO("h = " << s.h << ", F = " << s.f);
        const GridGeometry<3> g({9, 8, 7}, {s.h, s.h, s.h});
        DenseGrid<double, 3> speed(g, s.f);
        speed.at({4, 2, 3}) = 0.0;
        Problem<DenseGrid<double, 3>> p(speed);
        p.addSource({1, 1, 1});
        const auto scaled = run<3>(name, p);
        REQUIRE(scaled.report.status == SolveStatus::Converged);
        REQUIRE(scaled.report.unreachableCells == reference.report.unreachableCells);
        const double tau = s.h / s.f;
        double worst = 0.0;
        for (Index i = 0; i < g.cellCount(); ++i) {
          const double want = reference.arrival[i];
          if (!std::isfinite(want)) {
            REQUIRE_FALSE(std::isfinite(scaled.arrival[i]));
            continue;
          }
          worst = std::max(worst, std::abs(scaled.arrival[i] / tau - want) / std::max(want, 1.0));
        }
        CHECK(worst < 1e-12);
      }
    }
  }
}
