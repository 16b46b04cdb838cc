#include "progress_line.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "staged_outputs.hpp"

#include "eikon/scenarios/runner.hpp"
#include "eikon/scenarios/scenario.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/eikonal_solver.hpp"

#include <fstream>
#include <iostream>

namespace eikon::apps {

int runBench(const BenchArgs& args) {
  scenarios::BenchConfig config;
  config.scenarios = split(args.scenarios, ',');
  config.dims = args.dims;
  for (const auto& s : split(args.sizes, ',')) config.sizes.push_back(parseInt(s, "--sizes"));
  config.solvers = split(args.solvers, ',');
  config.threads.clear();
  for (const auto& t : split(args.threads, ',')) config.threads.push_back(solvers::checkThreads(parseInt(t, "--threads"), "--threads"));
  config.reps = args.reps;
  config.params = parseParams(args.params);
  config.precision = args.precision;
  config = scenarios::expandConfig(config);  // all names checked before any solve

  StagedOutputs outputs;
  // Rows go to stdout or --out; the per-row lines only to a terminal.
  ProgressLine progress(ProgressLine::wanted(false));
  std::ofstream file;
  if (!args.out.empty()) {
    const std::string partial = outputs.stage(args.out);
    file.open(partial, std::ios::trunc);
    if (!file) throw IoError("cannot write '" + args.out + "'");
  }
  std::ostream& sink = args.out.empty() ? std::cout : file;
  scenarios::runBenchmarks(
      config,
      [&](const nlohmann::json& row) {
        sink << row.dump() << "\n";
        sink.flush();
      },
      [&](std::string_view line) { progress.note(line); });
  if (!args.out.empty()) {
    file.close();
    if (!file) throw IoError("cannot write '" + args.out + "'");
    outputs.commit();
  }
  return 0;
}

}  // namespace eikon::apps
