// libFuzzer target: readDemonstrationsMat (fml_io/src/demonstrations_io.cpp, libmatio underneath) on
// arbitrary bytes.
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = eikon::fuzz::writeScratch("input.mat", data, size);
  try {
    const eikon::fml_io::DemoSet set = eikon::fml_io::readDemonstrationsMat(path);
    if (set.dims < 2 || set.dims > 4) std::abort();
    for (const auto& d : set.demos) {
      if (!d.times.empty() && d.times.size() != d.points.size()) std::abort();
    }
  } catch (const eikon::Error&) {
  }
  return 0;
}
