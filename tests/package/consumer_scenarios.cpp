// A consumer of eikon::scenarios: one benchmark row on a scenario, with the
// report in its one JSON form.
#include <eikon/scenarios/runner.hpp>

#include <iostream>

int main() {
  eikon::scenarios::BenchConfig config;
  config.scenarios = {"empty"};
  config.sizes = {16};
  config.solvers = {"fmm"};
  config.reps = 1;
  int rows = 0;
  bool ok = true;
  eikon::scenarios::runBenchmarks(
      config,
      [&](const nlohmann::json& row) {
        ++rows;
        ok = ok && row.at("status") == "converged" && row.at("iterations").get<long long>() > 0;
      },
      [](std::string_view) {});
  std::cout << rows << " row\n";
  return rows == 1 && ok ? 0 : 1;
}
