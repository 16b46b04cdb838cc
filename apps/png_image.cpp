#include "png_image.hpp"
#include "eikon/fml_io/checked_files.hpp"

#include "eikon/error.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <new>
#include <string>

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

namespace {

// libpng reports errors by longjmp; these handlers keep its messages off
// stderr and hand the text to the IoError instead.
struct PngErrorState {
  std::jmp_buf jump;
  std::string message;
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  state->message = message != nullptr ? message : "unknown libpng error";
  std::longjmp(state->jump, 1);
}

void onPngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

// Everything between setjmp and a possible longjmp lives in this function
// and touches no local that is modified after setjmp (C11 7.13.2.1).
bool encodePng(std::FILE* file, const RgbImage& image, PngErrorState& state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (png == nullptr) {
    state.message = "libpng could not start";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    state.message = "libpng could not start";
    return false;
  }
  if (setjmp(state.jump) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, &image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 3]);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void checkPngSize(std::int64_t width, std::int64_t height) {
  if (width < 1 || height < 1 || width > maxPngSide || height > maxPngSide) {
    throw InvalidArgument("a " + std::to_string(height) + "x" + std::to_string(width) +
                          " picture is beyond PNG's limits here (1 to " + std::to_string(maxPngSide) +
                          " pixels a side)");
  }
}

void writePng(const std::string& path, const RgbImage& image) {
  checkPngSize(image.width, image.height);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw IoError("cannot write '" + path + "'");
  PngErrorState state;
  const bool encoded = encodePng(file, image, state);
  const bool closed = std::fclose(file) == 0;
  if (!encoded) throw IoError("cannot write '" + path + "': " + state.message);
  if (!closed) throw IoError("cannot write '" + path + "': closing it failed (disk full?)");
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
  checkPngSize(cols, rows);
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

namespace eikon::apps {

GreyImage readPngGrey(const std::string& path) {
  fml_io::requireInputFile(path, fml_io::maxTextInputBytes, "PNG map");
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    throw IoError("cannot read '" + path + "' as PNG: " + std::string(image.message));
  }
  image.format = PNG_FORMAT_GRAY;
  // The header's size is bounded by the file's before anything is allocated:
  // the rows hold at least a filter byte and one bit per pixel, and deflate
  // compresses at most 1032:1, so a file claiming more rows than that is cut
  // short, however large a picture libpng itself would accept.
  const std::uint64_t minRowBytes = 1 + (static_cast<std::uint64_t>(image.width) + 7) / 8;
  const std::uint64_t minDataBytes = minRowBytes * image.height;
  if (ec || minDataBytes / 1032 > fileSize) {
    png_image_free(&image);
    throw IoError("cannot read '" + path + "' as PNG: its header claims " + std::to_string(image.width) + "x" +
                  std::to_string(image.height) + " pixels, more than its " + std::to_string(fileSize) +
                  " bytes can hold");
  }
  try {
    checkPngSize(image.width, image.height);
  } catch (const InvalidArgument&) {
    png_image_free(&image);
    throw;
  }
  GreyImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  try {
    out.pixels.resize(PNG_IMAGE_SIZE(image));
  } catch (const std::bad_alloc&) {
    png_image_free(&image);
    throw ResourceError("cannot read '" + path + "': a " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + " picture does not fit in memory");
  }
  // Alpha is composited onto white: a transparent pixel is empty space (free),
  // not black (an obstacle), and a dark pixel counts as far as it is opaque.
  const png_color white{255, 255, 255};
  if (!png_image_finish_read(&image, &white, out.pixels.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    throw IoError("cannot read '" + path + "' as PNG: " + message);
  }
  return out;
}

}  // namespace eikon::apps
