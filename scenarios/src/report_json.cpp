#include "eikon/scenarios/report_json.hpp"

#include <string>

namespace eikon::scenarios {

nlohmann::json toJson(const solvers::SolveReport& report) {
  return {{"status", std::string(solvers::toString(report.status))},
          {"stop_reason", std::string(solvers::toString(report.stopReason))},
          {"accepted", report.acceptedCells},
          {"unreachable", report.unreachableCells},
          {"iterations", report.iterations},
          {"updates", report.updates},
          {"seconds", report.seconds},
          {"peak_bytes", report.peakBytes},
          {"threads", report.threads},
          {"solved_by", report.solver},
          {"choice", report.choice}};
}

nlohmann::json metricKinds(const solvers::SolverTraits& traits) {
  nlohmann::json kinds = nlohmann::json::array({"isotropic"});
  if (traits.riemannian) kinds.push_back("riemannian");
  return kinds;
}

nlohmann::json toJson(const solvers::SolverInfo& info) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : info.params) {
    nlohmann::json param{{"name", p.name},
                         {"type", p.type == solvers::ParamType::Integer ? "integer" : "real"},
                         {"min", p.min},
                         {"max", p.max},
                         {"description", p.description}};
    if (p.defaultNote.empty()) {
      param["default"] = p.defaultValue;
    } else {
      param["default"] = nullptr;  // chosen from the problem
      param["default_note"] = p.defaultNote;
    }
    params.push_back(std::move(param));
  }
  nlohmann::json out{{"name", info.name},
                     {"summary", info.summary},
                     {"parallel", info.traits.parallel},
                     {"exact", info.traits.exact},
                     {"order", info.traits.order},
                     {"early_stop", info.traits.earlyStop},
                     {"metric", metricKinds(info.traits)},
                     {"scratch_bytes_per_cell", info.traits.scratchBytesPerCell},
                     {"params", params}};
  if (info.traits.riemannian) {
    out["riemannian_dims"] = info.traits.riemannianDims;
    out["metric_scheme"] = solvers::toString(info.traits.metricScheme);
  }
  return out;
}

}  // namespace eikon::scenarios
