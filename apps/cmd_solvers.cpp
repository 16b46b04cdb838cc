#include "commands.hpp"

#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace eikon::apps {

int runSolvers(bool json) {
  const auto solvers = solvers::Registry::global().list();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : solvers) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : s.params) {
        params.push_back({{"name", p.name}, {"default", p.defaultValue}, {"description", p.description}});
      }
      out.push_back({{"name", s.name},
                     {"summary", s.summary},
                     {"parallel", s.traits.parallel},
                     {"exact", s.traits.exact},
                     {"order", s.traits.order},
                     {"early_stop", s.traits.earlyStop},
                     {"params", params}});
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-14s %-8s %-5s %-5s %-10s %s\n", "name", "parallel", "exact", "order", "early_stop", "summary");
  for (const auto& s : solvers) {
    std::printf("%-14s %-8s %-5s %-5d %-10s %s\n", s.name.c_str(), s.traits.parallel ? "yes" : "no",
                s.traits.exact ? "yes" : "no", s.traits.order, s.traits.earlyStop ? "yes" : "no",
                s.summary.c_str());
  }
  return 0;
}

}  // namespace eikon::apps
