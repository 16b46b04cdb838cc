// The paper-style figure renderer: geometry, layers and clipping.

#include "figure.hpp"
#include "png_image.hpp"

#include <png.h>

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

using eikon::apps::Figure;
using eikon::apps::Rgb;
namespace colours = eikon::apps::colours;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The world point whose continuous pixel coordinates are (px, py), worked out
// independently of Figure::pixelOf from the documented frame.
std::array<double, 2> worldOf(const Figure& f, double ox, double oy, double sx, double sy, double px, double py) {
  const double ppc = f.pixelsPerCell();
  return {ox + (px / ppc - 0.5) * sx, oy + (static_cast<double>(f.cols()) - 0.5 - py / ppc) * sy};
}

// The one colour of cell (i, j)'s pixel block; fails the test if it is mixed.
Rgb blockColour(const Figure& f, std::int64_t i, std::int64_t j) {
  const int ppc = f.pixelsPerCell();
  const int x0 = static_cast<int>(i) * ppc;
  const int y0 = static_cast<int>(f.cols() - 1 - j) * ppc;
  const Rgb first = f.pixelAt(x0, y0);
  for (int y = y0; y < y0 + ppc; ++y) {
    for (int x = x0; x < x0 + ppc; ++x) {
      INFO("cell (" << i << ", " << j << ") pixel (" << x << ", " << y << ")");
      REQUIRE(f.pixelAt(x, y) == first);
    }
  }
  return first;
}

// Every pixel of colour c, as (x, y).
std::set<std::array<int, 2>> pixelsOf(const Figure& f, Rgb c) {
  std::set<std::array<int, 2>> out;
  for (int y = 0; y < f.image().height; ++y) {
    for (int x = 0; x < f.image().width; ++x) {
      if (f.pixelAt(x, y) == c) out.insert({x, y});
    }
  }
  return out;
}

std::set<std::array<int, 2>> rowSpan(int y, int x0, int x1) {
  std::set<std::array<int, 2>> out;
  for (int x = x0; x <= x1; ++x) out.insert({x, y});
  return out;
}

bool isGrey(Rgb c) { return c.r == c.g && c.g == c.b; }

}  // namespace

TEST_CASE("figure: pixelOf puts cell (0,0) bottom-left and the last cell top-right", "[apps][figure]") {
  const double ox = 10.0, oy = -5.0, sx = 0.5, sy = 2.0;
  Figure f(4, 3, 5, ox, oy, sx, sy);
  CHECK(f.image().width == 4 * 5);
  CHECK(f.image().height == 3 * 5);

  auto centre = [&](int i, int j) { return std::array<double, 2>{ox + i * sx, oy + j * sy}; };
  // Block of cell (0, 0): x in [0, 5), y in [10, 15) — the bottom-left one.
  CHECK(f.pixelOf(centre(0, 0))[0] == Approx(2.5));
  CHECK(f.pixelOf(centre(0, 0))[1] == Approx(12.5));
  // Block of cell (3, 2): x in [15, 20), y in [0, 5) — the top-right one.
  CHECK(f.pixelOf(centre(3, 2))[0] == Approx(17.5));
  CHECK(f.pixelOf(centre(3, 2))[1] == Approx(2.5));
  // x grows to the right with i, y upwards with j.
  CHECK(f.pixelOf(centre(2, 0))[0] == Approx(12.5));
  CHECK(f.pixelOf(centre(2, 0))[1] == Approx(12.5));
  CHECK(f.pixelOf(centre(0, 1))[0] == Approx(2.5));
  CHECK(f.pixelOf(centre(0, 1))[1] == Approx(7.5));
  // Cell corners land on block corners.
  const auto corner = f.pixelOf({ox - sx / 2, oy - sy / 2});
  CHECK(corner[0] == Approx(0.0).margin(1e-12));
  CHECK(corner[1] == Approx(15.0));

  // drawScalar agrees with pixelOf about where cells are.
  std::vector<double> v(12, 0.0);
  v[0 * 3 + 0] = 1.0;
  v[3 * 3 + 2] = 0.5;
  f.drawScalar(v, 0.0, 1.0);
  CHECK(f.pixelAt(2, 12) == colours::white);
  CHECK(f.pixelAt(2, 2) == colours::black);
  CHECK(f.pixelAt(17, 12) == colours::black);
  CHECK(isGrey(f.pixelAt(17, 2)));
  CHECK(f.pixelAt(17, 2).r >= 127);
  CHECK(f.pixelAt(17, 2).r <= 128);
}

TEST_CASE("figure: drawScalar is black at lo, white at hi, mid-grey halfway and clamps", "[apps][figure]") {
  Figure f(5, 1, 2, 0.0, 0.0, 1.0, 1.0);
  f.drawScalar({2.0, 6.0, 4.0, -3.0, 70.0}, 2.0, 6.0);
  CHECK(blockColour(f, 0, 0) == colours::black);
  CHECK(blockColour(f, 1, 0) == colours::white);
  const Rgb mid = blockColour(f, 2, 0);
  CHECK(isGrey(mid));
  CHECK(mid.r >= 127);
  CHECK(mid.r <= 128);
  CHECK(blockColour(f, 3, 0) == colours::black);
  CHECK(blockColour(f, 4, 0) == colours::white);

  // Monotone in between.
  Figure g(3, 1, 1, 0.0, 0.0, 1.0, 1.0);
  g.drawScalar({0.25, 0.5, 0.75}, 0.0, 1.0);
  CHECK(g.pixelAt(0, 0).r < g.pixelAt(1, 0).r);
  CHECK(g.pixelAt(1, 0).r < g.pixelAt(2, 0).r);
}

TEST_CASE("figure: drawScalar shows +inf and NaN in their own colours", "[apps][figure]") {
  Figure f(4, 1, 3, 0.0, 0.0, 1.0, 1.0);
  f.drawScalar({kInf, kNaN, -kInf, 1.0}, 0.0, 1.0);
  CHECK(blockColour(f, 0, 0) == colours::unreachable);
  CHECK_FALSE(isGrey(colours::unreachable));
  CHECK(blockColour(f, 1, 0) == colours::undefined);
  CHECK_FALSE(isGrey(colours::undefined));
  CHECK_FALSE(colours::undefined == colours::unreachable);
  CHECK(blockColour(f, 2, 0) == colours::black);
  CHECK(blockColour(f, 3, 0) == colours::white);
}

TEST_CASE("figure: drawObstacles paints the masked cells and only those", "[apps][figure]") {
  Figure f(3, 2, 2, 0.0, 0.0, 1.0, 1.0);
  f.drawObstacles({0, 1, 0, 0, 7, 0});  // cells (0, 1) and (2, 0)
  CHECK(blockColour(f, 0, 1) == colours::black);
  CHECK(blockColour(f, 2, 0) == colours::black);
  CHECK(blockColour(f, 0, 0) == colours::white);
  CHECK(blockColour(f, 1, 0) == colours::white);
  CHECK(blockColour(f, 1, 1) == colours::white);
  CHECK(blockColour(f, 2, 1) == colours::white);
  CHECK(pixelsOf(f, colours::black).size() == 8);

  f.drawObstacles({1, 0, 0, 0, 0, 0}, colours::grey);
  CHECK(blockColour(f, 0, 0) == colours::grey);
}

TEST_CASE("figure: drawPolyline of a horizontal segment colours exactly its pixel row", "[apps][figure]") {
  const double ox = 1.0, oy = 2.0, sx = 0.5, sy = 0.25;
  auto centre = [&](int i, int j) { return std::array<double, 2>{ox + i * sx, oy + j * sy}; };

  SECTION("thin, both directions") {
    for (bool reversed : {false, true}) {
      Figure f(5, 3, 5, ox, oy, sx, sy);
      std::vector<std::array<double, 2>> line{centre(1, 1), centre(3, 1)};  // pixels (7.5, 7.5) .. (17.5, 7.5)
      if (reversed) std::swap(line[0], line[1]);
      f.drawPolyline(line, colours::red);
      CHECK(pixelsOf(f, colours::red) == rowSpan(7, 7, 17));
      CHECK(pixelsOf(f, colours::white).size() == 25u * 15u - 11u);
    }
  }
  SECTION("a square pen of 3") {
    Figure f(5, 3, 5, ox, oy, sx, sy);
    f.drawPolyline({centre(1, 1), centre(3, 1)}, colours::red, 3);
    std::set<std::array<int, 2>> expected;
    for (int y = 6; y <= 8; ++y) expected.merge(rowSpan(y, 6, 18));
    CHECK(pixelsOf(f, colours::red) == expected);
  }
  SECTION("vertical and diagonal segments, and a single point") {
    Figure f(5, 3, 5, ox, oy, sx, sy);
    f.drawPolyline({worldOf(f, ox, oy, sx, sy, 2.5, 2.5), worldOf(f, ox, oy, sx, sy, 12.5, 12.5)}, colours::blue);
    std::set<std::array<int, 2>> diagonal;
    for (int k = 2; k <= 12; ++k) diagonal.insert({k, k});
    CHECK(pixelsOf(f, colours::blue) == diagonal);

    f.drawPolyline({worldOf(f, ox, oy, sx, sy, 20.5, 1.5), worldOf(f, ox, oy, sx, sy, 20.5, 9.5)}, colours::green);
    std::set<std::array<int, 2>> vertical;
    for (int y = 1; y <= 9; ++y) vertical.insert({20, y});
    CHECK(pixelsOf(f, colours::green) == vertical);

    f.drawPolyline({worldOf(f, ox, oy, sx, sy, 4.5, 13.5)}, colours::orange);
    CHECK(pixelsOf(f, colours::orange) == rowSpan(13, 4, 4));
  }
  SECTION("a polyline joins its points") {
    Figure f(5, 3, 5, ox, oy, sx, sy);
    f.drawPolyline({centre(0, 0), centre(4, 0), centre(4, 2)}, colours::red);
    std::set<std::array<int, 2>> expected = rowSpan(12, 2, 22);
    for (int y = 2; y <= 12; ++y) expected.insert({22, y});
    CHECK(pixelsOf(f, colours::red) == expected);
  }
}

TEST_CASE("figure: lines partly or wholly outside the image colour only in-image pixels", "[apps][figure]") {
  Figure f(5, 3, 5, 0.0, 0.0, 1.0, 1.0);  // 25 x 15 pixels; cell (i, j) centre at world (i, j)

  SECTION("entering from the left") {
    f.drawPolyline({{-100.0, 1.0}, {2.0, 1.0}}, colours::red);
    CHECK(pixelsOf(f, colours::red) == rowSpan(7, 0, 12));
  }
  SECTION("leaving far to the right") {
    f.drawPolyline({{2.0, 1.0}, {1e6, 1.0}}, colours::red);
    CHECK(pixelsOf(f, colours::red) == rowSpan(7, 12, 24));
  }
  SECTION("crossing the whole image from absurdly far away") {
    f.drawPolyline({{-1e300, 1.0}, {1e300, 1.0}}, colours::red);
    CHECK(pixelsOf(f, colours::red) == rowSpan(7, 0, 24));
    f.drawPolyline({{-1e308, -1e308}, {1e308, 1e308}}, colours::blue);  // pixel coordinates overflow
  }
  SECTION("entirely outside") {
    f.drawPolyline({{-10.0, 50.0}, {30.0, 50.0}, {30.0, -50.0}}, colours::red);
    CHECK(pixelsOf(f, colours::red).empty());
  }
  SECTION("a diagonal through a corner") {
    // From pixel (-10.5, 15.5) to (15.5, -10.5): touches only (0..4, 4..0) inside.
    f.drawPolyline({worldOf(f, 0, 0, 1, 1, -10.5, 15.5), worldOf(f, 0, 0, 1, 1, 15.5, -10.5)}, colours::red);
    std::set<std::array<int, 2>> expected;
    for (int k = 0; k <= 4; ++k) expected.insert({k, 4 - k});
    CHECK(pixelsOf(f, colours::red) == expected);
  }
  SECTION("a thick pen hugging the border") {
    f.drawPolyline({{-3.0, -0.5}, {10.0, -0.5}}, colours::red, 5);  // along the bottom edge, y = 15
    std::set<std::array<int, 2>> expected;
    for (int y = 13; y <= 14; ++y) expected.merge(rowSpan(y, 0, 24));
    CHECK(pixelsOf(f, colours::red) == expected);
  }
}

TEST_CASE("figure: drawContours of a field linear in x draws one vertical line per level", "[apps][figure]") {
  const std::int64_t rows = 10, cols = 4;
  std::vector<double> vx(rows * cols), vy(rows * cols);
  for (std::int64_t i = 0; i < rows; ++i) {
    for (std::int64_t j = 0; j < cols; ++j) {
      vx[i * cols + j] = static_cast<double>(i);
      vy[i * cols + j] = 3.0 * static_cast<double>(j);
    }
  }
  for (int levels : {1, 2, 3, 4, 6, 9}) {
    INFO("levels = " << levels);
    Figure f(rows, cols, 5, 0.0, 0.0, 1.0, 1.0);
    f.drawContours(vx, levels, colours::blue);
    const auto marked = pixelsOf(f, colours::blue);
    std::set<int> columns;
    for (const auto& p : marked) columns.insert(p[0]);
    // Whole columns only: vertical lines.
    CHECK(marked.size() == columns.size() * static_cast<std::size_t>(f.image().height));
    CHECK(static_cast<int>(columns.size()) >= levels - 1);
    CHECK(static_cast<int>(columns.size()) <= levels + 1);
    // Lines sit near the level values min + k * (max - min) / (levels + 1).
    int k = 1;
    for (int x : columns) {
      const double atLine = (x + 0.5) / 5.0 - 0.5;
      CHECK(std::abs(atLine - 9.0 * k / (levels + 1)) <= 0.2 + 1e-9);
      ++k;
    }
  }
  SECTION("a field linear in y draws horizontal lines") {
    Figure f(rows, cols, 5, 0.0, 0.0, 1.0, 1.0);
    f.drawContours(vy, 3, colours::blue);
    const auto marked = pixelsOf(f, colours::blue);
    std::set<int> lines;
    for (const auto& p : marked) lines.insert(p[1]);
    CHECK(marked.size() == lines.size() * static_cast<std::size_t>(f.image().width));
    CHECK(lines.size() >= 2);
    CHECK(lines.size() <= 4);
  }
}

TEST_CASE("figure: drawContours ignores non-finite values and constant fields", "[apps][figure]") {
  const std::int64_t rows = 10, cols = 4;
  std::vector<double> v(rows * cols);
  for (std::int64_t i = 0; i < rows; ++i) {
    for (std::int64_t j = 0; j < cols; ++j) v[i * cols + j] = static_cast<double>(i);
  }
  for (std::int64_t j = 0; j < cols; ++j) v[9 * cols + j] = kInf;  // the last column of cells unreachable
  v[0] = kNaN;
  Figure f(rows, cols, 3, 0.0, 0.0, 1.0, 1.0);
  f.drawContours(v, 3, colours::blue);  // finite range 0 .. 8
  const auto marked = pixelsOf(f, colours::blue);
  CHECK_FALSE(marked.empty());
  for (const auto& p : marked) {
    CHECK(p[0] < 8 * 3 + 1);  // nothing drawn from the +kInf cells
  }

  Figure g(rows, cols, 3, 0.0, 0.0, 1.0, 1.0);
  g.drawContours(std::vector<double>(rows * cols, 4.0), 5, colours::blue);
  g.drawContours(std::vector<double>(rows * cols, kInf), 5, colours::blue);
  CHECK(pixelsOf(g, colours::blue).empty());
}

TEST_CASE("figure: drawMarker fills a disc around the centre pixel", "[apps][figure]") {
  Figure f(5, 5, 5, 0.0, 0.0, 1.0, 1.0);  // 25 x 25 pixels
  f.drawMarker({2.0, 2.0}, colours::green, 3);  // centre pixel (12, 12)
  CHECK(f.pixelAt(12, 12) == colours::green);
  CHECK(f.pixelAt(15, 12) == colours::green);  // centre distance 3
  CHECK(f.pixelAt(16, 12) == colours::white);
  CHECK(f.pixelAt(12, 9) == colours::green);
  CHECK(f.pixelAt(12, 8) == colours::white);
  CHECK(f.pixelAt(14, 14) == colours::green);  // distance 2.83
  CHECK(f.pixelAt(15, 15) == colours::white);  // distance 4.24
  const auto disc = pixelsOf(f, colours::green);
  CHECK(disc.size() == 29u);  // lattice points within radius 3
  for (const auto& p : disc) CHECK((p[0] - 12) * (p[0] - 12) + (p[1] - 12) * (p[1] - 12) <= 9);

  SECTION("radius 0 is one pixel") {
    f.drawMarker({0.0, 4.0}, colours::red, 0);
    CHECK(pixelsOf(f, colours::red) == rowSpan(2, 2, 2));
    f.drawMarker({0.13, 3.9}, colours::blue, 0);  // off the pixel centre
    CHECK(pixelsOf(f, colours::blue).size() == 1u);
  }
  SECTION("clipped at the border and far away") {
    f.drawMarker({0.0, 0.0}, colours::red, 40);
    CHECK(f.pixelAt(0, 24) == colours::red);
    CHECK(f.pixelAt(24, 0) == colours::red);
    f.drawMarker({1e200, -1e200}, colours::blue, 5);
    CHECK(pixelsOf(f, colours::blue).empty());
  }
}

TEST_CASE("figure: bad construction arguments throw InvalidArgument", "[apps][figure]") {
  using eikon::InvalidArgument;
  CHECK_THROWS_AS(Figure(0, 3, 2, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, -1, 2, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 0, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, -4, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, 0, 0, 0, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, 0, 0, 1, -1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, 0, 0, kNaN, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, 0, 0, 1, kInf), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, kInf, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 3, 2, 0, kNaN, 1, 1), InvalidArgument);
  // Beyond PNG's side limit, directly or through the scale, without overflow.
  CHECK_THROWS_AS(Figure(eikon::apps::maxPngSide + 1, 3, 1, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(3, 600000, 2, 0, 0, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(Figure(std::numeric_limits<std::int64_t>::max(), 3, 1000, 0, 0, 1, 1), InvalidArgument);
  CHECK_NOTHROW(Figure(1, 1, 1, -5, 7, 1e-9, 1e9));
}

TEST_CASE("figure: drawing calls reject malformed input", "[apps][figure]") {
  using eikon::InvalidArgument;
  Figure f(3, 2, 2, 0, 0, 1, 1);
  CHECK_THROWS_AS(f.drawScalar(std::vector<double>(5, 0.0), 0, 1), InvalidArgument);
  CHECK_THROWS_AS(f.drawScalar(std::vector<double>(6, 0.0), 1, 1), InvalidArgument);
  CHECK_THROWS_AS(f.drawScalar(std::vector<double>(6, 0.0), 2, 1), InvalidArgument);
  CHECK_THROWS_AS(f.drawScalar(std::vector<double>(6, 0.0), 0, kInf), InvalidArgument);
  CHECK_THROWS_AS(f.drawObstacles(std::vector<std::uint8_t>(7, 0)), InvalidArgument);
  CHECK_THROWS_AS(f.drawContours(std::vector<double>(5, 0.0), 3, colours::red), InvalidArgument);
  CHECK_THROWS_AS(f.drawContours(std::vector<double>(6, 0.0), 0, colours::red), InvalidArgument);
  CHECK_THROWS_AS(f.drawPolyline({{0, 0}, {1, 1}}, colours::red, 0), InvalidArgument);
  CHECK_THROWS_AS(f.drawPolyline({{0, 0}, {1, 1}}, colours::red, 7), InvalidArgument);  // image is 6 x 4
  CHECK_THROWS_AS(f.drawPolyline({{0, 0}, {kNaN, 1}}, colours::red), InvalidArgument);
  CHECK_THROWS_AS(f.drawMarker({kInf, 0}, colours::red, 1), InvalidArgument);
  CHECK_THROWS_AS(f.drawMarker({0, 0}, colours::red, -1), InvalidArgument);
  CHECK_THROWS_AS(f.pixelAt(6, 0), InvalidArgument);
  CHECK_THROWS_AS(f.pixelAt(0, -1), InvalidArgument);
  // Nothing was drawn by the rejected calls.
  CHECK(pixelsOf(f, colours::white).size() == 24u);
  CHECK_NOTHROW(f.drawPolyline({}, colours::red));
}

TEST_CASE("figure: save writes a PNG of the picture", "[apps][figure]") {
  const auto dir = std::filesystem::temp_directory_path() / ("eikon-figure-tests-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "figure.png";
  Figure f(4, 3, 2, 0, 0, 1, 1);
  f.drawMarker({1, 1}, colours::red, 1);
  f.save(path.string());
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(bytes.size() > 8);
  CHECK(bytes.substr(1, 3) == "PNG");
  CHECK_THROWS_AS(f.save((dir / "missing" / "figure.png").string()), eikon::IoError);
  std::filesystem::remove_all(dir);
}

namespace {

// A PNG written byte by byte (CRCs included), independent of libpng.
std::uint32_t pngCrc(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string bigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
  return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data + bigEndian(pngCrc(type + data));
}

}  // namespace

TEST_CASE("readPngGrey rejects a header claiming more pixels than the file can hold", "[apps][png][errors]") {
  // Found by tests/fuzz/fuzz_png's corpus: libpng accepts up to 10^6 pixels a side, and the
  // reader allocated width x height bytes (here 10^12) before reading a row: std::bad_alloc.
  const auto path = std::filesystem::temp_directory_path() / ("eikon-png-" + std::to_string(::getpid()) + ".png");
  const std::string ihdr = bigEndian(1000000) + bigEndian(1000000) + std::string("\x08\x00\x00\x00\x00", 5);
  // A zlib stream of one empty stored block.
  const std::string idat("\x78\x01\x01\x00\x00\xff\xff\x00\x00\x00\x01", 11);
  std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) +
                                               pngChunk("IDAT", idat) + pngChunk("IEND", "");
  CHECK_THROWS_WITH(eikon::apps::readPngGrey(path.string()),
                    Catch::Contains("claims 1000000x1000000 pixels, more than its 68 bytes can hold"));
  std::filesystem::remove(path);
}

// A fully transparent map read as all obstacles (alpha was composited onto
// black). Transparent is empty space: composited onto white.
TEST_CASE("readPngGrey composites alpha onto white: transparent pixels are free", "[apps][png]") {
  const auto path = std::filesystem::temp_directory_path() / ("eikon-alpha-" + std::to_string(::getpid()) + ".png");
  // 3 pixels of black: transparent, half opaque, opaque.
  const std::uint8_t rgba[] = {0, 0, 0, 0, 0, 0, 0, 128, 0, 0, 0, 255};
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 3;
  image.height = 1;
  image.format = PNG_FORMAT_RGBA;
  REQUIRE(png_image_write_to_file(&image, path.c_str(), 0, rgba, 0, nullptr) != 0);
  const auto grey = eikon::apps::readPngGrey(path.string());
  std::filesystem::remove(path);
  REQUIRE(grey.pixels.size() == 3);
  CHECK(grey.pixels[0] == 255);  // free
  CHECK(grey.pixels[1] > 100);   // half: near the 128 threshold, in linear light above it
  CHECK(grey.pixels[2] == 0);    // occupied
}
