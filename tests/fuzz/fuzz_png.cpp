// libFuzzer target: readPngGrey (apps/png_image.cpp, libpng underneath), as
// `--obstacles MAP.png` reads obstacle maps.
//
// libpng checks every chunk's CRC, so nearly every mutation would stop at the
// first chunk it touches. The target rewrites the CRCs of the chunks the input
// holds before writing the file, so that mutated headers and pixel data reach
// the decoder (and the size checks) rather than the CRC check.
#include "fuzz_support.hpp"
#include "png_image.hpp"

#include "eikon/error.hpp"

#include <zlib.h>

#include <cstring>
#include <vector>

namespace {

std::uint32_t readBigEndian(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | std::uint32_t{p[3]};
}

void fixCrcs(std::vector<std::uint8_t>& png) {
  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 8 || std::memcmp(png.data(), signature, 8) != 0) return;
  std::size_t pos = 8;
  while (pos + 12 <= png.size()) {
    const std::uint32_t length = readBigEndian(&png[pos]);
    if (length > png.size() - pos - 12) return;
    const uLong crc = crc32(0L, &png[pos + 4], static_cast<uInt>(length + 4));
    std::uint8_t* out = &png[pos + 8 + length];
    for (int k = 0; k < 4; ++k) out[k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
    pos += 12 + length;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  fixCrcs(bytes);
  const std::string path = eikon::fuzz::writeScratch("input.png", bytes.data(), bytes.size());
  try {
    const eikon::apps::GreyImage img = eikon::apps::readPngGrey(path);
    if (img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height)) std::abort();
  } catch (const eikon::Error&) {
  }
  return 0;
}
