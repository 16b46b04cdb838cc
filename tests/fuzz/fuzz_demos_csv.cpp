// libFuzzer target: the CSV readers of fml_io (demonstrations, start points, the stored
// SEDS table of `eikon lasa --protocol ds-opt`) on one file, then the step `eikon learn`
// takes next.
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/seds_reference.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = eikon::fuzz::writeScratch("input.csv", data, size);
  try {
    const eikon::fml_io::DemoSet set = eikon::fml_io::readDemonstrationsCsv(path);
    if (set.dims < 2 || set.dims > 4 || set.names.size() != static_cast<std::size_t>(set.dims)) std::abort();
    if (set.dims == 2) eikon::fml_io::toExperience<2>(set);
    if (set.dims == 3) eikon::fml_io::toExperience<3>(set);
    if (set.dims == 4) eikon::fml_io::toExperience<4>(set);
  } catch (const eikon::Error&) {
  }
  try {
    std::vector<std::string> names;
    const auto rows = eikon::fml_io::readPointsCsv(path, &names);
    for (const auto& r : rows) {
      if (r.size() != names.size()) std::abort();
    }
  } catch (const eikon::Error&) {
  }
  try {
    for (const auto& r : eikon::fml_io::readSedsReference(path)) {
      for (double v : {r.rmseTrain, r.rmseTest, r.edotTrain, r.edotTest, r.dtwdTrain, r.dtwdTest}) {
        if (!(v >= 0 && std::isfinite(v))) std::abort();
      }
      if (r.shape.empty()) std::abort();
    }
  } catch (const eikon::Error&) {
  }
  return 0;
}
