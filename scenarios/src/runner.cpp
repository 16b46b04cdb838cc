#include "eikon/scenarios/runner.hpp"

#include "eikon/scenarios/scenario.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <thread>

#ifndef EIKON_GIT_REVISION
#define EIKON_GIT_REVISION "unknown"
#endif

namespace eikon::scenarios {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

struct Errors {
  double maxErr = 0.0;
  double meanErr = 0.0;
};

template <class GridT, class ExactFnT>
Errors errorsAgainst(const GridT& t, ExactFnT&& exact) {
  Errors e;
  std::int64_t counted = 0;
  for (engine::Index i = 0; i < t.size(); ++i) {
    const double ref = exact(i);
    const double v = t[i];
    if (std::isinf(ref) && std::isinf(v)) continue;
    const double d = std::abs(v - ref);  // inf where only one of them reached the cell
    e.maxErr = std::max(e.maxErr, d);
    e.meanErr += d;
    ++counted;
  }
  if (counted > 0) e.meanErr /= static_cast<double>(counted);
  return e;
}

solvers::ParamSet paramsOf(const BenchConfig& config) {
  solvers::ParamSet params;
  for (const auto& text : config.params) {
    const solvers::ParamSet parsed = solvers::ParamSet::parse(text);
    for (const auto& [k, v] : parsed.values()) params.set(k, v);
  }
  return params;
}

template <int N>
void runDims(const BenchConfig& config, const MachineInfo& machine, const std::function<void(const nlohmann::json&)>& row,
             const std::function<void(std::string_view)>& progress) {
  using Grid = engine::DenseGrid<double, N>;
  const std::size_t total = config.scenarios.size() * config.sizes.size() * config.solvers.size() * config.threads.size();
  std::size_t done = 0;
  for (const auto& scenario : config.scenarios) {
    for (const std::int64_t size : config.sizes) {
      const ScenarioInstance<N> instance = makeScenario<N>(scenario, size);
      solvers::Problem<Grid> problem(instance.speed);
      for (const auto& c : instance.sources) problem.addSource(c);
      const auto& geometry = instance.speed.geometry();
      // The reference: the exact solution, or fmm's field (computed once).
      std::optional<Grid> reference;
      if (!instance.uniformSpeed) reference.emplace(solvers::solve(problem, "fmm").arrival);
      std::vector<engine::WorldPoint<N>> at;
      for (const auto& c : instance.sources) at.push_back(geometry.worldOf(c));
      const engine::DenseLayout<N> layout(geometry);
      auto exact = [&](engine::Index i) {
        if (reference) return (*reference)[i];
        const engine::WorldPoint<N> x = geometry.worldOf(layout.cellOf(i));
        double best = std::numeric_limits<double>::infinity();
        for (const auto& s : at) best = std::min(best, (x - s).norm() / *instance.uniformSpeed);
        return best;
      };
      Grid arrival(instance.speed.layout());
      const solvers::ParamSet params = paramsOf(config);
      nlohmann::json paramsJson = nlohmann::json::object();
      for (const auto& [k, v] : params.values()) paramsJson[k] = v;
      for (const auto& name : config.solvers) {
        auto solver = solvers::Registry::global().create<Grid>(name, params);
        for (const int threads : config.threads) {
          solvers::SolveOptions options;
          options.threads = threads;
          std::vector<double> seconds;
          solvers::SolveReport report;
          for (int r = 0; r < config.reps; ++r) {
            report = solver->solve(problem, arrival, options);
            seconds.push_back(report.seconds);
          }
          const Errors err = errorsAgainst(arrival, exact);
          nlohmann::json j = {{"scenario", scenario},
                              {"solver", name},
                              {"dims", N},
                              {"grid", std::vector<std::int64_t>(geometry.shape().begin(), geometry.shape().end())},
                              {"size", size},
                              {"cells", geometry.cellCount()},
                              {"threads", report.threads},
                              {"threads_requested", threads},
                              {"reps", config.reps},
                              {"seconds", median(seconds)},
                              {"seconds_min", *std::min_element(seconds.begin(), seconds.end())},
                              {"seconds_max", *std::max_element(seconds.begin(), seconds.end())},
                              {"status", solvers::toString(report.status)},
                              {"accepted", report.acceptedCells},
                              {"sweeps", report.iterations},
                              {"updates", report.updates},
                              {"max_err", finiteOrNull(err.maxErr)},
                              {"mean_err", finiteOrNull(err.meanErr)},
                              {"reference", reference ? "fmm" : "exact"},
                              {"peak_bytes", report.peakBytes},
                              {"params", paramsJson},
                              {"cpu", machine.cpu},
                              {"cores", machine.cores},
                              {"compiler", machine.compiler},
                              {"revision", machine.revision}};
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
  std::vector<std::string> allScenarios;
  for (const auto& s : scenarioCatalogue()) {
    if (std::find(s.dims.begin(), s.dims.end(), config.dims) != s.dims.end()) allScenarios.push_back(s.name);
  }
  expand(config.scenarios, allScenarios);
  expand(config.solvers, solvers::Registry::global().names());
  if (config.dims < 2 || config.dims > 4) throw InvalidArgument("--dims must be 2, 3 or 4");
  if (config.scenarios.empty()) throw InvalidArgument("no scenario given");
  if (config.solvers.empty()) throw InvalidArgument("no solver given");
  if (config.sizes.empty()) throw InvalidArgument("no size given");
  if (config.threads.empty()) throw InvalidArgument("no thread count given");
  if (config.reps < 1) throw InvalidArgument("--reps must be at least 1");
  for (const auto& s : config.scenarios) {
    const ScenarioInfo& info = scenarioInfo(s);
    if (std::find(info.dims.begin(), info.dims.end(), config.dims) == info.dims.end()) {
      throw InvalidArgument("scenario '" + s + "' is not defined in " + std::to_string(config.dims) + "-D");
    }
  }
  // Unknown names, undeclared parameters and values out of range throw here,
  // before any solve: constructing a solver checks its parameters.
  const solvers::ParamSet params = paramsOf(config);
  for (const auto& s : config.solvers) solvers::Registry::global().create<engine::DenseGrid2d>(s, params);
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
  switch (config.dims) {
    case 2: runDims<2>(config, machine, row, progress); break;
    case 3: runDims<3>(config, machine, row, progress); break;
    default: runDims<4>(config, machine, row, progress); break;
  }
}

}  // namespace eikon::scenarios
