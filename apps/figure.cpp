#include "figure.hpp"

#include "eikon/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>

namespace eikon::apps {

namespace {

std::string numberText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return std::to_string(v);
}

// rows * pixelsPerCell without overflow: saturates, which checkPngSize rejects.
std::int64_t scaledSide(std::int64_t cells, int pixelsPerCell) {
  if (cells > std::numeric_limits<std::int64_t>::max() / pixelsPerCell) {
    return std::numeric_limits<std::int64_t>::max();
  }
  return cells * pixelsPerCell;
}

RgbImage makeCanvas(std::int64_t rows, std::int64_t cols, int pixelsPerCell, double originX, double originY,
                    double spacingX, double spacingY) {
  if (rows < 1 || cols < 1) {
    throw InvalidArgument("a figure needs at least one row and one column, not " + std::to_string(rows) + "x" +
                          std::to_string(cols));
  }
  if (pixelsPerCell < 1) {
    throw InvalidArgument("a figure needs at least one pixel per cell, not " + std::to_string(pixelsPerCell));
  }
  if (!std::isfinite(originX) || !std::isfinite(originY)) {
    throw InvalidArgument("a figure's origin must be finite, not (" + numberText(originX) + ", " +
                          numberText(originY) + ")");
  }
  if (!(spacingX > 0) || !(spacingY > 0) || !std::isfinite(spacingX) || !std::isfinite(spacingY)) {
    throw InvalidArgument("a figure's spacings must be positive and finite, not (" + numberText(spacingX) + ", " +
                          numberText(spacingY) + ")");
  }
  const std::int64_t width = scaledSide(rows, pixelsPerCell);
  const std::int64_t height = scaledSide(cols, pixelsPerCell);
  checkPngSize(width, height);
  try {
    RgbImage image(static_cast<int>(width), static_cast<int>(height));
    std::fill(image.pixels.begin(), image.pixels.end(), std::uint8_t{255});
    return image;
  } catch (const std::bad_alloc&) {
    throw ResourceError("a " + std::to_string(height) + "x" + std::to_string(width) +
                        " figure does not fit in memory");
  }
}

// One axis of a bilinear interpolation: value = (1 - w) * f[lo] + w * f[hi].
struct Tap {
  std::int64_t lo = 0;
  std::int64_t hi = 0;
  double w = 0.0;
};

Tap tapOf(double f, std::int64_t n) {
  f = std::clamp(f, 0.0, static_cast<double>(n - 1));
  Tap t;
  t.lo = std::min(static_cast<std::int64_t>(std::floor(f)), n - 1);
  t.hi = std::min(t.lo + 1, n - 1);
  t.w = t.hi == t.lo ? 0.0 : f - static_cast<double>(t.lo);
  return t;
}

}  // namespace

Figure::Figure(std::int64_t rows, std::int64_t cols, int pixelsPerCell, double originX, double originY,
               double spacingX, double spacingY)
    : rows_(rows),
      cols_(cols),
      pixelsPerCell_(pixelsPerCell),
      originX_(originX),
      originY_(originY),
      spacingX_(spacingX),
      spacingY_(spacingY),
      image_(makeCanvas(rows, cols, pixelsPerCell, originX, originY, spacingX, spacingY)) {}

std::array<double, 2> Figure::pixelOf(std::array<double, 2> world) const {
  const double fi = (world[0] - originX_) / spacingX_;
  const double fj = (world[1] - originY_) / spacingY_;
  const double ppc = pixelsPerCell_;
  return {(fi + 0.5) * ppc, (static_cast<double>(cols_) - 0.5 - fj) * ppc};
}

void Figure::checkFieldSize(std::size_t size, const char* what) const {
  const auto expected = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(cols_);
  if (size != expected) {
    throw InvalidArgument(std::string(what) + " needs " + std::to_string(expected) + " values (" +
                          std::to_string(rows_) + "x" + std::to_string(cols_) + "), not " + std::to_string(size));
  }
}

void Figure::put(std::int64_t x, std::int64_t y, Rgb colour) {
  image_.set(static_cast<int>(x), static_cast<int>(y), colour.r, colour.g, colour.b);
}

void Figure::fillCell(std::int64_t i, std::int64_t j, Rgb colour) {
  const std::int64_t x0 = i * pixelsPerCell_;
  const std::int64_t y0 = (cols_ - 1 - j) * pixelsPerCell_;
  for (std::int64_t y = y0; y < y0 + pixelsPerCell_; ++y) {
    for (std::int64_t x = x0; x < x0 + pixelsPerCell_; ++x) put(x, y, colour);
  }
}

void Figure::drawScalar(const std::vector<double>& values, double lo, double hi) {
  checkFieldSize(values.size(), "drawScalar");
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    throw InvalidArgument("drawScalar needs finite lo < hi, not [" + numberText(lo) + ", " + numberText(hi) + "]");
  }
  // Halved so that hi - lo cannot overflow.
  const double halfRange = hi / 2 - lo / 2;
  for (std::int64_t i = 0; i < rows_; ++i) {
    for (std::int64_t j = 0; j < cols_; ++j) {
      const double v = values[static_cast<std::size_t>(i * cols_ + j)];
      Rgb colour;
      if (std::isnan(v)) {
        colour = colours::undefined;
      } else if (v == std::numeric_limits<double>::infinity()) {
        colour = colours::unreachable;
      } else {
        const double f = std::clamp((v / 2 - lo / 2) / halfRange, 0.0, 1.0);
        const auto g = static_cast<std::uint8_t>(std::lround(f * 255.0));
        colour = {g, g, g};
      }
      fillCell(i, j, colour);
    }
  }
}

void Figure::drawObstacles(const std::vector<std::uint8_t>& mask, Rgb colour) {
  checkFieldSize(mask.size(), "drawObstacles");
  for (std::int64_t i = 0; i < rows_; ++i) {
    for (std::int64_t j = 0; j < cols_; ++j) {
      if (mask[static_cast<std::size_t>(i * cols_ + j)] != 0) fillCell(i, j, colour);
    }
  }
}

void Figure::drawContours(const std::vector<double>& values, int levels, Rgb colour) {
  checkFieldSize(values.size(), "drawContours");
  if (levels < 1) throw InvalidArgument("drawContours needs at least one level, not " + std::to_string(levels));
  double minV = std::numeric_limits<double>::infinity();
  double maxV = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (std::isfinite(v)) {
      minV = std::min(minV, v);
      maxV = std::max(maxV, v);
    }
  }
  if (!(maxV > minV)) return;  // no finite values, or a constant field
  const double step = (maxV / 2 - minV / 2) / (static_cast<double>(levels) + 1.0) * 2.0;
  if (!(step > 0) || !std::isfinite(step)) return;

  const int width = image_.width;
  const int height = image_.height;
  const double ppc = pixelsPerCell_;
  std::vector<Tap> xTaps(static_cast<std::size_t>(width));
  for (int x = 0; x < width; ++x) xTaps[static_cast<std::size_t>(x)] = tapOf((x + 0.5) / ppc - 0.5, rows_);

  auto at = [&](std::int64_t i, std::int64_t j) { return values[static_cast<std::size_t>(i * cols_ + j)]; };
  // The level index of each pixel in row y; NaN where the field is not finite.
  auto bandRow = [&](int y, std::vector<double>& out) {
    const Tap ty = tapOf(static_cast<double>(cols_) - 0.5 - (y + 0.5) / ppc, cols_);
    for (int x = 0; x < width; ++x) {
      const Tap& tx = xTaps[static_cast<std::size_t>(x)];
      const std::array<std::int64_t, 4> is{tx.lo, tx.hi, tx.lo, tx.hi};
      const std::array<std::int64_t, 4> js{ty.lo, ty.lo, ty.hi, ty.hi};
      const std::array<double, 4> ws{(1 - tx.w) * (1 - ty.w), tx.w * (1 - ty.w), (1 - tx.w) * ty.w, tx.w * ty.w};
      double v = 0.0;
      for (std::size_t c = 0; c < 4; ++c) {
        if (ws[c] <= 0) continue;
        const double f = at(is[c], js[c]);
        if (!std::isfinite(f)) {
          v = std::numeric_limits<double>::quiet_NaN();
          break;
        }
        v += ws[c] * f;
      }
      out[static_cast<std::size_t>(x)] = std::floor((v - minV) / step);
    }
  };

  std::vector<double> current(static_cast<std::size_t>(width));
  std::vector<double> below(static_cast<std::size_t>(width));
  bandRow(0, current);
  for (int y = 0; y < height; ++y) {
    const bool hasBelow = y + 1 < height;
    if (hasBelow) bandRow(y + 1, below);
    for (int x = 0; x < width; ++x) {
      const double b = current[static_cast<std::size_t>(x)];
      if (std::isnan(b)) continue;
      bool edge = false;
      if (x + 1 < width) {
        const double r = current[static_cast<std::size_t>(x) + 1];
        edge = !std::isnan(r) && r != b;
      }
      if (!edge && hasBelow) {
        const double d = below[static_cast<std::size_t>(x)];
        edge = !std::isnan(d) && d != b;
      }
      if (edge) put(x, y, colour);
    }
    std::swap(current, below);
  }
}

void Figure::stamp(std::int64_t x, std::int64_t y, int thickness, Rgb colour) {
  const std::int64_t x0 = std::max<std::int64_t>(x - (thickness - 1) / 2, 0);
  const std::int64_t x1 = std::min<std::int64_t>(x + thickness / 2, image_.width - 1);
  const std::int64_t y0 = std::max<std::int64_t>(y - (thickness - 1) / 2, 0);
  const std::int64_t y1 = std::min<std::int64_t>(y + thickness / 2, image_.height - 1);
  for (std::int64_t py = y0; py <= y1; ++py) {
    for (std::int64_t px = x0; px <= x1; ++px) put(px, py, colour);
  }
}

void Figure::drawSegment(std::array<double, 2> a, std::array<double, 2> b, Rgb colour, int thickness) {
  for (double v : {a[0], a[1], b[0], b[1]}) {
    if (!std::isfinite(v)) return;
  }
  const double dx = b[0] - a[0];
  const double dy = b[1] - a[1];
  if (!std::isfinite(dx) || !std::isfinite(dy)) return;
  // DDA along the major axis m: for each pixel column (or row, when steep) k
  // the segment spans, the pixel it crosses at that column's centre, the
  // centre clamped to the segment so the ends land on their own pixels.
  // Only the columns the pen can reach into the image are visited.
  const std::size_t m = std::abs(dx) >= std::abs(dy) ? 0 : 1;
  const std::size_t n = 1 - m;
  const double extent[2] = {static_cast<double>(image_.width), static_cast<double>(image_.height)};
  const double major = m == 0 ? dx : dy;
  const double slope = major == 0 ? 0.0 : (m == 0 ? dy : dx) / major;
  const double reach = thickness + 1.0;
  const double lo = std::min(a[m], b[m]);
  const double hi = std::max(a[m], b[m]);
  const double first = std::max(std::floor(lo), -reach);
  const double last = std::min(std::floor(hi), extent[m] - 1.0 + reach);
  if (first > last) return;
  for (auto k = static_cast<std::int64_t>(first); k <= static_cast<std::int64_t>(last); ++k) {
    const double c = std::clamp(static_cast<double>(k) + 0.5, lo, hi);
    // Measured from the nearer end, which keeps far-away ends from costing precision.
    const double minor = std::abs(c - a[m]) <= std::abs(c - b[m]) ? a[n] + (c - a[m]) * slope
                                                                    : b[n] + (c - b[m]) * slope;
    const auto q = static_cast<std::int64_t>(std::floor(std::clamp(minor, -reach, extent[n] + reach)));
    if (m == 0) {
      stamp(k, q, thickness, colour);
    } else {
      stamp(q, k, thickness, colour);
    }
  }
}

void Figure::drawPolyline(const std::vector<std::array<double, 2>>& worldPoints, Rgb colour, int thickness) {
  const int maxThickness = std::max(image_.width, image_.height);
  if (thickness < 1 || thickness > maxThickness) {
    throw InvalidArgument("drawPolyline needs a thickness of 1 to " + std::to_string(maxThickness) +
                          " pixels, not " + std::to_string(thickness));
  }
  for (std::size_t k = 0; k < worldPoints.size(); ++k) {
    if (!std::isfinite(worldPoints[k][0]) || !std::isfinite(worldPoints[k][1])) {
      throw InvalidArgument("drawPolyline: point " + std::to_string(k) + " is (" + numberText(worldPoints[k][0]) +
                            ", " + numberText(worldPoints[k][1]) + "), not finite");
    }
  }
  if (worldPoints.size() == 1) {
    const auto p = pixelOf(worldPoints[0]);
    drawSegment(p, p, colour, thickness);
    return;
  }
  for (std::size_t k = 0; k + 1 < worldPoints.size(); ++k) {
    drawSegment(pixelOf(worldPoints[k]), pixelOf(worldPoints[k + 1]), colour, thickness);
  }
}

void Figure::drawMarker(std::array<double, 2> world, Rgb colour, int radius) {
  if (!std::isfinite(world[0]) || !std::isfinite(world[1])) {
    throw InvalidArgument("drawMarker needs a finite point, not (" + numberText(world[0]) + ", " +
                          numberText(world[1]) + ")");
  }
  if (radius < 0) throw InvalidArgument("drawMarker needs a radius >= 0, not " + std::to_string(radius));
  const auto c = pixelOf(world);
  if (!std::isfinite(c[0]) || !std::isfinite(c[1])) return;
  const double r = radius;
  const double xLo = std::max(0.0, std::floor(c[0] - r));
  const double xHi = std::min(image_.width - 1.0, std::floor(c[0] + r));
  const double yLo = std::max(0.0, std::floor(c[1] - r));
  const double yHi = std::min(image_.height - 1.0, std::floor(c[1] + r));
  if (xLo > xHi || yLo > yHi) return;
  const auto cx = static_cast<std::int64_t>(std::floor(c[0]));
  const auto cy = static_cast<std::int64_t>(std::floor(c[1]));
  for (auto y = static_cast<std::int64_t>(yLo); y <= static_cast<std::int64_t>(yHi); ++y) {
    for (auto x = static_cast<std::int64_t>(xLo); x <= static_cast<std::int64_t>(xHi); ++x) {
      const double ex = static_cast<double>(x) + 0.5 - c[0];
      const double ey = static_cast<double>(y) + 0.5 - c[1];
      if (ex * ex + ey * ey <= r * r || (x == cx && y == cy)) put(x, y, colour);
    }
  }
}

Rgb Figure::pixelAt(int x, int y) const {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) {
    throw InvalidArgument("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                          std::to_string(image_.width) + "x" + std::to_string(image_.height) + " figure");
  }
  const std::size_t o = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + x) * 3;
  return {image_.pixels[o], image_.pixels[o + 1], image_.pixels[o + 2]};
}

void Figure::save(const std::string& path) const { writePng(path, image_); }

}  // namespace eikon::apps
