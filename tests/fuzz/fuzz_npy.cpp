// libFuzzer target: readNpy (fml_io/src/npy_io.cpp) on arbitrary bytes.
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml_io/npy_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = eikon::fuzz::writeScratch("input.npy", data, size);
  try {
    const eikon::fml_io::NpyArray a = eikon::fml_io::readNpy(path);
    // The contract readers rely on: the values fill the shape exactly.
    std::size_t count = 1;
    for (std::int64_t e : a.shape) count *= static_cast<std::size_t>(e);
    if (count != a.values.size()) std::abort();
  } catch (const eikon::Error&) {
  }
  return 0;
}
