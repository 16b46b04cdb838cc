// libFuzzer target: ParamSet::parse (solvers/src/param_set.cpp) and its typed
// getters, as `--params` strings reach them.
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/solvers/param_set.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto params = eikon::solvers::ParamSet::parse(eikon::fuzz::asText(data, size));
    const std::vector<eikon::solvers::ParamSpec> specs{{.name = "order"}, {.name = "buckets"}};
    try {
      params.checkKnown("fuzz", specs);
    } catch (const eikon::Error&) {
    }
    for (const auto& [key, value] : params.values()) {
      if (key.empty()) std::abort();  // parse promises non-empty keys
      try {
        params.getInt(key, 0, -1000, 1000);
      } catch (const eikon::Error&) {
      }
      try {
        params.getDouble(key, 0.0, -1e300, 1e300);
      } catch (const eikon::Error&) {
      }
    }
  } catch (const eikon::Error&) {
  }
  return 0;
}
