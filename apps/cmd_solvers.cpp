#include "commands.hpp"

#include "eikon/scenarios/report_json.hpp"
#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace eikon::apps {

int runSolvers(bool json) {
  const auto solvers = solvers::Registry::global().list();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : solvers) out.push_back(scenarios::toJson(s));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-14s %-8s %-5s %-5s %-10s %-20s %s\n", "name", "parallel", "exact", "order", "early_stop", "metric",
              "summary");
  for (const auto& s : solvers) {
    std::string metric;
    for (const auto& kind : scenarios::metricKinds(s.traits)) {
      metric.append(metric.empty() ? "" : ",").append(kind.get<std::string>());
      if (kind.get<std::string>() == "riemannian" && s.traits.riemannianDims < 4) {
        metric.append("(<=").append(std::to_string(s.traits.riemannianDims)).append("-D)");
      }
    }
    std::printf("%-14s %-8s %-5s %-5d %-10s %-20s %s\n", s.name.c_str(), s.traits.parallel ? "yes" : "no",
                s.traits.exact ? "yes" : "no", s.traits.order, s.traits.earlyStop ? "yes" : "no", metric.c_str(),
                s.summary.c_str());
    for (const auto& p : s.params) {
      std::printf("%-14s   %s (%s in %s, default %s): %s\n", "", p.name.c_str(),
                  p.type == solvers::ParamType::Integer ? "integer" : "real", p.rangeText().c_str(),
                  p.defaultText().c_str(), p.description.c_str());
    }
  }
  return 0;
}

}  // namespace eikon::apps
