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
          {"threads", report.threads}};
}

}  // namespace eikon::scenarios
