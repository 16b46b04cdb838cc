// libFuzzer target: readPngGrey (apps/png_image.cpp, libpng underneath), as
// `--obstacles MAP.png` reads obstacle maps.
#include "fuzz_support.hpp"
#include "png_image.hpp"

#include "eikon/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = eikon::fuzz::writeScratch("input.png", data, size);
  try {
    const eikon::apps::GreyImage img = eikon::apps::readPngGrey(path);
    if (img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height)) std::abort();
  } catch (const eikon::Error&) {
  }
  return 0;
}
