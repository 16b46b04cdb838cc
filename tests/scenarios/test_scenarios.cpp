#include "eikon/scenarios/report_json.hpp"
#include "eikon/scenarios/runner.hpp"
#include "eikon/scenarios/scenario.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/speed_fields.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/solve.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

template <int N>
void checkScenario(const std::string& name, std::int64_t size) {
  // The spiral turns within a stencil's length near the centre: cells beyond
  // the source's circle are reached once it is 3 or so stencil lengths out
  // (about 5 cells each at ratio 10): from 64 cells a side in 2-D, 32 in 3-D.
  // 4-D: 32^4 would make a slow unit test; at 16^4 the solve need only run.
  if (name == "aniso-spiral" && N == 3) size = std::max<std::int64_t>(size, 32);
  const auto s = scenarios::makeScenario<N>(name, size);
  REQUIRE_FALSE(s.sources.empty());
  solvers::Problem<engine::DenseGrid<double, N>> p(s.speed);
  if (s.metric) p.setMetric(*s.metric);
  for (const auto& c : s.sources) p.addSource(c);  // inside the grid
  const auto solution = solvers::solve(p, "fmm");  // sources on free cells, or this throws
  // Every scenario is connected: each free cell is reached.
  if (name == "aniso-spiral" && N == 4) {
    CHECK(solution.report.acceptedCells > 1);
  } else {
    CHECK(solution.report.status == solvers::SolveStatus::Converged);
  }
}

}  // namespace

TEST_CASE("Every scenario builds a connected problem in each of its dimensions", "[scenarios]") {
  for (const auto& info : scenarios::scenarioCatalogue()) {
    for (int dims : info.dims) {
      DYNAMIC_SECTION(info.name << " in " << dims << "-D") {
        if (dims == 2) checkScenario<2>(info.name, 64);
        if (dims == 3) checkScenario<3>(info.name, 24);
        if (dims == 4) checkScenario<4>(info.name, 16);
      }
    }
  }
  checkScenario<2>("barriers:0", 64);
  checkScenario<2>("barriers:9", 64);
}

TEST_CASE("Scenario names, dimensions and sizes are checked", "[scenarios][errors]") {
  CHECK_THROWS_WITH(scenarios::makeScenario<2>("nope", 64), Contains("unknown scenario 'nope'; known scenarios: empty"));
  CHECK_THROWS_WITH(scenarios::makeScenario<3>("maze", 64), Contains("'maze' is not defined in 3-D"));
  CHECK_THROWS_WITH(scenarios::makeScenario<2>("empty", 8), Contains("start at 16 cells"));
  CHECK_THROWS_WITH(scenarios::makeScenario<2>("barriers:12", 64), Contains("0 to 9"));
  CHECK_THROWS_WITH(scenarios::makeScenario<2>("empty:3", 64), Contains("scenario 'empty:3': 'empty' takes no argument"));
  CHECK_THROWS_WITH(scenarios::scenarioInfo("aniso-const:0.5"),
                    Contains("scenario 'aniso-const:0.5' ratio is 0.5; it must lie in [1, 10000]"));
  CHECK_THROWS_WITH(scenarios::scenarioInfo("aniso-const:10:inf"), Contains("the angle must be finite"));
  CHECK_THROWS_WITH(scenarios::scenarioInfo("aniso-const:10:30:1"), Contains("aniso-const[:RATIO[:ANGLE_DEG]]"));
  CHECK_THROWS_WITH(scenarios::scenarioInfo("aniso-spiral:x"), Contains("the ratio 'x' is not a number"));
  CHECK_THROWS_WITH(scenarios::scenarioInfo("aniso-spiral:10:30"), Contains("aniso-spiral[:RATIO]"));
}

TEST_CASE("The Riemannian scenarios: a constant metric of the given ratio and angle, the spiral", "[scenarios]") {
  const auto c = scenarios::makeScenario<2>("aniso-const:20:45", 32);
  REQUIRE(c.metric);
  REQUIRE(c.uniformMetric);
  CHECK(*c.uniformMetric == engine::alongDirection<2>(engine::planeDirection<2>(45.0), 20.0));
  CHECK(c.metric->at({3, 30}) == *c.uniformMetric);
  CHECK(c.ratio == 20.0);
  CHECK(c.angleDeg == 45.0);
  CHECK(*scenarios::makeScenario<3>("aniso-const", 16).uniformMetric ==
        engine::alongDirection<3>(engine::planeDirection<3>(30.0), 10.0));
  const auto s = scenarios::makeScenario<2>("aniso-spiral", 32);
  REQUIRE(s.metric);
  CHECK_FALSE(s.uniformMetric);
  CHECK_FALSE(s.uniformSpeed);  // fmm's field is the reference
  CHECK(s.metric->at({5, 9}) == engine::spiralMetric<2>(s.speed.geometry(), 10.0).at({5, 9}));
}

TEST_CASE("The runner gives a Riemannian scenario to the solvers that solve it only", "[scenarios]") {
  scenarios::BenchConfig config;
  config.scenarios = {"aniso-const", "aniso-spiral:5"};
  config.dims = 2;
  config.sizes = {32};
  config.solvers = {"all"};
  config.threads = {1};
  config.reps = 1;
  std::vector<nlohmann::json> rows;
  std::vector<std::string> progress;
  scenarios::runBenchmarks(config, [&](const nlohmann::json& r) { rows.push_back(r); },
                           [&](std::string_view line) { progress.emplace_back(line); });
  std::multiset<std::string> solvers;
  for (const auto& r : rows) solvers.insert(r["solver"].get<std::string>());
  CHECK(solvers == std::multiset<std::string>{"auto", "auto", "fim", "fim", "fmm", "fmm", "fmm-binary", "fmm-binary",
                                               "fsm", "fsm", "lsm", "lsm"});
  CHECK(progress.size() == rows.size());
  CHECK(progress.back().rfind("[12/12]", 0) == 0);
  for (const auto& r : rows) {
    INFO(r.dump());
    CHECK(r["ratio"].get<double>() == (r["scenario"] == "aniso-const" ? 10.0 : 5.0));
    const double scale = r["reference_max"].get<double>();
    CHECK(scale > 10.0);
    if (r["scenario"] == "aniso-const") {
      CHECK(r["reference"] == "exact");
      CHECK(r["angle_deg"].get<double>() == 30.0);
      // First order: within 6 % of the largest distance on 32^2.
      CHECK(r["max_err"].get<double>() < 0.06 * scale);
      CHECK(r["max_err"].get<double>() > 0.0);
    } else {
      CHECK(r["reference"] == "fmm");
      CHECK_FALSE(r.contains("angle_deg"));
      if (r["solver"] == "fsm" || r["solver"] == "lsm") {
        // The sweepers' scheme (Hopf-Lax on eight neighbours) against fmm's: two first-order schemes.
        CHECK(r["max_err"].get<double>() <= 0.1 * scale);
      } else {
        CHECK(r["max_err"].get<double>() <= 1e-9 * scale);  // fmm's scheme
      }
    }
  }
  // "all" scenarios have the Riemannian ones only when a solver of the run solves them.
  config.scenarios = {"all"};
  config.solvers = {"ufmm"};
  auto expanded = scenarios::expandConfig(config);
  CHECK(std::find(expanded.scenarios.begin(), expanded.scenarios.end(), "aniso-const") == expanded.scenarios.end());
  config.solvers = {"ufmm", "fim"};
  expanded = scenarios::expandConfig(config);
  CHECK(std::find(expanded.scenarios.begin(), expanded.scenarios.end(), "aniso-spiral") != expanded.scenarios.end());
  // lsm solves a metric in 2-D only: "all" has the Riemannian scenarios in 2-D, not in 3-D.
  config.solvers = {"lsm"};
  config.dims = 2;
  expanded = scenarios::expandConfig(config);
  CHECK(std::find(expanded.scenarios.begin(), expanded.scenarios.end(), "aniso-const") != expanded.scenarios.end());
  config.scenarios = {"all"};
  config.dims = 3;
  expanded = scenarios::expandConfig(config);
  CHECK(std::find(expanded.scenarios.begin(), expanded.scenarios.end(), "aniso-const") == expanded.scenarios.end());
  // Named, a Riemannian scenario needs one.
  config.scenarios = {"aniso-const"};
  config.solvers = {"lsm", "ufmm"};
  CHECK_THROWS_WITH(scenarios::expandConfig(config),
                    Contains("scenario 'aniso-const' has a Riemannian metric, which none of the solvers given solves in "
                             "3-D; solvers that do: fmm, fmm-binary, fim"));
  config.dims = 2;
}

TEST_CASE("The maze is perfect: one free region, walls in between", "[scenarios]") {
  engine::DenseGrid2d speed(engine::GridGeometry<2>({64, 64}));
  engine::fillMaze(speed, 2, 7);
  std::int64_t free = 0;
  for (double v : speed.values()) free += v > 0;
  // 16x16 rooms of 2x2 cells joined by 255 passages of 2x2 cells (a spanning tree).
  CHECK(free == 16 * 16 * 4 + 255 * 4);
  solvers::Problem<engine::DenseGrid2d> p(speed);
  p.addSource({1, 1});
  CHECK(solvers::solve(p, "fmm").report.status == solvers::SolveStatus::Converged);
}

TEST_CASE("The benchmark runner writes one row per combination with every field", "[scenarios]") {
  scenarios::BenchConfig config;
  config.scenarios = {"checker"};
  config.dims = 2;
  config.sizes = {32, 48};
  config.solvers = {"fmm", "ufmm", "fsm"};
  config.threads = {1, 2};
  config.reps = 1;
  std::vector<nlohmann::json> rows;
  std::vector<std::string> progress;
  scenarios::runBenchmarks(config, [&](const nlohmann::json& r) { rows.push_back(r); },
                            [&](std::string_view line) { progress.emplace_back(line); });
  REQUIRE(rows.size() == 12);
  CHECK(progress.size() == 12);
  std::set<std::string> combos;
  for (const auto& r : rows) {
    for (const char* key : {"scenario", "solver", "dims", "grid", "cells", "threads", "seconds", "seconds_min",
                            "seconds_max", "iterations", "max_err", "mean_err", "peak_bytes", "cpu", "cores", "compiler",
                            "revision", "reference"}) {
      INFO(key);
      CHECK(r.contains(key));
    }
    CHECK_FALSE(r.contains("sweeps"));  // one name for the report's field: iterations, as in `eikon solve --json`
    CHECK(r["reference"] == "fmm");
    CHECK(r["seconds_min"].get<double>() <= r["seconds"].get<double>());
    // fmm against itself is exact; the exact sweeper agrees to its tolerance.
    if (r["solver"] == "fmm") CHECK(r["max_err"].get<double>() == 0.0);
    if (r["solver"] == "fsm") CHECK(r["max_err"].get<double>() < 1e-9);
    combos.insert(r["solver"].get<std::string>() + std::to_string(r["size"].get<int>()) +
                  std::to_string(r["threads_requested"].get<int>()));
  }
  CHECK(combos.size() == 12);
}

TEST_CASE("The runner checks its configuration before solving", "[scenarios][errors]") {
  scenarios::BenchConfig config;
  config.scenarios = {"empty"};
  config.sizes = {32};
  config.solvers = {"fmm", "nope"};
  CHECK_THROWS_WITH(scenarios::expandConfig(config), Contains("unknown solver 'nope'"));
  config.solvers = {"all"};
  CHECK(scenarios::expandConfig(config).solvers.size() == solvers::Registry::global().names().size());
  config.threads = {0};
  CHECK_THROWS_WITH(scenarios::expandConfig(config), Contains("at least 1"));
  config.threads = {1};
  config.sizes = {4};
  CHECK_THROWS_WITH(scenarios::expandConfig(config), Contains("start at 16"));
  config.sizes = {32};
  config.scenarios = {"all"};
  config.dims = 3;
  const auto expanded = scenarios::expandConfig(config);
  CHECK(std::find(expanded.scenarios.begin(), expanded.scenarios.end(), "maze") == expanded.scenarios.end());
}

TEST_CASE("eikon solvers --json lists the problems each solver solves", "[scenarios][json]") {
  for (const auto& info : solvers::Registry::global().list()) {
    const nlohmann::json j = scenarios::toJson(info);
    INFO(info.name);
    const auto expected = info.traits.riemannian ? nlohmann::json::array({"isotropic", "riemannian"})
                                                 : nlohmann::json::array({"isotropic"});
    CHECK(j["metric"] == expected);
  }
  CHECK(scenarios::toJson(solvers::Registry::global().info("fim"))["metric"].size() == 2);
  CHECK(scenarios::toJson(solvers::Registry::global().info("ufmm"))["metric"].size() == 1);
  CHECK_FALSE(scenarios::toJson(solvers::Registry::global().info("ufmm")).contains("metric_scheme"));
  // lsm solves a metric in 2-D, on its own scheme.
  const nlohmann::json lsm = scenarios::toJson(solvers::Registry::global().info("lsm"));
  CHECK(lsm["metric"].size() == 2);
  CHECK(lsm["riemannian_dims"] == 2);
  CHECK(lsm["metric_scheme"] == "hopf-lax-ring");
  CHECK(scenarios::toJson(solvers::Registry::global().info("fmm"))["metric_scheme"] == "adaptive-stencils");
  CHECK(scenarios::toJson(solvers::Registry::global().info("fmm"))["riemannian_dims"] == 4);
}

TEST_CASE("toJson writes every field of a SolveReport under one name", "[scenarios][json]") {
  solvers::SolveReport r;
  r.status = solvers::SolveStatus::StoppedEarly;
  r.stopReason = solvers::StopReason::TargetReached;
  r.acceptedCells = 12;
  r.unreachableCells = 3;
  r.iterations = 40;
  r.updates = 99;
  r.seconds = 0.25;
  r.peakBytes = 4096;
  r.threads = 2;
  r.solver = "lsm";
  r.choice = "smooth speed";
  const nlohmann::json j = scenarios::toJson(r);
  CHECK(j.size() == 11);
  CHECK(j["solved_by"] == "lsm");
  CHECK(j["choice"] == "smooth speed");
  CHECK(j["status"] == "stopped_early");
  CHECK(j["stop_reason"] == "target_reached");
  CHECK(j["accepted"] == 12);
  CHECK(j["unreachable"] == 3);
  CHECK(j["iterations"] == 40);
  CHECK(j["updates"] == 99);
  CHECK(j["seconds"] == 0.25);
  CHECK(j["peak_bytes"] == 4096);
  CHECK(j["threads"] == 2);
}

TEST_CASE("The runner gives the configured parameters to every solver and the row", "[scenarios]") {
  scenarios::BenchConfig config;
  config.scenarios = {"empty"};
  config.dims = 3;
  config.sizes = {16};
  config.solvers = {"lsm"};
  config.reps = 2;
  config.params.set("block", "4");
  std::vector<nlohmann::json> rows;
  scenarios::runBenchmarks(config, [&](const nlohmann::json& r) { rows.push_back(r); }, [](std::string_view) {});
  REQUIRE(rows.size() == 1);
  CHECK(rows[0]["params"] == nlohmann::json{{"block", "4"}});
  CHECK(rows[0]["reference"] == "exact");
  CHECK(rows[0]["max_err"].get<double>() < 2.0);  // first order on 16^3 from the centre
  config.params.set("nope", "1");
  CHECK_THROWS_WITH(scenarios::expandConfig(config), Contains("has no parameter 'nope'"));
}
