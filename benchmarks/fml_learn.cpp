// Where the time of an FML learn goes, stage by stage, at the paper's LASA
// settings (250 x 185, aoi 25, sat 0.1, isotropic: LearnOptions::paper()) and
// at the defaults (direction-aware, riemannian solvers only) on the project's generated
// demonstrations (5 x 1000 samples, like a LASA shape). Medians of many reps;
// below each row, the solver each wave ran (auto: the one it chose), its
// iterations and updates a cell, and the solve's own time.
//   EIKON_THREADS=T fml_learn [reps] [solver ...]     (threads: 1 unless given)
#include "eikon/engine/distance_transform.hpp"
#include "eikon/engine/median.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/solvers/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace eikon;

using engine::median;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::stoi(argv[1]) : 51;
  std::vector<std::string> solverNames;
  for (int k = 2; k < argc; ++k) solverNames.emplace_back(argv[k]);
  if (solverNames.empty()) solverNames = {"fmm", "ufmm", "lsm"};
  const char* threadsEnv = std::getenv("EIKON_THREADS");
  const int threads = threadsEnv != nullptr ? std::atoi(threadsEnv) : 1;
  const auto experience = fml::syntheticDemonstrations<2>(7, 1000, 1);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{250, 185};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  std::printf("%-6s %-9s %-7s %9s %9s %9s %9s %9s %9s   (ms, median of %d)\n", "solver", "settings", "wave1",
              "raster", "dilate", "wave1", "direction", "wave2", "total", reps);
  for (const auto& name : solverNames) {
    for (const bool paper : {true, false}) {
    if (!paper && !solvers::Registry::global().info(name).traits.riemannian) continue;
    for (auto wave : {fml::FirstWave::Solver, fml::FirstWave::Exact}) {
      fml::LearnOptions o = paper ? fml::LearnOptions::paper() : fml::LearnOptions{};
      o.solver = name;
      o.firstWave = wave;
      o.solveOptions.threads = threads;
      if (const char* block = std::getenv("EIKON_BLOCK")) o.solverParams.set("block", block);
      std::vector<double> r, d, w1, dir, w2, total, s1, s2, other;
      fml::LearnReport last;
      for (int k = 0; k < reps; ++k) {
        const auto m = fml::FmlModel<2>::learn(experience, g, o);
        const auto& rep = m.report();
        r.push_back(rep.rasteriseSeconds);
        d.push_back(rep.dilateSeconds);
        w1.push_back(rep.firstWaveSeconds);
        dir.push_back(rep.directionSeconds);
        w2.push_back(rep.secondWaveSeconds);
        total.push_back(rep.seconds);
        other.push_back(rep.seconds - rep.rasteriseSeconds - rep.dilateSeconds - rep.firstWaveSeconds -
                        rep.directionSeconds - rep.secondWaveSeconds);
        s1.push_back(rep.firstWave.seconds);
        s2.push_back(rep.secondWave.seconds);
        last = rep;
      }
      std::printf("%-6s %-9s %-7s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", name.c_str(), paper ? "paper" : "defaults",
                  wave == fml::FirstWave::Exact ? "exact" : "solver", median(r) * 1e3, median(d) * 1e3,
                  median(w1) * 1e3, median(dir) * 1e3, median(w2) * 1e3, median(total) * 1e3);
      auto printWave = [](const char* which, const solvers::SolveReport& w, double seconds, std::int64_t cells) {
        std::printf("         %s: %s, %lld iterations, %.2f updates a cell, solve %.3f ms, %d threads\n", which,
                    w.solver.c_str(), static_cast<long long>(w.iterations),
                    static_cast<double>(w.updates) / static_cast<double>(std::max<std::int64_t>(1, cells)),
                    seconds * 1e3, w.threads);
      };
      std::printf("         the rest (model, copies, obstacles): %.3f ms\n", median(other) * 1e3);
      if (!last.firstWave.solver.empty()) printWave("wave 1", last.firstWave, median(s1), last.tubeCells);
      printWave("wave 2", last.secondWave, median(s2), last.cells);
    }
    }
  }
  // The distance transform alone, for scale.
  const auto cells = fml::rasteriseDemonstrations(experience, g);
  std::vector<double> edt;
  for (int k = 0; k < reps; ++k) {
    const engine::Stopwatch watch;
    const auto dist = engine::distanceToMask(cells);
    edt.push_back(watch.seconds());
    if (dist[0] < 0) return 1;
  }
  std::printf("distance transform of %lld cells: %.3f ms\n", static_cast<long long>(g.cellCount()), median(edt) * 1e3);
  return 0;
}
