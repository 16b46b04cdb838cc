#include "png_image.hpp"

#include "eikon/engine/error.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace eikon::apps {

namespace {

// A perceptually ordered dark-blue → teal → yellow ramp (control points of the
// viridis map), linearly interpolated.
std::array<std::uint8_t, 3> ramp(double x) {
  static constexpr std::array<std::array<double, 3>, 6> stops{{
      {68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81}, {253, 231, 37}}};
  x = std::clamp(x, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(k);
  std::array<std::uint8_t, 3> rgb;
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(std::lround(stops[k][c] * (1 - f) + stops[k + 1][c] * f));
  }
  return rgb;
}

}  // namespace

void writePng(const std::string& path, const RgbImage& image) {
  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) throw IoError("cannot write '" + path + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  volatile bool ok = png != nullptr && info != nullptr;
  if (ok && setjmp(png_jmpbuf(png)) != 0) ok = false;  // libpng reports errors by longjmp
  if (ok) {
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
      png_write_row(png, const_cast<png_bytep>(&image.pixels[static_cast<std::size_t>(y) * image.width * 3]));
    }
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(png != nullptr ? &png : nullptr, info != nullptr ? &info : nullptr);
  const bool closed = std::fclose(file) == 0;
  ok = closed && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(partial, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(partial, ec);
    throw IoError("cannot write '" + path + "'");
  }
}

RgbImage renderArrival(const std::vector<double>& values, const std::vector<double>& speed,
                       std::int64_t rows, std::int64_t cols, int isolines) {
  double maxT = 0.0;
  double minT = std::numeric_limits<double>::infinity();
  for (double t : values) {
    if (std::isfinite(t)) {
      maxT = std::max(maxT, t);
      minT = std::min(minT, t);
    }
  }
  const double range = maxT > minT ? maxT - minT : 1.0;
  const double spacing = range / std::max(isolines, 1);
  auto band = [&](std::int64_t k) { return std::floor((values[k] - minT) / spacing); };
  RgbImage img(static_cast<int>(cols), static_cast<int>(rows));
  for (std::int64_t i = 0; i < rows; ++i) {
    for (std::int64_t j = 0; j < cols; ++j) {
      const std::int64_t k = i * cols + j;
      const int x = static_cast<int>(j);
      const int y = static_cast<int>(i);
      if (!speed.empty() && !(speed[k] > 0)) {
        img.set(x, y, 0, 0, 0);
        continue;
      }
      if (!std::isfinite(values[k])) {
        img.set(x, y, 128, 128, 128);
        continue;
      }
      auto rgb = ramp((values[k] - minT) / range);
      // An iso-line where the band index changes towards the next row or column.
      const bool edge = (i + 1 < rows && std::isfinite(values[k + cols]) && band(k + cols) != band(k)) ||
                        (j + 1 < cols && std::isfinite(values[k + 1]) && band(k + 1) != band(k));
      if (edge) {
        for (auto& c : rgb) c = static_cast<std::uint8_t>(c / 3);
      }
      img.set(x, y, rgb[0], rgb[1], rgb[2]);
    }
  }
  return img;
}

}  // namespace eikon::apps
