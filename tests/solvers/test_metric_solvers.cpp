// The Riemannian solvers (every solver with the `riemannian` trait: fmm,
// fmm-binary, fim on adaptive stencils, in 2-D to 4-D; fsm, lsm on the
// eight-neighbour Hopf-Lax scheme, in 2-D) against exact solutions: a
// constant metric from a point source has the exact distance
// √((x−s)ᵀ M (x−s)); both schemes are first order.
// Also: M = I/F² is the isotropic problem, solvers agree, thread counts and
// tiled grids give the same bits, obstacles, several sources, anisotropic
// spacing, early stop, and clear errors for bad metrics.

#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/speed_fields.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/metric_scheme.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

using namespace eikon;
using engine::Index;

namespace {

template <int N>
using Grid = engine::DenseGrid<double, N>;
template <int N>
using MetricGrid = engine::DenseGrid<engine::SymMatrix<N>, N>;

// The solvers that solve a metric problem in @p dims dimensions, of @p scheme only if given.
[[maybe_unused]] std::vector<std::string> riemannianSolvers(int dims = 2,
                                                            std::optional<solvers::MetricSchemeKind> scheme = {}) {
  std::vector<std::string> out;
  for (const auto& info : solvers::Registry::global().list()) {
    // auto hands a problem to one of the others, an isotropic one perhaps to
    // a non-Riemannian solver (test_auto_solver.cpp checks what it chooses).
    if (!info.traits.riemannian || info.traits.riemannianDims < dims || info.name == "auto") continue;
    if (!scheme || info.traits.metricScheme == *scheme) out.push_back(info.name);
  }
  return out;
}

template <int N, class GridT, class MetricT>
solvers::Solution<GridT> solveWith(const std::string& solver, const GridT& speed, const MetricT* metric,
                                   const std::vector<engine::Coord<N>>& sources, int threads = 1) {
  solvers::Problem<GridT> p(speed);
  if (metric != nullptr) p.setMetric(*metric);
  for (const auto& s : sources) p.addSource(s);
  solvers::SolveOptions o;
  o.threads = threads;
  return solvers::solve(p, solver, {}, o);
}

struct FieldErr {
  double max = 0.0;    // largest |T − exact| over the grid, relative to the largest exact distance
  double mean = 0.0;   // mean |T − exact|, same scale
};

// FieldErr of a constant-metric solve against min over sources of √(dxᵀ M dx).
template <int N>
FieldErr constantMetricError(const std::string& solver, const engine::GridGeometry<N>& g, const engine::SymMatrix<N>& m,
                          const std::vector<engine::Coord<N>>& sources) {
  const Grid<N> speed(g, 1.0);
  const MetricGrid<N> metric(g, m);
  const auto sol = solveWith<N>(solver, speed, &metric, sources);
  REQUIRE(sol.report.status == solvers::SolveStatus::Converged);
  double worst = 0.0, sum = 0.0, largest = 0.0;
  test::forEachCell<N>(g, [&](Index i, const engine::Coord<N>& c) {
    double exact = test::inf;
    for (const auto& s : sources) {
      std::array<double, N> dx{};
      for (int a = 0; a < N; ++a) dx[a] = g.worldOf(c)[a] - g.worldOf(s)[a];
      exact = std::min(exact, engine::metricLength<N>(m, dx));
    }
    const double e = std::abs(sol.arrival[i] - exact);
    worst = std::max(worst, e);
    sum += e;
    largest = std::max(largest, exact);
  });
  return {worst / largest, sum / static_cast<double>(g.cellCount()) / largest};
}

// The unit cube [0, 1]ᴺ with n cells a side, source at the centre cell.
template <int N>
engine::GridGeometry<N> unitCube(std::int64_t n) {
  std::array<double, N> h{};
  h.fill(1.0 / static_cast<double>(n - 1));
  return engine::GridGeometry<N>(test::cube<N>(n), h);
}

}  // namespace

TEST_CASE("constant metrics: the error falls with the resolution, 2-D, ratios 1 to 100, angles 0 to 45", "[metric][serial][study]") {
  for (double ratio : {1.0, 10.0, 100.0}) {
    for (double angle : {0.0, 30.0, 45.0}) {
      const auto m = engine::alongDirection<2>(engine::planeDirection<2>(angle), ratio);
      double previous = test::inf, previousMean = test::inf;
      for (std::int64_t n : {65, 129, 257, 513}) {
        const FieldErr e = constantMetricError<2>("fmm", unitCube<2>(n), m, {test::cube<2>(n / 2)});
        INFO("ratio " << ratio << " angle " << angle << " n " << n << " max " << e.max << " mean " << e.mean);
        CHECK(e.max < previous);
        // Measured rates of the mean error over the last doubling: 0.79 to 0.95
        // (first order less the point source's log factor).
        if (n == 513) CHECK(std::log2(previousMean / e.mean) >= 0.6);
        previous = e.max;
        previousMean = e.mean;
      }
    }
  }
}

TEST_CASE("constant metrics at 1024²: within 1 % of the largest distance at ratio 10, 3 % at ratio 100", "[metric][serial][study]") {
  for (double angle : {0.0, 30.0, 45.0}) {
    for (double ratio : {10.0, 100.0}) {
      const auto m = engine::alongDirection<2>(engine::planeDirection<2>(angle), ratio);
      const FieldErr e = constantMetricError<2>("fmm", unitCube<2>(1024), m, {test::cube<2>(512)});
      CHECK(e.max <= (ratio == 10.0 ? 0.01 : 0.03));
    }
  }
}

TEST_CASE("constant metrics in 3-D: the error falls with the resolution", "[metric][serial][study]") {
  for (double ratio : {1.0, 10.0, 100.0}) {
    const auto m = engine::alongDirection<3>({1.0, 0.5, 0.25}, ratio);
    double previous = test::inf;
    for (std::int64_t n : {17, 33, 65}) {
      const FieldErr e = constantMetricError<3>("fmm", unitCube<3>(n), m, {test::cube<3>(n / 2)});
      CHECK(e.max < previous);
      previous = e.max;
    }
  }
}

TEST_CASE("constant metrics in 4-D: the error falls with the resolution", "[metric][serial][study]") {
  for (double ratio : {1.0, 10.0, 100.0}) {
    const auto m = engine::alongDirection<4>({1.0, 0.5, 0.25, -0.4}, ratio);
    double previous = test::inf;
    for (std::int64_t n : {9, 17, 25}) {
      const FieldErr e = constantMetricError<4>("fmm", unitCube<4>(n), m, {test::cube<4>(n / 2)});
      CHECK(e.max < previous);
      previous = e.max;
    }
  }
}

namespace {

template <int N>
double largestDifference(const Grid<N>& a, const Grid<N>& b) {
  double worst = 0.0;
  for (Index i = 0; i < a.layout().indexSpace(); ++i) {
    if (std::isinf(a[i]) && std::isinf(b[i])) continue;
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

template <int N>
double largestFinite(const Grid<N>& a) {
  double out = 0.0;
  for (Index i = 0; i < a.layout().indexSpace(); ++i) {
    if (std::isfinite(a[i])) out = std::max(out, a[i]);
  }
  return out;
}

// Random speeds in [1, 4] as the isotropic problem and as M = I/F² with F = 1.
template <int N>
void checkIsotropicAsMetric(std::int64_t n) {
  const engine::GridGeometry<N> g(test::cube<N>(n), [] {
    std::array<double, N> h{};
    for (int a = 0; a < N; ++a) h[a] = 0.5 + 0.25 * a;
    return h;
  }());
  Grid<N> speed(g, 1.0);
  engine::fillRandom<N>(speed, 1.0, 4.0, 11);
  MetricGrid<N> metric(g);
  const Grid<N> ones(g, 1.0);
  for (Index i = 0; i < g.cellCount(); ++i) metric[i] = engine::SymMatrix<N>::scaledIdentity(1.0 / (speed[i] * speed[i]));
  const std::vector<engine::Coord<N>> sources{test::cube<N>(n / 3)};
  for (const std::string& solver : riemannianSolvers(N, solvers::MetricSchemeKind::AdaptiveStencils)) {
    const auto iso = solveWith<N>(solver, speed, static_cast<const MetricGrid<N>*>(nullptr), sources);
    const auto aniso = solveWith<N>(solver, ones, &metric, sources);
    // The metric form with M = I: the same scheme, coefficients 1/h² exactly.
    const MetricGrid<N> identity(g, engine::SymMatrix<N>::scaledIdentity(1.0));
    const auto unit = solveWith<N>(solver, speed, &identity, sources);
    INFO(solver << " " << N << "-D");
    CHECK(largestDifference<N>(iso.arrival, aniso.arrival) <= 1e-12 * largestFinite<N>(iso.arrival));
    CHECK(largestDifference<N>(iso.arrival, unit.arrival) <= 1e-12 * largestFinite<N>(iso.arrival));
  }
}

}  // namespace

TEST_CASE("M = I/F² is the isotropic problem: every adaptive-stencil solver matches its isotropic field to 1e-12", "[metric]") {
  REQUIRE(riemannianSolvers(4).size() >= 2);
  checkIsotropicAsMetric<2>(40);
  checkIsotropicAsMetric<3>(14);
  checkIsotropicAsMetric<4>(7);
}

namespace {

template <int N>
MetricGrid<N> spiral(std::int64_t n, double ratio) {
  return engine::spiralMetric<N>(engine::GridGeometry<N>(test::cube<N>(n), [] {
                                   std::array<double, N> h{};
                                   h.fill(1.0);
                                   return h;
                                 }()),
                                 ratio);
}

}  // namespace

TEST_CASE("fim converges to the field fmm marches to, and its bits do not depend on the thread count", "[metric]") {
  const auto m = spiral<2>(96, 10.0);
  const Grid<2> ones(m.geometry(), 1.0);
  const std::vector<engine::Coord<2>> sources{{20, 48}, {70, 30}};
  const auto marched = solveWith<2>("fmm", ones, &m, sources);
  const auto one = solveWith<2>("fim", ones, &m, sources, 1);
  const auto two = solveWith<2>("fim", ones, &m, sources, 2);
  const auto binary = solveWith<2>("fmm-binary", ones, &m, sources);
  REQUIRE(marched.report.status == solvers::SolveStatus::Converged);
  REQUIRE(one.report.status == solvers::SolveStatus::Converged);
  CHECK(largestDifference<2>(marched.arrival, one.arrival) <= 1e-9 * largestFinite<2>(marched.arrival));
  CHECK(largestDifference<2>(marched.arrival, binary.arrival) == 0.0);
  for (Index i = 0; i < m.layout().indexSpace(); ++i) REQUIRE(one.arrival[i] == two.arrival[i]);
  // 3-D, a constant metric: the same agreement.
  const auto m3 = engine::DenseGrid<engine::SymMatrix<3>, 3>(
      engine::GridGeometry<3>(test::cube<3>(24), {1.0, 1.0, 1.0}), engine::alongDirection<3>({1.0, -2.0, 0.5}, 10.0));
  const Grid<3> ones3(m3.geometry(), 1.0);
  const auto f3 = solveWith<3>("fmm", ones3, &m3, {{5, 12, 12}});
  const auto i3a = solveWith<3>("fim", ones3, &m3, {{5, 12, 12}}, 1);
  const auto i3b = solveWith<3>("fim", ones3, &m3, {{5, 12, 12}}, 2);
  CHECK(largestDifference<3>(f3.arrival, i3a.arrival) <= 1e-9 * largestFinite<3>(f3.arrival));
  for (Index i = 0; i < m3.layout().indexSpace(); ++i) REQUIRE(i3a.arrival[i] == i3b.arrival[i]);
}

TEST_CASE("a tiled metric gives the dense field, bit for bit, and allocates only where it differs", "[metric]") {
  const auto dense = spiral<2>(80, 10.0);
  const Grid<2> ones(dense.geometry(), 1.0);
  const engine::TiledGrid<double, 2> tiledOnes(dense.geometry(), 1.0);
  engine::TiledGrid<engine::SymMatrix<2>, 2> tiled(dense.geometry(), engine::SymMatrix<2>::scaledIdentity(1.0));
  for (Index i = 0; i < dense.layout().indexSpace(); ++i) tiled.set(dense.layout().cellOf(i), dense[i]);
  for (const std::string& solver : riemannianSolvers()) {
    const auto d = solveWith<2>(solver, ones, &dense, {{10, 10}});
    const auto t = solveWith<2>(solver, tiledOnes, &tiled, {{10, 10}});
    INFO(solver);
    REQUIRE(t.report.status == d.report.status);
    for (Index i = 0; i < dense.layout().indexSpace(); ++i) REQUIRE(d.arrival[i] == t.arrival.get(dense.layout().cellOf(i)));
  }
  // A constant metric as the tiled grid's uniform value: no metric tile at all, the field of the dense constant one.
  const auto m = engine::alongDirection<3>({1.0, 1.0, 0.0}, 5.0);
  const engine::GridGeometry<3> g3(test::cube<3>(20), {1.0, 1.0, 1.0});
  const engine::TiledGrid<engine::SymMatrix<3>, 3> uniform(g3, m);
  const engine::TiledGrid<double, 3> ones3t(g3, 1.0);
  const MetricGrid<3> dense3(g3, m);
  const Grid<3> ones3(g3, 1.0);
  const auto t3 = solveWith<3>("fmm", ones3t, &uniform, {{3, 4, 5}});
  const auto d3 = solveWith<3>("fmm", ones3, &dense3, {{3, 4, 5}});
  REQUIRE(uniform.allocatedTiles() == 0);
  for (Index i = 0; i < dense3.layout().indexSpace(); ++i) REQUIRE(d3.arrival[i] == t3.arrival.get(dense3.layout().cellOf(i)));
}

TEST_CASE("several sources: the field is the smallest exact distance from any of them", "[metric]") {
  const auto m = engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0);
  const FieldErr e = constantMetricError<2>("fmm", unitCube<2>(257), m, {{40, 40}, {200, 100}, {128, 230}});
  CHECK(e.max <= 0.01);
  const FieldErr f = constantMetricError<2>("fim", unitCube<2>(129), m, {{20, 20}, {100, 50}, {64, 115}});
  CHECK(f.max <= 0.02);
}

TEST_CASE("anisotropic grid spacing combined with a metric: exact distances in world units", "[metric][serial]") {
  const auto m = engine::alongDirection<2>(engine::planeDirection<2>(60.0), 10.0);
  const engine::GridGeometry<2> g({400, 200}, {0.0025, 0.005});
  const FieldErr e = constantMetricError<2>("fmm", g, m, {{200, 100}});
  CHECK(e.max <= 0.01);
  const auto m3 = engine::alongDirection<3>({0.3, 1.0, -0.2}, 10.0);
  const engine::GridGeometry<3> g3({48, 24, 32}, {0.02, 0.04, 0.03});
  const FieldErr e3 = constantMetricError<3>("fmm", g3, m3, {{24, 12, 16}});
  CHECK(e3.max <= 0.08);  // 3-D at 24 to 48 cells a side: the point source costs 4-6 % even isotropically
}

TEST_CASE("obstacles: never entered, the field goes around a thick wall, solvers agree", "[metric]") {
  const engine::GridGeometry<2> g({120, 120}, {1.0, 1.0});
  Grid<2> speed(g, 1.0);
  // A wall 12 cells thick (longer than any stencil vector at ratio 5) across axis 1, open near c0 = 110.
  for (std::int64_t c0 = 0; c0 < 100; ++c0) {
    for (std::int64_t c1 = 54; c1 < 66; ++c1) speed[c0 * 120 + c1] = 0.0;
  }
  const MetricGrid<2> metric(g, engine::alongDirection<2>(engine::planeDirection<2>(45.0), 5.0));
  const auto f = solveWith<2>("fmm", speed, &metric, {{10, 10}});
  const auto i = solveWith<2>("fim", speed, &metric, {{10, 10}}, 2);
  REQUIRE(f.report.status == solvers::SolveStatus::Converged);
  CHECK(largestDifference<2>(f.arrival, i.arrival) <= 1e-9 * largestFinite<2>(f.arrival));
  for (Index k = 0; k < g.cellCount(); ++k) {
    if (speed[k] == 0.0) REQUIRE(std::isinf(f.arrival[k]));
  }
  // Behind the wall the route goes round its end at c0 = 100: longer than the straight metric distance.
  const engine::Coord<2> behind{10, 110};
  const double straight = engine::metricLength<2>(metric[0], {0.0, 100.0});
  const double around = engine::metricLength<2>(metric[0], {95.0, 50.0}) + engine::metricLength<2>(metric[0], {-95.0, 50.0});
  CHECK(f.arrival[behind[0] * 120 + behind[1]] > 1.5 * straight);
  CHECK(f.arrival[behind[0] * 120 + behind[1]] == Approx(around).epsilon(0.05));
}

TEST_CASE("the fallback reaches cells no stencil reads: a source at a spiral's centre, a narrow passage", "[metric]") {
  // At the centre of spiral:10 the stencils of the cells around the source
  // turn away from it: without the fallback 4 cells of 96² were reached.
  const auto m = spiral<2>(96, 10.0);
  const Grid<2> ones(m.geometry(), 1.0);
  for (const std::string& solver : riemannianSolvers()) {
    const auto centre = solveWith<2>(solver, ones, &m, {{48, 48}}, 2);
    CHECK(centre.report.status == solvers::SolveStatus::Converged);
    CHECK(centre.report.unreachableCells == 0);
  }
  // A passage one cell wide along axis 1 through a wall 8 cells thick, with
  // the long axis at 30° (ratio 10): no stencil vector is (0, 1) and none
  // spans the wall, so the passage's cells read wall cells only and the
  // fallback's face steps carry the wave through. Beyond, the field is
  // finite and fmm = fim.
  const engine::GridGeometry<2> g({64, 64}, {1.0, 1.0});
  Grid<2> speed(g, 1.0);
  for (std::int64_t c0 = 0; c0 < 64; ++c0) {
    if (c0 == 32) continue;
    for (std::int64_t c1 = 28; c1 < 36; ++c1) speed[c0 * 64 + c1] = 0.0;
  }
  const MetricGrid<2> metric(g, engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0));
  const auto f = solveWith<2>("fmm", speed, &metric, {{32, 5}});
  const auto i = solveWith<2>("fim", speed, &metric, {{32, 5}}, 2);
  CHECK(f.report.status == solvers::SolveStatus::Converged);
  CHECK(std::isfinite(f.arrival[32 * 64 + 60]));
  CHECK(largestDifference<2>(f.arrival, i.arrival) <= 1e-9 * largestFinite<2>(f.arrival));
}

TEST_CASE("early stop with a metric: a target's value and every accepted value are those of the full solve", "[metric][serial]") {
  const auto m = spiral<2>(64, 10.0);
  const Grid<2> ones(m.geometry(), 1.0);
  const auto full = solveWith<2>("fmm", ones, &m, {{32, 10}});
  solvers::Problem<Grid<2>> p(ones);
  p.setMetric(m).addSource({32, 10}).stopWhenAccepted({32, 54});
  const auto early = solvers::solve(p, "fmm");
  REQUIRE(early.report.status == solvers::SolveStatus::StoppedEarly);
  REQUIRE(early.arrival[32 * 64 + 54] == full.arrival[32 * 64 + 54]);
  std::int64_t finite = 0;
  for (Index k = 0; k < m.layout().indexSpace(); ++k) {
    if (std::isfinite(early.arrival[k])) {
      ++finite;
      REQUIRE(early.arrival[k] == full.arrival[k]);
    }
  }
  CHECK(finite < m.layout().indexSpace());
}

TEST_CASE("bad metrics and unsupported solvers are clear errors", "[metric][serial]") {
  const engine::GridGeometry<2> g({16, 16}, {1.0, 1.0});
  const Grid<2> ones(g, 1.0);
  MetricGrid<2> metric(g, engine::SymMatrix<2>::scaledIdentity(1.0));
  auto solveError = [&](const std::string& solver, const solvers::ParamSet& params = {}) -> std::string {
    solvers::Problem<Grid<2>> p(ones);
    p.setMetric(metric).addSource({8, 8});
    try {
      (void)solvers::solve(p, solver, params);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "";
  };
  metric[3 * 16 + 4].at(0, 1) = 2.0;  // not positive definite
  CHECK_THAT(solveError("fmm"), Catch::Contains("metric at cell (3, 4)") && Catch::Contains("not positive definite"));
  CHECK_THAT(solveError("fim"), Catch::Contains("metric at cell (3, 4)"));
  metric[3 * 16 + 4].at(0, 1) = std::nan("");
  CHECK_THAT(solveError("fmm"), Catch::Contains("metric at cell (3, 4) entry m01 is nan"));
  metric[3 * 16 + 4] = engine::SymMatrix<2>::scaledIdentity(1.0);
  REQUIRE(solveError("fmm").empty());
  for (const std::string solver : {"ufmm", "pufmm"}) {
    CHECK_THAT(solveError(solver), Catch::Contains("isotropic problems only") && Catch::Contains("fmm, fmm-binary"));
  }
  metric[3 * 16 + 4].at(0, 1) = 2.0;  // the sweepers' scheme checks the metric alike
  CHECK_THAT(solveError("lsm"), Catch::Contains("metric at cell (3, 4)") && Catch::Contains("not positive definite"));
  metric[3 * 16 + 4] = engine::SymMatrix<2>::scaledIdentity(1.0);
  solvers::ParamSet order2;
  order2.set("order", "2");
  CHECK_THAT(solveError("fmm", order2), Catch::Contains("order 1 only"));
  // An obstacle's metric is never read: any value there is accepted.
  Grid<2> speed(g, 1.0);
  speed[5] = 0.0;
  metric[5].at(0, 0) = -1.0;
  solvers::Problem<Grid<2>> p(speed);
  p.setMetric(metric).addSource({8, 8});
  CHECK(solvers::solve(p, "fmm").report.status == solvers::SolveStatus::Converged);
  // Wrong shape.
  const MetricGrid<2> small(engine::GridGeometry<2>({16, 15}, {1.0, 1.0}));
  solvers::Problem<Grid<2>> q(ones);
  CHECK_THROWS_WITH(q.setMetric(small), Catch::Contains("metric grid 16x15 does not match the speed grid 16x16"));
}

TEST_CASE("the dependents a dense scheme lists are those the tiled scheme's test finds, in the same order",
          "[metric][serial]") {
  // A direction that turns from cell to cell (as a learned direction field's), an
  // obstacle block and a source: hundreds of distinct stencils, fallback cells
  // around the source, beside the block and along the borders. A constant
  // direction: one stencil, whose dependents the dense scheme finds without a list.
  const bool periodic = GENERATE(false, true);
  const bool constant = GENERATE(false, true);
  engine::Periodicity<2> wrap{};
  wrap[0] = periodic;
  const engine::GridGeometry<2> g(engine::Coord<2>{47, 31}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), wrap);
  MetricGrid<2> dense(g, engine::SymMatrix<2>::scaledIdentity(1.0));
  engine::TiledGrid<engine::SymMatrix<2>, 2> tiled(g, engine::SymMatrix<2>::scaledIdentity(1.0));
  Grid<2> speed(g, 1.0);
  engine::TiledGrid<double, 2> tiledSpeed(g, 1.0);
  for (Index i = 0; i < dense.layout().indexSpace(); ++i) {
    const auto c = dense.layout().cellOf(i);
    const double angle = constant ? 0.52 : 0.37 * static_cast<double>(c[0]) + 0.11 * static_cast<double>(c[0] * c[1] % 17);
    const auto m = engine::alongDirection<2>({std::cos(angle), std::sin(angle)}, 10.0);
    dense[i] = m;
    tiled.set(c, m);
    if (c[0] >= 20 && c[0] < 24 && c[1] >= 5 && c[1] < 25) {
      speed[i] = 0.0;
      tiledSpeed.set(c, 0.0);
    }
  }
  // On the heap: GCC 12 sees the schemes' scratch grids as maybe uninitialised on the stack.
  const auto listedScheme = std::make_unique<solvers::MetricScheme<Grid<2>>>();
  const auto testedScheme = std::make_unique<solvers::MetricScheme<engine::TiledGrid<double, 2>>>();
  auto& listed = *listedScheme;
  auto& tested = *testedScheme;
  const Index source = dense.layout().indexOf({10, 15});
  const std::vector<Index> denseSources{source};
  const std::vector<Index> tiledSources{tiledSpeed.layout().indexOf({10, 15})};
  listed.build(speed, dense, denseSources);
  tested.build(tiledSpeed, tiled, tiledSources);
  if (constant) {
    REQUIRE(listed.distinctStencils() == 1);
  } else {
    REQUIRE(listed.distinctStencils() > 100);
  }
  REQUIRE(listed.reach().size() == tested.reach().size());
  std::size_t total = 0;
  for (Index i = 0; i < dense.layout().indexSpace(); ++i) {
    const auto x = dense.layout().cellOf(i);
    std::vector<engine::Coord<2>> a, b;
    // Obstacles never update (a march skips them), and their stencil is id 0's:
    // the first passable cell's on a dense grid, the uniform value's on a tiled one.
    const auto passable = [&](const engine::Coord<2>& y) { return speed[dense.layout().indexOf(y)] > 0.0; };
    listed.forEachDependent(x, [&](Index j, const engine::Coord<2>& y) {
      REQUIRE(dense.layout().indexOf(y) == j);
      if (passable(y)) a.push_back(y);
    });
    tested.forEachDependent(x, [&](Index, const engine::Coord<2>& y) {
      if (passable(y)) b.push_back(y);
    });
    INFO("cell " << x[0] << "," << x[1]);
    REQUIRE(a == b);
    total += a.size();
  }
  CHECK(total > 0);
}

// ---- The sweepers' scheme: Hopf-Lax on the eight neighbours (ring_scheme.hpp), 2-D ----

TEST_CASE("the sweepers' metric scheme: the error falls at first order, within 1 % at ratio 10 and 3 % at ratio 100 on 1024²",
          "[metric][serial][study]") {
  for (double ratio : {1.0, 10.0, 100.0}) {
    for (double angle : {0.0, 30.0, 45.0}) {
      const auto m = engine::alongDirection<2>(engine::planeDirection<2>(angle), ratio);
      double previousMean = test::inf, previous = test::inf;
      for (std::int64_t n : {65, 129, 257, 513, 1024}) {
        const FieldErr e = constantMetricError<2>("lsm", unitCube<2>(n), m, {test::cube<2>(n / 2)});
        INFO("ratio " << ratio << " angle " << angle << " n " << n << " max " << e.max << " mean " << e.mean);
        CHECK(e.max < previous);
        // The mean error's rate over a doubling, measured: 0.5 to 0.8, rising
        // with the resolution (first order less the point source's log
        // factor; ratio 100 is the slowest to settle); over the last two
        // doublings 0.68 to 0.80.
        if (n >= 513) CHECK(std::log2(previousMean / e.mean) >= 0.65);
        if (n == 1024 && ratio > 1.0) CHECK(e.max <= (ratio == 10.0 ? 0.01 : 0.03));
        previous = e.max;
        previousMean = e.mean;
      }
    }
  }
}

TEST_CASE("the sweepers' metric scheme: lsm's unlocking reaches fsm's fixed point; threads and blocks change no bit",
          "[metric]") {
  // A turning metric, random speeds (the unlock bounds scale with the slowest),
  // an obstacle block and two sources.
  auto m = spiral<2>(96, 10.0);
  Grid<2> speed(m.geometry(), 1.0);
  engine::fillRandom<2>(speed, 1.0, 4.0, 5);
  for (std::int64_t c0 = 40; c0 < 56; ++c0) {
    for (std::int64_t c1 = 60; c1 < 70; ++c1) speed[c0 * 96 + c1] = 0.0;
  }
  const std::vector<engine::Coord<2>> sources{{20, 48}, {70, 30}};
  const auto one = solveWith<2>("lsm", speed, &m, sources, 1);
  REQUIRE(one.report.status == solvers::SolveStatus::Converged);
  for (const int threads : {2, 3}) {
    const auto other = solveWith<2>("lsm", speed, &m, sources, threads);
    for (Index i = 0; i < m.layout().indexSpace(); ++i) REQUIRE(one.arrival[i] == other.arrival[i]);
  }
  const auto fsm1 = solveWith<2>("fsm", speed, &m, sources, 1);
  const auto fsm2 = solveWith<2>("fsm", speed, &m, sources, 2);
  for (Index i = 0; i < m.layout().indexSpace(); ++i) REQUIRE(fsm1.arrival[i] == fsm2.arrival[i]);
  // fsm updates every cell every sweep until nothing changes: lsm skips only updates that could not.
  CHECK(largestDifference<2>(one.arrival, fsm1.arrival) <= 1e-9 * largestFinite<2>(one.arrival));
  CHECK(one.report.updates < fsm1.report.updates);
  // Another block side orders the sweeps differently: the same fixed point.
  solvers::Problem<Grid<2>> p(speed);
  p.setMetric(m);
  for (const auto& s : sources) p.addSource(s);
  for (const std::string block : {"2", "7"}) {
    solvers::ParamSet params;
    params.set("block", block);
    const auto b = solvers::solve(p, "lsm", params, {.threads = 2, .observer = nullptr});
    INFO("block " << block);
    CHECK(largestDifference<2>(one.arrival, b.arrival) <= 1e-9 * largestFinite<2>(one.arrival));
  }
  for (Index k = 0; k < m.layout().indexSpace(); ++k) {
    if (speed[k] == 0.0) REQUIRE(std::isinf(one.arrival[k]));
  }
}

TEST_CASE("the sweepers' metric scheme with M = I: the eight-neighbour scheme, speed and metric combined alike",
          "[metric]") {
  // F random with M = I, and F = 1 with M = I/F²: one scheme, to rounding.
  const engine::GridGeometry<2> g({40, 40}, {0.5, 0.75});
  Grid<2> speed(g, 1.0);
  engine::fillRandom<2>(speed, 1.0, 4.0, 11);
  MetricGrid<2> scaled(g);
  for (Index i = 0; i < g.cellCount(); ++i) scaled[i] = engine::SymMatrix<2>::scaledIdentity(1.0 / (speed[i] * speed[i]));
  const MetricGrid<2> identity(g, engine::SymMatrix<2>::scaledIdentity(1.0));
  const Grid<2> ones(g, 1.0);
  const auto a = solveWith<2>("lsm", speed, &identity, {{13, 13}});
  const auto b = solveWith<2>("lsm", ones, &scaled, {{13, 13}});
  CHECK(largestDifference<2>(a.arrival, b.arrival) <= 1e-12 * largestFinite<2>(a.arrival));
  // From a point source at unit speed the diagonal neighbours make it closer
  // to the Euclidean distance than the isotropic solvers' four-neighbour scheme.
  const engine::GridGeometry<2> u = unitCube<2>(257);
  const FieldErr ring = constantMetricError<2>("lsm", u, engine::SymMatrix<2>::scaledIdentity(1.0), {{128, 128}});
  const FieldErr faces = constantMetricError<2>("fmm", u, engine::SymMatrix<2>::scaledIdentity(1.0), {{128, 128}});
  INFO("ring " << ring.max << " faces " << faces.max);
  CHECK(ring.max < faces.max);
}

TEST_CASE("the sweepers' metric scheme: several sources, anisotropic spacing, a wall, a torus", "[metric]") {
  const auto m = engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0);
  // Several sources: first order, the error about halves with the cells a side (measured 1.98 % at 257²).
  const FieldErr coarse = constantMetricError<2>("lsm", unitCube<2>(257), m, {{40, 40}, {200, 100}, {128, 230}});
  const FieldErr fine = constantMetricError<2>("lsm", unitCube<2>(513), m, {{80, 80}, {400, 200}, {256, 460}});
  CHECK(coarse.max <= 0.03);
  CHECK(fine.max <= 0.65 * coarse.max);
  const engine::GridGeometry<2> g({400, 200}, {0.0025, 0.005});
  CHECK(constantMetricError<2>("lsm", g, engine::alongDirection<2>(engine::planeDirection<2>(60.0), 10.0), {{200, 100}}).max <=
        0.01);
  // The wall of the obstacle test: never entered, and the route goes round its end.
  const engine::GridGeometry<2> w({120, 120}, {1.0, 1.0});
  Grid<2> speed(w, 1.0);
  for (std::int64_t c0 = 0; c0 < 100; ++c0) {
    for (std::int64_t c1 = 54; c1 < 66; ++c1) speed[c0 * 120 + c1] = 0.0;
  }
  const MetricGrid<2> metric(w, engine::alongDirection<2>(engine::planeDirection<2>(45.0), 5.0));
  const auto f = solveWith<2>("lsm", speed, &metric, {{10, 10}}, 2);
  REQUIRE(f.report.status == solvers::SolveStatus::Converged);
  for (Index k = 0; k < w.cellCount(); ++k) {
    if (speed[k] == 0.0) REQUIRE(std::isinf(f.arrival[k]));
  }
  const double around = engine::metricLength<2>(metric[0], {95.0, 50.0}) + engine::metricLength<2>(metric[0], {-95.0, 50.0});
  CHECK(f.arrival[10 * 120 + 110] == Approx(around).epsilon(0.05));
  // A torus of 3 blocks along a periodic axis (block 16 on 48 cells): the
  // plan's block side is raised so that blocks touching across the border are
  // never swept at once; the bits stay those of one thread.
  const engine::GridGeometry<2> t(engine::Coord<2>{48, 40}, {1.0, 1.0}, engine::WorldPoint<2>::Zero(), {true, true});
  const Grid<2> ones(t, 1.0);
  const MetricGrid<2> tm(t, m);
  solvers::Problem<Grid<2>> p(ones);
  p.setMetric(tm).addSource({2, 37});
  solvers::ParamSet block;
  block.set("block", "16");
  const auto t1 = solvers::solve(p, "lsm", block, {.threads = 1, .observer = nullptr});
  const auto t2 = solvers::solve(p, "lsm", block, {.threads = 2, .observer = nullptr});
  REQUIRE(t1.report.status == solvers::SolveStatus::Converged);
  for (Index i = 0; i < t.cellCount(); ++i) REQUIRE(t1.arrival[i] == t2.arrival[i]);
}

TEST_CASE("the sweepers solve a metric in 2-D only: in 3-D a clear error names the solvers that do", "[metric][serial]") {
  const engine::GridGeometry<3> g(test::cube<3>(8), {1.0, 1.0, 1.0});
  const Grid<3> ones(g, 1.0);
  const MetricGrid<3> metric(g, engine::SymMatrix<3>::scaledIdentity(1.0));
  for (const std::string solver : {"lsm", "fsm"}) {
    solvers::Problem<Grid<3>> p(ones);
    p.setMetric(metric).addSource({4, 4, 4});
    CHECK_THROWS_WITH(solvers::solve(p, solver),
                      Catch::Contains("'" + solver + "' solves Riemannian problems in up to 2 dimensions") &&
                          Catch::Contains("in 3-D: fmm, fmm-binary, fim"));
  }
}

namespace {

// The memory a solve used: its speed and arrival grids and the scratch it reports.
template <int N>
double solveBytes(const solvers::Solution<Grid<N>>& sol) {
  return 16.0 * static_cast<double>(sol.arrival.geometry().cellCount()) + static_cast<double>(sol.report.peakBytes);
}

template <int N>
void checkEstimates(std::int64_t n) {
  const engine::GridGeometry<N> g(test::cube<N>(n), [] {
    std::array<double, N> h{};
    h.fill(1.0);
    return h;
  }());
  const Grid<N> speed(g, 1.0);
  const auto turning = spiral<N>(n, 10.0);
  std::array<double, N> u{};
  u.fill(1.0);
  u[0] = -0.5;
  const MetricGrid<N> constant(g, engine::alongDirection<N>(u, 10.0));
  CHECK(solvers::distinctMetricsBound(constant) == 1.0);
  CHECK(solvers::distinctMetricsBound(turning) == static_cast<double>(g.cellCount()));
  const auto centre = test::cube<N>(n / 2);
  for (const auto& name : riemannianSolvers(N)) {
    INFO(name << " on " << N << "-D " << n);
    const auto info = solvers::Registry::global().info(name);
    const double isotropicEstimate = solvers::estimateSolveBytes<N>(info, g);
    const auto flat = solveWith<N>(name, speed, &constant, {centre});
    const double flatEstimate = solvers::estimateSolveBytes<N>(info, g, solvers::MetricBytes::Scheme, 8, 1.0);
    const auto turned = solveWith<N>(name, speed, &turning, {centre});
    const double turnedEstimate = solvers::estimateSolveBytes<N>(info, g, solvers::MetricBytes::Scheme);
    // An upper bound on what each solve used...
    CHECK(solveBytes<N>(flat) <= flatEstimate);
    CHECK(solveBytes<N>(turned) <= turnedEstimate);
    // ...that a constant metric keeps near the isotropic one: its scheme is an
    // id a cell and one stencil (the worst case counts a stencil and a list of
    // dependents a cell, hundreds of bytes).
    CHECK(flatEstimate - isotropicEstimate <= 8.0 * static_cast<double>(g.cellCount()));
    CHECK(flatEstimate <= 1.5 * isotropicEstimate);
    CHECK(turnedEstimate > flatEstimate);
  }
}

}  // namespace

TEST_CASE("the memory estimate bounds a Riemannian solve's scratch, a constant metric's near the isotropic one", "[metric]") {
  checkEstimates<2>(64);
  checkEstimates<3>(20);
  checkEstimates<4>(9);
}

namespace {

// Dense and tiled fields of a metric that is I but for a band of long
// stencils along the border layers and across the seam of periodic axis 0:
// each cell's own stencil decides where an index step may stand for a shift.
template <int N>
void checkMixedStencilsAtBorders(std::int64_t n) {
  engine::Periodicity<N> periodic{};
  periodic[0] = true;
  std::array<double, N> h{};
  h.fill(1.0);
  const engine::GridGeometry<N> g(test::cube<N>(n), h, engine::WorldPoint<N>::Zero(), periodic);
  std::array<double, N> u{};
  u.fill(0.3);
  u[0] = 1.0;
  const auto long_ = engine::alongDirection<N>(u, 20.0);
  MetricGrid<N> dense(g, engine::SymMatrix<N>::scaledIdentity(1.0));
  engine::TiledGrid<engine::SymMatrix<N>, N> tiled(g, engine::SymMatrix<N>::scaledIdentity(1.0));
  test::forEachCell<N>(g, [&](Index i, const engine::Coord<N>& c) {
    const bool seam = c[0] < 3 || c[0] >= n - 3;
    const bool border = c[N - 1] < 4;
    if (seam || border) {
      dense[i] = long_;
      tiled.set(c, long_);
    }
  });
  const Grid<N> ones(g, 1.0);
  const engine::TiledGrid<double, N> tiledOnes(g, 1.0);
  for (const std::string& solver : riemannianSolvers(N)) {
    INFO(solver << " in " << N << "-D");
    const auto d = solveWith<N>(solver, ones, &dense, {test::cube<N>(n / 2)});
    const auto t = solveWith<N>(solver, tiledOnes, &tiled, {test::cube<N>(n / 2)});
    REQUIRE(d.report.status == solvers::SolveStatus::Converged);
    CHECK(d.report.unreachableCells == 0);
    std::int64_t differ = 0;
    test::forEachCell<N>(g, [&](Index i, const engine::Coord<N>& c) { differ += d.arrival[i] == t.arrival.get(c) ? 0 : 1; });
    CHECK(differ == 0);
  }
}

}  // namespace

TEST_CASE("long stencils at the borders and across a periodic seam, I elsewhere: dense and tiled give the same bits",
          "[metric]") {
  checkMixedStencilsAtBorders<2>(48);
  checkMixedStencilsAtBorders<3>(20);
}
