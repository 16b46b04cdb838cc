#pragma once
// PNG pictures of fields (libpng underneath).

#include <cstdint>
#include <string>
#include <vector>

namespace eikon::apps {

/// An 8-bit RGB image, rows top to bottom.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // 3 bytes per pixel

  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0) {}
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::size_t o = (static_cast<std::size_t>(y) * width + x) * 3;
    pixels[o] = r;
    pixels[o + 1] = g;
    pixels[o + 2] = b;
  }
};

/// libpng's default limit on rows and columns.
inline constexpr std::int64_t maxPngSide = 1000000;

/// Throws eikon::InvalidArgument unless a width x height picture can be written.
void checkPngSize(std::int64_t width, std::int64_t height);

/// Writes @p image to exactly @p path (stage it with StagedOutputs for
/// all-or-nothing output). Throws eikon::IoError with libpng's message.
void writePng(const std::string& path, const RgbImage& image);

/// An 8-bit grey image, rows top to bottom.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// Reads any PNG as 8-bit grey (libpng's simplified API converts colour;
/// alpha is composited onto white, so transparent pixels read as white, i.e.
/// free space in an occupancy map). Throws eikon::IoError naming the file.
GreyImage readPngGrey(const std::string& path);

/// A picture of a 2-D arrival field: colour by arrival time, dark iso-lines,
/// obstacles black, unreached cells grey. values[i * cols + j], i = axis 0
/// (drawn downwards), j = axis 1 (to the right).
RgbImage renderArrival(const std::vector<double>& values, const std::vector<double>& speed,
                       std::int64_t rows, std::int64_t cols, int isolines = 24);

}  // namespace eikon::apps
