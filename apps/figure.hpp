#pragma once
// 2-D figures in the style of the Fast Marching Learning paper (Gómez et al.
// 2017, Figs. 3, 4 and 11): a velocity map in grey, arrival-time contours,
// demonstration curves, reproduction streamlines, start and goal markers and
// obstacles, layered onto one RGB picture and written as PNG.

#include "png_image.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace eikon::apps {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

/// A few named colours for figures.
namespace colours {
inline constexpr Rgb black{0, 0, 0};
inline constexpr Rgb white{255, 255, 255};
inline constexpr Rgb grey{128, 128, 128};
inline constexpr Rgb red{220, 30, 30};
inline constexpr Rgb green{30, 170, 60};
inline constexpr Rgb blue{40, 80, 220};
inline constexpr Rgb yellow{240, 200, 20};
inline constexpr Rgb orange{245, 130, 20};
inline constexpr Rgb cyan{20, 190, 210};
inline constexpr Rgb magenta{210, 40, 200};
/// drawScalar's colour for +inf (an unreachable cell).
inline constexpr Rgb unreachable{128, 0, 0};
/// drawScalar's colour for NaN.
inline constexpr Rgb undefined{96, 0, 128};
}  // namespace colours

/// A picture of a 2-D field frame that layers are drawn onto in call order
/// (later layers paint over earlier ones). The background starts white.
///
/// Orientation is the usual plot one: axis 0 (x, cell index i) runs to the
/// right, axis 1 (y, cell index j) upwards, so cell (0, 0) is the bottom-left
/// block of pixelsPerCell x pixelsPerCell pixels and image row 0 shows the
/// largest j. The image is rows * pixelsPerCell pixels wide and
/// cols * pixelsPerCell pixels high. Fields are indexed values[i * cols + j].
class Figure {
 public:
  /// The world point of cell (i, j)'s centre is
  /// (originX + i * spacingX, originY + j * spacingY). Throws
  /// eikon::InvalidArgument for non-positive rows, cols or pixelsPerCell,
  /// non-finite origins, non-positive or non-finite spacings and pictures
  /// beyond PNG's limits (checkPngSize); eikon::ResourceError when the
  /// picture does not fit in memory.
  Figure(std::int64_t rows, std::int64_t cols, int pixelsPerCell, double originX, double originY, double spacingX,
         double spacingY);

  std::int64_t rows() const { return rows_; }
  std::int64_t cols() const { return cols_; }
  int pixelsPerCell() const { return pixelsPerCell_; }

  /// Continuous pixel coordinates of a world point: x to the right, y
  /// downwards, pixel (x, y) covering [x, x + 1) x [y, y + 1), so the centre
  /// of cell (i, j) maps to ((i + 0.5) * ppc, (cols - j - 0.5) * ppc).
  std::array<double, 2> pixelOf(std::array<double, 2> world) const;

  /// Paints every cell grey, linear from black at @p lo to white at @p hi and
  /// clamped outside; +inf is colours::unreachable, NaN colours::undefined and
  /// -inf black. Throws eikon::InvalidArgument unless values has rows * cols
  /// entries and lo < hi are finite.
  void drawScalar(const std::vector<double>& values, double lo, double hi);

  /// Paints the cells whose mask entry is non-zero in @p colour. Throws
  /// eikon::InvalidArgument unless mask has rows * cols entries.
  void drawObstacles(const std::vector<std::uint8_t>& mask, Rgb colour = colours::black);

  /// Iso-lines of a scalar field (e.g. arrival time) at @p levels equally
  /// spaced values strictly between its finite minimum and maximum
  /// (min + k * step, k = 1..levels, step = (max - min) / (levels + 1)).
  /// The field is bilinearly interpolated at each pixel centre; a pixel is
  /// marked when its level index floor((v - min) / step) differs from that of
  /// its right or lower neighbour. Non-finite values are ignored (pixels that
  /// depend on them are never marked). Draws nothing for a constant field.
  /// Throws eikon::InvalidArgument unless values has rows * cols entries and
  /// levels >= 1.
  void drawContours(const std::vector<double>& values, int levels, Rgb colour);

  /// A polyline through world points (one point draws a dot), clipped to the
  /// image. Each segment is rasterised by DDA along its major axis: for every
  /// pixel column (row, when steep) it spans, the pixel it crosses at that
  /// column's centre, so each end lands on the pixel holding it; a square pen
  /// of @p thickness pixels (offsets -(t-1)/2 .. t/2) is stamped there.
  /// Throws eikon::InvalidArgument for non-finite points or a thickness
  /// outside 1 .. the image's larger side. Segments whose pixel coordinates
  /// overflow double range are skipped.
  void drawPolyline(const std::vector<std::array<double, 2>>& worldPoints, Rgb colour, int thickness = 1);

  /// A filled disc of @p radius pixels centred on @p world (pixels whose
  /// centre lies within the radius, plus the pixel holding the centre),
  /// clipped to the image. Throws eikon::InvalidArgument for a non-finite
  /// point or a negative radius.
  void drawMarker(std::array<double, 2> world, Rgb colour, int radius);

  const RgbImage& image() const { return image_; }

  /// The colour of pixel (x, y); throws eikon::InvalidArgument outside the image.
  Rgb pixelAt(int x, int y) const;

  /// Writes the picture to exactly @p path (writePng; eikon::IoError on failure).
  void save(const std::string& path) const;

 private:
  void checkFieldSize(std::size_t size, const char* what) const;
  void fillCell(std::int64_t i, std::int64_t j, Rgb colour);
  void put(std::int64_t x, std::int64_t y, Rgb colour);
  void stamp(std::int64_t x, std::int64_t y, int thickness, Rgb colour);
  void drawSegment(std::array<double, 2> a, std::array<double, 2> b, Rgb colour, int thickness);

  std::int64_t rows_;
  std::int64_t cols_;
  int pixelsPerCell_;
  double originX_;
  double originY_;
  double spacingX_;
  double spacingY_;
  RgbImage image_;
};

}  // namespace eikon::apps
