// The `auto` solver: what it reads from a problem, what it chooses, and that
// its solve is the chosen solver's, bit for bit.
#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/speed_fields.hpp"
#include "eikon/solvers/auto_choice.hpp"
#include "eikon/solvers/problem_features.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

template <int N>
using Grid = engine::DenseGrid<double, N>;

template <int N>
bool sameBits(const Grid<N>& a, const Grid<N>& b) {
  return a.values().size() == b.values().size() &&
         std::memcmp(a.values().data(), b.values().data(), a.values().size() * sizeof(double)) == 0;
}

template <int N>
double roughnessOf(const Grid<N>& speed) {
  return solvers::speedRoughness(speed);
}

// Every combination of what a request can ask, on two grid sizes, smooth and rough.
std::vector<solvers::ProblemFeatures> featureCombinations() {
  std::vector<solvers::ProblemFeatures> out;
  for (int dims = 2; dims <= 4; ++dims) {
    for (const std::int64_t cells : {std::int64_t{4096}, std::int64_t{1} << 22}) {
      for (const double roughness : {0.0, 0.05, 0.9}) {
        for (int flags = 0; flags < 16; ++flags) {
          {
            solvers::ProblemFeatures f;
            f.dims = dims;
            f.cells = cells;
            f.passable = cells;
            f.roughness = roughness;
            f.contrast = roughness > 0 ? 10.0 : 1.0;
            f.sources = 1;
            f.metric = (flags & 1) != 0;
            f.stop = (flags & 2) != 0;
            f.periodic = (flags & 4) != 0;
            f.untidyFits = (flags & 8) == 0;
            out.push_back(f);
          }
        }
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("speedRoughness: 0 for smooth speeds, the share of tile edges for tiles, near 1 for noise", "[solvers][auto]") {
  const engine::GridGeometry<2> g({512, 512});
  Grid<2> speed(g, 1.0);
  CHECK(roughnessOf<2>(speed) == 0.0);
  engine::fillSine<2>(speed);
  CHECK(roughnessOf<2>(speed) == 0.0);
  // Tiles 32 cells wide: one pair in 32 along each axis crosses an edge.
  engine::fillChecker<2>(speed, 32, 1.0, 10.0);
  CHECK(roughnessOf<2>(speed) == Approx(1.0 / 32).epsilon(0.15));
  engine::fillRandom<2>(speed, 1.0, 10.0, 1);
  CHECK(roughnessOf<2>(speed) > 0.8);
  // Obstacles are not speeds: a wall between free cells adds no rough pair.
  Grid<2> walls(g, 1.0);
  engine::addWalls<2>(walls, 5);
  CHECK(roughnessOf<2>(walls) == 0.0);
  // 3-D and 4-D tiles, and a grid smaller than the sample.
  Grid<3> cube(engine::GridGeometry<3>(test::cube<3>(64)));
  engine::fillChecker<3>(cube, 8, 1.0, 100.0);
  CHECK(roughnessOf<3>(cube) == Approx(1.0 / 8).epsilon(0.15));
  Grid<4> tiny(engine::GridGeometry<4>(test::cube<4>(8)));
  engine::fillChecker<4>(tiny, 2, 1.0, 100.0);
  CHECK(roughnessOf<4>(tiny) == Approx(0.5).epsilon(0.15));
}

TEST_CASE("auto never chooses a solver that cannot honour the request", "[solvers][auto]") {
  const auto& registry = solvers::Registry::global();
  for (const auto& f : featureCombinations()) {
    for (const bool exact : {false, true}) {
      const solvers::SolverChoice choice = solvers::chooseSolver(f, exact);
      INFO("dims " << f.dims << " cells " << f.cells << " roughness " << f.roughness << " metric " << f.metric
                   << " stop " << f.stop << " periodic " << f.periodic << " exact "
                   << exact << " -> " << choice.solver);
      REQUIRE(registry.contains(choice.solver));
      CHECK(choice.solver != "auto");
      CHECK_FALSE(choice.reason.empty());
      const auto traits = registry.info(choice.solver).traits;
      if (f.stop) CHECK(traits.earlyStop);
      if (f.metric) CHECK(traits.riemannian);
      if (f.periodic) CHECK(traits.periodic);
      if (exact) CHECK(traits.exact);
      if (!f.untidyFits) CHECK((choice.solver != "ufmm" && choice.solver != "pufmm"));
      // Deterministic.
      CHECK(solvers::chooseSolver(f, exact).solver == choice.solver);
    }
  }
}

TEST_CASE("auto's solve is the chosen solver's, bit for bit, and the report says which and why", "[solvers][auto]") {
  const engine::GridGeometry<2> g({300, 200});
  Grid<2> smooth(g);
  engine::fillSine<2>(smooth);
  Grid<2> rough(g);
  engine::fillRandom<2>(rough, 1.0, 10.0, 3);
  const engine::DenseGrid<engine::SymMatrix<2>, 2> metric(g, engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0));
  struct Case {
    const char* name;
    const Grid<2>* speed;
    bool withMetric;
    bool withTarget;
    const char* exact;
  };
  const std::vector<Case> cases{{"smooth", &smooth, false, false, "0"},  {"rough", &rough, false, false, "0"},
                                {"rough exact", &rough, false, false, "1"}, {"target", &smooth, false, true, "0"},
                                {"target exact", &rough, false, true, "1"}, {"metric", &smooth, true, false, "0"}};
  for (const auto& c : cases) {
    for (const int threads : {1, 2}) {
      INFO(c.name << ", " << threads << " thread(s)");
      solvers::Problem<Grid<2>> problem(*c.speed);
      problem.addSource({40, 50}).addSource({250, 150}, 3.0);
      if (c.withMetric) problem.setMetric(metric);
      if (c.withTarget) problem.stopWhenAccepted({150, 100});
      solvers::ParamSet params;
      params.set("exact", c.exact);
      const auto chosen = solvers::solve(problem, "auto", params, {.threads = threads, .observer = nullptr});
      const std::string& name = chosen.report.solver;
      REQUIRE(name != "auto");
      CHECK_FALSE(chosen.report.choice.empty());
      const auto direct = solvers::solve(problem, name, {}, {.threads = threads, .observer = nullptr});
      CHECK(direct.report.solver == name);
      CHECK(direct.report.choice.empty());
      CHECK(sameBits<2>(chosen.arrival, direct.arrival));
      CHECK(chosen.report.status == direct.report.status);
      CHECK(chosen.report.threads == direct.report.threads);
      if (c.withMetric) CHECK(solvers::Registry::global().info(name).traits.riemannian);
      if (c.withTarget) CHECK(chosen.report.status == solvers::SolveStatus::StoppedEarly);
      if (std::string(c.exact) == "1") CHECK(solvers::Registry::global().info(name).traits.exact);
    }
  }
}

TEST_CASE("auto's choices on the benchmark's kinds of problem", "[solvers][auto]") {
  // The rules' intent, on problems whose best solver the benchmark table shows
  // by a wide margin (benchmarks/results/auto_rules.md).
  const engine::GridGeometry<2> g({512, 512});
  Grid<2> sine(g);
  engine::fillSine<2>(sine);
  Grid<2> noise(g);
  engine::fillRandom<2>(noise, 1.0, 10.0, 1);
  auto choose = [](const Grid<2>& speed, bool target, bool exact) {
    solvers::Problem<Grid<2>> p(speed);
    p.addSource({256, 256});
    if (target) p.stopWhenAccepted({10, 10});
    const auto stats = solvers::validateProblem(p, Grid<2>(speed.layout()));
    return solvers::chooseSolver(solvers::describeProblem(p, stats), exact).solver;
  };
  CHECK(choose(sine, false, false) == "lsm");
  CHECK(choose(noise, false, false) == "ufmm");
  CHECK(choose(noise, false, true) == "fmm");
  CHECK(choose(sine, true, false) == "ufmm");
  CHECK(choose(sine, true, true) == "fmm");
  // 4-D: a uniform speed from one source, fim on small grids and lsm on large
  // ones; with obstacles ufmm on small grids and fim on large ones; pufmm for the rest.
  auto features4 = [](const Grid<4>& speed, int sources) {
    solvers::Problem<Grid<4>> p(speed);
    p.addSource({8, 8, 8, 8});
    if (sources > 1) p.addSource({2, 3, 4, 5});
    const auto stats = solvers::validateProblem(p, Grid<4>(speed.layout()));
    return solvers::describeProblem(p, stats);
  };
  auto choose4 = [&](const Grid<4>& speed, int sources) {
    return solvers::chooseSolver(features4(speed, sources), false).solver;
  };
  // The same features on a grid of @p cells (the rules read the count only).
  auto chooseAt = [](solvers::ProblemFeatures f, std::int64_t cells) {
    f.passable += cells - f.cells;
    f.cells = cells;
    return solvers::chooseSolver(f, false).solver;
  };
  const solvers::AutoRules rules = solvers::measuredAutoRules();
  const engine::GridGeometry<4> g4(test::cube<4>(16));
  Grid<4> unit(g4, 1.0);
  CHECK(choose4(unit, 1) == "fim");
  CHECK(choose4(unit, 2) == "pufmm");
  Grid<4> sine4(g4);
  engine::fillSine<4>(sine4);
  CHECK(choose4(sine4, 1) == "pufmm");
  Grid<4> walls(g4, 1.0);
  walls.at({3, 3, 3, 3}) = 0.0;
  CHECK(choose4(walls, 1) == "ufmm");
  REQUIRE(g4.cellCount() < rules.fimObstaclesFrom);
  REQUIRE(g4.cellCount() < rules.fimUniformBelow);
  CHECK(chooseAt(features4(unit, 1), rules.fimUniformBelow - 1) == "fim");
  CHECK(chooseAt(features4(unit, 1), rules.fimUniformBelow) == "lsm");
  CHECK(chooseAt(features4(walls, 1), rules.fimObstaclesFrom - 1) == "ufmm");
  CHECK(chooseAt(features4(walls, 1), rules.fimObstaclesFrom) == "fim");
  CHECK(chooseAt(features4(unit, 2), rules.fimUniformBelow) == "pufmm");
  // A smooth speed that varies (a ramp, 1 % a cell) round obstacles stays with ufmm at any size.
  Grid<4> ramp(g4, 1.0);
  test::forEachCell<4>(g4, [&](engine::Index i, const engine::Coord<4>& c) { ramp[i] = 1.0 + 0.01 * static_cast<double>(c[0]); });
  ramp.at({3, 3, 3, 3}) = 0.0;
  const solvers::ProblemFeatures rampFeatures = features4(ramp, 1);
  REQUIRE(rampFeatures.roughness == 0.0);
  REQUIRE(rampFeatures.contrast > 1.0);
  CHECK(chooseAt(rampFeatures, rules.fimObstaclesFrom) == "ufmm");
}

TEST_CASE("auto solves what the untidy queue cannot number with fmm", "[solvers][auto]") {
  // A contrast of 1e20 over 81 cells: ufmm refuses it (untidy_buckets.hpp).
  Grid<2> speed(engine::GridGeometry<2>({9, 9}));
  engine::fillChecker<2>(speed, 1, 1e-10, 1e10);
  solvers::Problem<Grid<2>> problem(speed);
  problem.addSource({4, 4});
  CHECK_THROWS_WITH(solvers::solve(problem, "ufmm"), Contains("cannot number the buckets"));
  const auto chosen = solvers::solve(problem, "auto");
  CHECK(chosen.report.solver == "fmm");
  CHECK(chosen.report.status == solvers::SolveStatus::Converged);
  CHECK(sameBits<2>(chosen.arrival, solvers::solve(problem, "fmm").arrival));
}

TEST_CASE("auto's parameter is range-checked", "[solvers][auto][errors]") {
  solvers::ParamSet params;
  params.set("exact", "2");
  CHECK_THROWS_WITH(solvers::Registry::global().create<Grid<3>>("auto", params), Contains("exact") && Contains("2"));
  params.set("exact", "yes");
  CHECK_THROWS_AS(solvers::Registry::global().create<Grid<3>>("auto", params), InvalidArgument);
}

TEST_CASE("auto gives the same bits with 1 and 2 threads, also where it picks a parallel solver", "[solvers][auto]") {
  // Above AutoRules::parallelQueueCells: a rough speed goes to pufmm.
  const engine::GridGeometry<2> g({2048, 1100});
  REQUIRE(g.cellCount() >= solvers::measuredAutoRules().parallelQueueCells[0]);
  Grid<2> speed(g);
  engine::fillRandom<2>(speed, 1.0, 10.0, 5);
  solvers::Problem<Grid<2>> problem(speed);
  problem.addSource({1000, 500});
  const auto one = solvers::solve(problem, "auto", {}, {.threads = 1, .observer = nullptr});
  const auto two = solvers::solve(problem, "auto", {}, {.threads = 2, .observer = nullptr});
  CHECK(one.report.solver == two.report.solver);
  CHECK(two.report.threads == 2);
  CHECK(sameBits<2>(one.arrival, two.arrival));
}
