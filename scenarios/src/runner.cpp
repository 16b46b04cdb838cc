#include "eikon/scenarios/runner.hpp"

#include "eikon/engine/field_error.hpp"
#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/median.hpp"
#include "eikon/engine/with_dims.hpp"
#include "eikon/error.hpp"
#include "eikon/scenarios/metric_error.hpp"
#include "eikon/scenarios/report_json.hpp"
#include "eikon/scenarios/scenario.hpp"
#include "eikon/solvers/problem_features.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <thread>

#ifndef EIKON_GIT_REVISION
#define EIKON_GIT_REVISION "unknown"
#endif

namespace eikon::scenarios {

namespace {

using engine::median;

nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The error of a solve against the scenario's reference: the exact distance
// for uniform speed (the metric distance for a constant metric), otherwise
// fmm's field. A reachable cell left at +inf makes the error infinite.
template <int N>
engine::FieldError errorOf(const engine::DenseGrid<double, N>& arrival, const ScenarioInstance<N>& instance,
                           const std::optional<engine::DenseGrid<double, N>>& reference) {
  engine::FieldError e;
  if (reference) {
    e = engine::fieldError(arrival, [&](engine::Index i, const engine::Coord<N>&) { return (*reference)[i]; });
  } else {
    std::vector<engine::DistanceSource<N>> sources;
    for (const auto& c : instance.sources) sources.push_back({c, 0.0});
    const std::span<const engine::DistanceSource<N>> at(sources);
    e = instance.uniformMetric ? exactMetricError(arrival, at, *instance.uniformMetric, *instance.uniformSpeed)
                               : engine::exactDistanceError(arrival, at, *instance.uniformSpeed);
  }
  if (e.missed > 0) e.maxErr = e.meanErr = std::numeric_limits<double>::infinity();
  return e;
}

// The largest finite value of the reference: fmm's field, or the exact
// metric distance where the scenario has one.
template <int N>
double largestReference(const ScenarioInstance<N>& instance, const std::optional<engine::DenseGrid<double, N>>& fmm) {
  std::optional<ExactMetricDistance<N>> exact;
  std::vector<engine::DistanceSource<N>> sources;
  for (const auto& c : instance.sources) sources.push_back({c, 0.0});
  if (!fmm) {
    exact.emplace(instance.speed.geometry(), std::span<const engine::DistanceSource<N>>(sources),
                  *instance.uniformMetric, *instance.uniformSpeed);
  }
  const auto& layout = instance.speed.layout();
  double largest = 0.0;
  layout.forEachIndex([&](engine::Index i) {
    const double t = exact ? (*exact)(layout.cellOf(i)) : (*fmm)[i];
    if (std::isfinite(t)) largest = std::max(largest, t);
  });
  return largest;
}

// Whether solver @p name solves a metric problem in @p dims dimensions.
bool solvesMetricIn(const std::string& name, int dims) {
  return solvers::Registry::global().contains(name) &&
         solvers::solvesMetricIn(solvers::Registry::global().info(name).traits, dims);
}

// The solvers of the run that solve @p scenario: those that solve a metric
// problem in the run's dimension for a Riemannian scenario, all of them otherwise.
std::vector<std::string> solversFor(const BenchConfig& config, const std::string& scenario) {
  if (!scenarioInfo(scenario).riemannian) return config.solvers;
  std::vector<std::string> out;
  for (const auto& name : config.solvers) {
    if (solvesMetricIn(name, config.dims)) out.push_back(name);
  }
  return out;
}

// The reps of one solver at one thread count: the last report and every rep's time.
struct TimedSolve {
  solvers::SolveReport report;
  std::vector<double> seconds;
};

template <class GridT>
TimedSolve timeSolve(const solvers::Problem<GridT>& problem, const std::string& name, const BenchConfig& config,
                     int threads, GridT& arrival) {
  auto solver = solvers::Registry::global().create<GridT>(name, config.params);
  solvers::SolveOptions options;
  options.threads = threads;
  TimedSolve out;
  for (int r = 0; r < config.reps; ++r) {
    out.report = solver->solve(problem, arrival, options);
    out.seconds.push_back(out.report.seconds);
  }
  return out;
}

template <int N>
void runDims(const BenchConfig& config, const MachineInfo& machine, const std::function<void(const nlohmann::json&)>& row,
             const std::function<void(std::string_view)>& progress) {
  using Grid = engine::DenseGrid<double, N>;
  std::size_t total = 0;
  for (const auto& scenario : config.scenarios) {
    total += config.sizes.size() * solversFor(config, scenario).size() * config.threads.size();
  }
  std::size_t done = 0;
  for (const auto& scenario : config.scenarios) {
    const std::vector<std::string> names = solversFor(config, scenario);
    for (const std::int64_t size : config.sizes) {
      const ScenarioInstance<N> instance = makeScenario<N>(scenario, size);
      solvers::Problem<Grid> problem(instance.speed);
      if (instance.metric) problem.setMetric(*instance.metric);
      for (const auto& c : instance.sources) problem.addSource(c);
      const auto& geometry = instance.speed.geometry();
      // The reference: the exact solution, or fmm's field (computed once).
      std::optional<Grid> reference;
      if (!instance.uniformSpeed) reference.emplace(solvers::solve(problem, "fmm").arrival);
      // A Riemannian row's scale: the largest reference value (errors relative to it).
      std::optional<double> referenceMax;
      if (instance.metric) referenceMax = largestReference<N>(instance, reference);
      Grid arrival(instance.speed.layout());
      // Float fields: the same problem on float grids (the speed rounded),
      // solved into floatArrival and compared in double like the others.
#if EIKON_FLOAT_FIELDS
      using FloatGrid = engine::DenseGrid<float, N>;
#else
      using FloatGrid = Grid;  // not reached: expandConfig refuses "float" in such a build
#endif
      const bool single = config.precision == "float";
      std::optional<FloatGrid> floatSpeed, floatArrival;
      std::optional<solvers::Problem<FloatGrid>> floatProblem;
      if (single) {
        floatSpeed.emplace(engine::convertGrid<FloatGrid>(instance.speed));
        floatArrival.emplace(instance.speed.layout());
        floatProblem.emplace(*floatSpeed);
        if (instance.metric) floatProblem->setMetric(*instance.metric);
        for (const auto& c : instance.sources) floatProblem->addSource(c);
      }
      // What `auto` decides from (benchmarks/derive_auto_rules.py reads it from the rows).
      const solvers::ProblemFeatures features =
          solvers::describeProblem(problem, solvers::validateProblem(problem, arrival));
      nlohmann::json paramsJson = nlohmann::json::object();
      for (const auto& [k, v] : config.params.values()) paramsJson[k] = v;
      for (const auto& name : names) {
        for (const int threads : config.threads) {
          TimedSolve timed;
          if (single) {
            timed = timeSolve(*floatProblem, name, config, threads, *floatArrival);
            engine::copyValues(*floatArrival, arrival);
          } else {
            timed = timeSolve(problem, name, config, threads, arrival);
          }
          const solvers::SolveReport& report = timed.report;
          const std::vector<double>& seconds = timed.seconds;
          const engine::FieldError err = errorOf<N>(arrival, instance, reference);
          nlohmann::json j = toJson(report);
          j.update({{"scenario", scenario},
                    {"solver", name},
                    {"dims", N},
                    {"grid", std::vector<std::int64_t>(geometry.shape().begin(), geometry.shape().end())},
                    {"size", size},
                    {"cells", geometry.cellCount()},
                    {"threads_requested", threads},
                    {"reps", config.reps},
                    {"seconds", median(seconds)},
                    {"seconds_min", *std::min_element(seconds.begin(), seconds.end())},
                    {"seconds_max", *std::max_element(seconds.begin(), seconds.end())},
                    {"max_err", finiteOrNull(err.maxErr)},
                    {"mean_err", finiteOrNull(err.meanErr)},
                    {"reference", reference ? "fmm" : "exact"},
                    {"precision", config.precision},
                    {"params", paramsJson},
                    {"cpu", machine.cpu},
                    {"cores", machine.cores},
                    {"compiler", machine.compiler},
                    {"revision", machine.revision}});
          j["features"] = {{"roughness", features.roughness}, {"contrast", features.contrast},
                           {"passable", features.passable}, {"sources", features.sources}};
          if (referenceMax) j["reference_max"] = *referenceMax;
          if (instance.ratio) j["ratio"] = *instance.ratio;
          if (instance.angleDeg) j["angle_deg"] = *instance.angleDeg;
          row(j);
          ++done;
          char line[256];
          std::snprintf(line, sizeof line, "[%zu/%zu] %s %dD %lld %s t=%d: %.4f s (median of %d), max_err %.3g",
                        done, total, scenario.c_str(), N, static_cast<long long>(size), name.c_str(), threads,
                        median(seconds), config.reps, err.maxErr);
          progress(line);
        }
      }
    }
  }
}

}  // namespace

MachineInfo machineInfo() {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
      break;
    }
  }
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
#if defined(__clang__)
  m.compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  m.compiler = std::string("g++ ") + __VERSION__;
#else
  m.compiler = "unknown";
#endif
  m.revision = EIKON_GIT_REVISION;
  return m;
}

BenchConfig expandConfig(BenchConfig config) {
  auto expand = [](std::vector<std::string>& names, const std::vector<std::string>& all) {
    std::vector<std::string> out;
    for (const auto& n : names) {
      if (n == "all") {
        out.insert(out.end(), all.begin(), all.end());
      } else {
        out.push_back(n);
      }
    }
    names = out;
  };
  expand(config.solvers, solvers::Registry::global().names());
  // "all" has the Riemannian scenarios when a solver of the run solves them.
  const bool anyRiemannian = std::any_of(config.solvers.begin(), config.solvers.end(),
                                         [&](const std::string& name) { return solvesMetricIn(name, config.dims); });
  std::vector<std::string> allScenarios;
  for (const auto& s : scenarioCatalogue()) {
    if (std::find(s.dims.begin(), s.dims.end(), config.dims) != s.dims.end() && (anyRiemannian || !s.riemannian)) {
      allScenarios.push_back(s.name);
    }
  }
  expand(config.scenarios, allScenarios);
  if (config.dims < 2 || config.dims > 4) throw InvalidArgument("--dims must be 2, 3 or 4");
  if (config.scenarios.empty()) throw InvalidArgument("no scenario given");
  if (config.solvers.empty()) throw InvalidArgument("no solver given");
  if (config.sizes.empty()) throw InvalidArgument("no size given");
  if (config.threads.empty()) throw InvalidArgument("no thread count given");
  if (config.reps < 1) throw InvalidArgument("--reps must be at least 1");
  if (config.precision != "double" && config.precision != "float") {
    throw InvalidArgument("--precision must be double or float, got '" + config.precision + "'");
  }
#if !EIKON_FLOAT_FIELDS
  if (config.precision == "float") {
    throw InvalidArgument("--precision float: this build has no float fields (configured with EIKON_FLOAT_FIELDS=OFF)");
  }
#endif
  for (const auto& s : config.scenarios) {
    const ScenarioInfo& info = scenarioInfo(s);
    if (std::find(info.dims.begin(), info.dims.end(), config.dims) == info.dims.end()) {
      throw InvalidArgument("scenario '" + s + "' is not defined in " + std::to_string(config.dims) + "-D");
    }
  }
  // Unknown names, undeclared parameters and values out of range throw here,
  // before any solve: constructing a solver checks its parameters.
  for (const auto& s : config.solvers) solvers::Registry::global().create<engine::DenseGrid2d>(s, config.params);
  for (const auto& s : config.scenarios) {
    if (solversFor(config, s).empty()) {
      throw InvalidArgument("scenario '" + s + "' has a Riemannian metric, which none of the solvers given solves in " +
                            std::to_string(config.dims) + "-D; solvers that do: " + solvers::riemannianSolverNames(config.dims));
    }
  }
  for (const auto n : config.sizes) {
    if (n < 16) throw InvalidArgument("--sizes start at 16 cells a side, not " + std::to_string(n));
  }
  for (const int t : config.threads) {
    if (t < 1) throw InvalidArgument("--threads entries must be at least 1, not " + std::to_string(t));
  }
  return config;
}

void runBenchmarks(const BenchConfig& input, const std::function<void(const nlohmann::json&)>& row,
                   const std::function<void(std::string_view)>& progress) {
  const BenchConfig config = expandConfig(input);
  const MachineInfo machine = machineInfo();
  engine::withDims(config.dims, "--dims " + std::to_string(config.dims),
                   [&]<int N>() { runDims<N>(config, machine, row, progress); });
}

}  // namespace eikon::scenarios
