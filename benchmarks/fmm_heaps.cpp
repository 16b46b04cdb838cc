// Which Boost heap should `fmm` use? Times every registered fmm-* variant on
// the same problems, interleaved rep by rep so that machine noise hits all
// variants alike; prints one JSON line per (scenario, solver) on stdout and a
// table of medians relative to fmm-binary on stderr.
//
//   fmm_heaps [reps=5] [scale=1]   (scale 0.5 halves every extent)

#include "eikon/engine/median.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace eikon;

namespace {

using engine::median;

template <int N>
void runScenario(const std::string& scenario, engine::Coord<N> shape, bool randomSpeed, int reps,
                 const std::vector<std::string>& names) {
  using Grid = engine::DenseGrid<double, N>;
  const engine::GridGeometry<N> g(shape);
  Grid speed(g, 1.0);
  if (randomSpeed) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(1.0, 10.0);
    for (double& v : speed.values()) v = u(rng);
  }
  solvers::Problem<Grid> problem(speed);
  engine::Coord<N> centre;
  for (int a = 0; a < N; ++a) centre[a] = shape[a] / 2;
  problem.addSource(centre);
  Grid arrival(g);
  std::map<std::string, std::vector<double>> seconds;
  std::map<std::string, solvers::SolveReport> reports;
  std::vector<std::unique_ptr<solvers::EikonalSolver<Grid>>> instances;
  for (const auto& name : names) instances.push_back(solvers::Registry::global().create<Grid>(name));
  for (int r = 0; r < reps; ++r) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto report = instances[k]->solve(problem, arrival);
      seconds[names[k]].push_back(report.seconds);
      reports[names[k]] = report;
    }
  }
  const double base = median(seconds["fmm-binary"]);
  std::fprintf(stderr, "%-8s %-16s", scenario.c_str(), engine::shapeString<N>(shape).c_str());
  for (const auto& name : names) {
    const double m = median(seconds[name]);
    std::printf("{\"scenario\":\"%s\",\"dims\":%d,\"grid\":\"%s\",\"cells\":%lld,\"solver\":\"%s\",\"reps\":%d,"
                "\"seconds\":%.6f,\"seconds_min\":%.6f,\"seconds_max\":%.6f,\"peak_bytes\":%zu}\n",
                scenario.c_str(), N, engine::shapeString<N>(shape).c_str(), static_cast<long long>(g.cellCount()),
                name.c_str(), reps, m, *std::min_element(seconds[name].begin(), seconds[name].end()),
                *std::max_element(seconds[name].begin(), seconds[name].end()), reports[name].peakBytes);
    std::fprintf(stderr, " %8.3fs %5.2fx", m, m / base);
  }
  std::fprintf(stderr, "\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double scale = argc > 2 ? std::atof(argv[2]) : 1.0;
  auto ext = [&](std::int64_t n) { return std::max<std::int64_t>(8, static_cast<std::int64_t>(std::lround(static_cast<double>(n) * scale))); };
  std::vector<std::string> names;
  for (const auto& name : solvers::Registry::global().names()) {
    if (name.rfind("fmm-", 0) == 0) names.push_back(name);
  }
  std::fprintf(stderr, "medians of %d reps; ratio to fmm-binary\n%-25s", reps, "scenario");
  for (const auto& name : names) std::fprintf(stderr, " %15s", name.c_str());
  std::fprintf(stderr, "\n");
  runScenario<2>("empty", {ext(1024), ext(1024)}, false, reps, names);
  runScenario<2>("empty", {ext(2048), ext(2048)}, false, reps, names);
  runScenario<2>("random", {ext(1024), ext(1024)}, true, reps, names);
  runScenario<3>("empty", {ext(128), ext(128), ext(128)}, false, reps, names);
  runScenario<4>("empty", {ext(32), ext(32), ext(32), ext(32)}, false, reps, names);
  runScenario<4>("random", {ext(32), ext(32), ext(32), ext(32)}, true, reps, names);
  return 0;
}
