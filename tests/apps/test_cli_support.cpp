// The command line's file formats and value parsers, tested directly.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fml_io.hpp"
#include "npy_io.hpp"
#include "speed_spec.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratchDir() {
  auto dir = std::filesystem::temp_directory_path() / ("eikon-tests-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// A .npy written byte by byte, as NumPy does, independent of the code under test.
void writeRawNpy(const std::filesystem::path& path, const std::string& descr, bool fortran,
                 const std::string& shape, const void* data, std::size_t bytes) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t len = static_cast<std::uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff));
  out.put(static_cast<char>(len >> 8));
  out << header;
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

}  // namespace

TEST_CASE("Grid, cell and spacing syntaxes parse and name their errors", "[apps][parse]") {
  CHECK(apps::parseShape("1001x1001") == std::vector<std::int64_t>{1001, 1001});
  CHECK(apps::parseShape("4x5x6x7").size() == 4);
  CHECK_THROWS_WITH(apps::parseShape("1001"), Contains("2 to 4 extents"));
  CHECK_THROWS_WITH(apps::parseShape("2x2x2x2x2"), Contains("2 to 4 extents"));
  CHECK_THROWS_WITH(apps::parseShape("10x0"), Contains("extent below 1"));
  CHECK_THROWS_WITH(apps::parseShape("10xa"), Contains("'a' is not an integer"));
  CHECK(apps::parseCell("3,4", 2, "--source") == std::vector<std::int64_t>{3, 4});
  CHECK_THROWS_WITH(apps::parseCell("3,4", 3, "--source"), Contains("--source '3,4' has 2 coordinates; the grid has 3"));
  CHECK_THROWS_WITH(apps::parseCell("3,x", 2, "--source"), Contains("not an integer"));
  CHECK(apps::parseSpacing("0.5", 3) == std::vector<double>{0.5, 0.5, 0.5});
  CHECK(apps::parseSpacing("1,2", 2) == std::vector<double>{1, 2});
  CHECK_THROWS_WITH(apps::parseSpacing("1,2", 3), Contains("must give 1 or 3 values"));
  CHECK_THROWS_WITH(apps::parseSpacing("-1", 2), Contains("finite and positive"));
}

TEST_CASE(".npy files round-trip and float32 or Fortran-order files read as C-order doubles", "[apps][npy]") {
  const auto dir = scratchDir();
  const std::vector<double> values{1, 2, 3, 4, 5, 6};
  apps::writeNpy((dir / "a.npy").string(), {2, 3}, values.data());
  const auto back = apps::readNpy((dir / "a.npy").string());
  CHECK(back.shape == std::vector<std::int64_t>{2, 3});
  CHECK(back.values == values);
  // The bytes NumPy expects: magic, version 1.0, a dict naming float64, C order, the shape.
  std::ifstream raw(dir / "a.npy", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  CHECK(bytes.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t headerLength = static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  const std::string header = bytes.substr(10, headerLength);
  CHECK_THAT(header, Contains("'descr': '<f8'") && Contains("'fortran_order': False") && Contains("'shape': (2, 3)"));
  CHECK((10 + headerLength) % 16 == 0);
  CHECK(bytes.size() == 10 + headerLength + 6 * sizeof(double));

  const float f32[6] = {1.5f, 2, 3, 4, 5, 6};
  writeRawNpy(dir / "f.npy", "<f4", false, "(3, 2)", f32, sizeof f32);
  const auto f = apps::readNpy((dir / "f.npy").string());
  CHECK(f.shape == std::vector<std::int64_t>{3, 2});
  CHECK(f.values[0] == 1.5);
  // Fortran order: memory holds column 0 first; element (0, 1) is memory[2].
  const double fortran[6] = {1, 2, 3, 4, 5, 6};
  writeRawNpy(dir / "fo.npy", "<f8", true, "(2, 3)", fortran, sizeof fortran);
  const auto fo = apps::readNpy((dir / "fo.npy").string());
  CHECK(fo.values == std::vector<double>{1, 3, 5, 2, 4, 6});

  const std::int32_t ints[2] = {1, 2};
  writeRawNpy(dir / "i.npy", "<i4", false, "(2,)", ints, sizeof ints);
  CHECK_THROWS_WITH(apps::readNpy((dir / "i.npy").string()), Contains("dtype <i4; expected float32 or float64"));
  writeRawNpy(dir / "short.npy", "<f8", false, "(100,)", fortran, sizeof fortran);
  CHECK_THROWS_WITH(apps::readNpy((dir / "short.npy").string()), Contains("truncated"));
  std::ofstream(dir / "junk.npy") << "not numpy";
  CHECK_THROWS_AS(apps::readNpy((dir / "junk.npy").string()), IoError);
  CHECK_THROWS_WITH(apps::readNpy((dir / "missing.npy").string()), Contains("cannot open"));
  CHECK_THROWS_AS(apps::writeNpy((dir / "no/such/dir/x.npy").string(), {2, 3}, values.data()), IoError);
  std::filesystem::remove_all(dir);
}

TEST_CASE(".npy headers claiming more than the file holds are rejected before anything is allocated", "[apps][npy][errors]") {
  // Inputs found by tests/fuzz/fuzz_npy (xtensor's reader trusted the header).
  const auto dir = scratchDir();
  const double two[2] = {1, 2};
  // Version 2.0 with a 4-byte header length of 829 MB in a 200-byte file: xnpy allocated and copied it.
  {
    std::ofstream out(dir / "long_header.npy", std::ios::binary);
    out.write("\x93NUMPY\x02\x00\x74\x53\x74\x31", 12);
    out << "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }\n";
    out.write(reinterpret_cast<const char*>(two), sizeof two);
  }
  CHECK_THROWS_WITH(apps::readNpy((dir / "long_header.npy").string()),
                    Contains("long_header.npy") && Contains("header claims 829707124 bytes, more than the file holds"));
  // 2^62 x 4 float64 is 2^67 bytes, 0 modulo 2^64: xnpy allocated nothing and then read the shape's worth.
  writeRawNpy(dir / "wrap.npy", "<f8", false, "(4611686018427387904, 4)", two, sizeof two);
  CHECK_THROWS_WITH(apps::readNpy((dir / "wrap.npy").string()), Contains("truncated") && Contains("4611686018427387904x4"));
  writeRawNpy(dir / "huge.npy", "<f4", false, "(100000, 100000)", two, sizeof two);
  CHECK_THROWS_WITH(apps::readNpy((dir / "huge.npy").string()), Contains("truncated"));
  // A negative extent wrapped to 2^64 - 1.
  writeRawNpy(dir / "negative.npy", "<f8", false, "(-1,)", two, sizeof two);
  CHECK_THROWS_WITH(apps::readNpy((dir / "negative.npy").string()), Contains("non-negative integers"));
  // An empty header: xnpy read header.back() of an empty string.
  {
    std::ofstream out(dir / "empty_header.npy", std::ios::binary);
    out.write("\x93NUMPY\x01\x00\x00\x00", 10);
  }
  CHECK_THROWS_AS(apps::readNpy((dir / "empty_header.npy").string()), IoError);
  // Still read: keys in any order, version 3.0, a 0-d array, an empty one.
  writeRawNpy(dir / "scalar.npy", "<f8", false, "()", two, sizeof(double));
  CHECK(apps::readNpy((dir / "scalar.npy").string()).values == std::vector<double>{1});
  writeRawNpy(dir / "empty.npy", "<f8", false, "(0, 3)", two, 0);
  CHECK(apps::readNpy((dir / "empty.npy").string()).shape == std::vector<std::int64_t>{0, 3});
  {
    std::ofstream out(dir / "v3.npy", std::ios::binary);
    const std::string header = "{'shape': (2,), 'fortran_order': False, 'descr': '<f8'}    \n";
    out.write("\x93NUMPY\x03\x00", 8);
    const char len[4] = {static_cast<char>(header.size()), 0, 0, 0};
    out.write(len, 4);
    out << header;
    out.write(reinterpret_cast<const char*>(two), sizeof two);
  }
  CHECK(apps::readNpy((dir / "v3.npy").string()).values == std::vector<double>{1, 2});
  // Fortran order in three dimensions: element (i, j, k) is memory[i + 2 j + 6 k].
  std::vector<double> f3(24);
  for (std::size_t k = 0; k < f3.size(); ++k) f3[k] = static_cast<double>(k);
  writeRawNpy(dir / "f3.npy", "<f8", true, "(2, 3, 4)", f3.data(), f3.size() * sizeof(double));
  const auto c3 = apps::readNpy((dir / "f3.npy").string());
  CHECK(c3.values[1] == 6);   // (0, 0, 1)
  CHECK(c3.values[4] == 2);   // (0, 1, 0)
  CHECK(c3.values[12] == 1);  // (1, 0, 0)
  CHECK(c3.values[23] == 23);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Speed specifications build the documented fields", "[apps][speed]") {
  const engine::GridGeometry<2> g({20, 30});
  const auto uniform = apps::makeSpeed<2>("uniform:2.5", g);
  REQUIRE(uniform.uniform);
  CHECK(*uniform.uniform == 2.5);
  CHECK(uniform.grid.at({19, 29}) == 2.5);

  const auto checker = apps::makeSpeed<2>("checker:4:1:10", g);
  CHECK_FALSE(checker.uniform);
  CHECK(checker.grid.at({0, 0}) == 1.0);
  CHECK(checker.grid.at({3, 3}) == 1.0);
  CHECK(checker.grid.at({4, 0}) == 10.0);
  CHECK(checker.grid.at({4, 4}) == 1.0);

  const auto r1 = apps::makeSpeed<2>("random:1:10:7", g);
  const auto r2 = apps::makeSpeed<2>("random:1:10:7", g);
  const auto r3 = apps::makeSpeed<2>("random:1:10:8", g);
  bool same = true, differs = false;
  for (engine::Index i = 0; i < r1.grid.size(); ++i) {
    CHECK(r1.grid[i] >= 1.0);
    CHECK(r1.grid[i] <= 10.0);
    same = same && r1.grid[i] == r2.grid[i];
    differs = differs || r1.grid[i] != r3.grid[i];
  }
  CHECK(same);
  CHECK(differs);

  const auto sine = apps::makeSpeed<2>("sine", g);
  CHECK(sine.grid.at({5, 0}) == Approx(1.0));
  CHECK(sine.grid.at({5, 7}) == Approx(1.0 + 0.5 * std::sin(2 * std::numbers::pi * 5 / 20) * std::sin(2 * std::numbers::pi * 7 / 30)));

  const auto walls = apps::makeSpeed<2>("walls:2", g);
  std::int64_t zeros = 0;
  for (double v : walls.grid.values()) zeros += v == 0.0;
  CHECK(zeros == 2 * (20 - 20 / 8));
  CHECK(walls.grid.at({19, 10}) == 1.0);  // wall 1 at column 10 has its gap at the end of axis 0
  CHECK(walls.grid.at({0, 10}) == 0.0);
  CHECK(walls.grid.at({0, 20}) == 1.0);   // wall 2 at column 20 has it at the start

  CHECK_THROWS_WITH(apps::makeSpeed<2>("checker:0:1:2", g), Contains("period must be at least 1"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("checker:4:1", g), Contains("checker:PERIOD:LOW:HIGH"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("random:5:1:0", g), Contains("LOW must not exceed HIGH"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("walls:40", g), Contains("at most 14 walls fit across axis 1"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("random:0:inf:1", g), Contains("needs finite LOW and HIGH"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("bogus", g), Contains("unknown --speed 'bogus'"));
}

TEST_CASE("A speed file must have the grid's shape", "[apps][speed][errors]") {
  const auto dir = scratchDir();
  const std::vector<double> values(6, 1.0);
  apps::writeNpy((dir / "s.npy").string(), {2, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeSpeed<2>((dir / "s.npy").string(), engine::GridGeometry<2>({3, 2})),
                    Contains("has shape 2x3 but the grid is 3x2"));
  const auto ok = apps::makeSpeed<2>((dir / "s.npy").string(), engine::GridGeometry<2>({2, 3}));
  CHECK(ok.grid.at({1, 2}) == 1.0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("A maze corridor too wide for the grid is refused without overflowing", "[apps][speed][errors]") {
  // Found by tests/fuzz/fuzz_speed_spec: 2 * corridor overflowed int64 (UBSan) before the size check.
  const engine::GridGeometry<2> g({24, 20});
  CHECK_THROWS_WITH(apps::makeSpeed<2>("maze:9223372036854775807:7", g),
                    Contains("fewer than 2x2 maze rooms of pitch 2x9223372036854775807"));
  CHECK_THROWS_WITH(apps::makeSpeed<2>("maze:6:7", g), Contains("fewer than 2x2 maze rooms of pitch 2x6"));
  CHECK(apps::makeSpeed<2>("maze:5:7", g).grid.at({2, 2}) == 1.0);
}

TEST_CASE("eikon solve reports an enclosed region as unreachable and writes +inf there", "[apps][solve]") {
  const auto dir = scratchDir();
  // A 12x12 speed field with a ring of obstacles around the 4x4 block [4, 7]^2.
  std::vector<double> speed(144, 1.0);
  for (int k = 3; k <= 8; ++k) speed[3 * 12 + k] = speed[8 * 12 + k] = speed[k * 12 + 3] = speed[k * 12 + 8] = 0.0;
  apps::writeNpy((dir / "ring.npy").string(), {12, 12}, speed.data());
  apps::SolveArgs args;
  args.grid = "12x12";
  args.speed = (dir / "ring.npy").string();
  args.sources = {"0,0"};
  args.out = (dir / "t.npy").string();
  args.json = true;
  CHECK(apps::runSolve(args) == 0);
  const auto t = apps::readNpy(args.out);
  CHECK(std::isinf(t.values[5 * 12 + 5]));  // inside the ring
  CHECK(std::isinf(t.values[3 * 12 + 3]));  // an obstacle
  CHECK(std::isfinite(t.values[11 * 12 + 11]));
  std::filesystem::remove_all(dir);
}

TEST_CASE("eikon solve writes the arrival field it reports", "[apps][solve]") {
  const auto dir = scratchDir();
  apps::SolveArgs args;
  args.grid = "21x31";
  args.spacing = "0.5";
  args.sources = {"10,15"};
  args.out = (dir / "t.npy").string();
  args.png = (dir / "t.png").string();
  args.json = true;
  CHECK(apps::runSolve(args) == 0);
  const auto t = apps::readNpy(args.out);
  CHECK(t.shape == std::vector<std::int64_t>{21, 31});
  CHECK(t.values[10 * 31 + 15] == 0.0);
  CHECK(t.values[10 * 31 + 16] == Approx(0.5));  // one cell along axis 1 at h = 0.5
  CHECK(t.values[0 * 31 + 15] == Approx(5.0));   // ten cells along axis 0
  CHECK(std::filesystem::file_size(args.png) > 100);
  std::filesystem::remove_all(dir);
}

namespace {

// A model directory holding only model.json: the loader's checks come before any field is read.
std::string modelDir(const std::string& json) {
  const auto dir = scratchDir() / "model";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "model.json") << json;
  return dir.string();
}

std::string modelJson(const std::string& grid, const std::string& extra = "") {
  return R"({"format": "eikon-fml-model", "version": 1, "dims": 2, "tiled": false, "grid": )" + grid +
         R"(, "spacing": [1, 1], "origin": [0, 0], "goal": [0, 0])" + extra + "}";
}

}  // namespace

// Inputs found by tests/fuzz/fuzz_model: each must end in an eikon::Error naming the file.
TEST_CASE("A model directory's model.json is checked before it is used", "[apps][fml_io][errors]") {
  using Dense2 = engine::DenseGrid<double, 2>;
  // A grid extent beyond int64 was cast to an integer (undefined behaviour).
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(modelJson("[3, 3.5e101]"))),
                    Contains("model.json field 'grid' must hold integers, not 3.5e+101"));
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(modelJson("[3, 2.5]"))),
                    Contains("field 'grid' must hold integers, not 2.5"));
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(modelJson("[-3, 2]"))),
                    Contains("field 'grid' is -3; it must lie in [1, 2147483647]"));
  // Entries of the wrong JSON type escaped as nlohmann::json::type_error.
  const std::string header = R"({"format": "eikon-fml-model", "version": 1, )";
  CHECK_THROWS_WITH(apps::modelTiled(modelDir(header + R"("tiled": 1})")),
                    Contains("model.json field 'tiled' must be true or false, not 1"));
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(header + R"("dims": 2, "tiled": "no"})")),
                    Contains("field 'tiled' must be true or false"));
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(R"({"tiled": false})")),
                    Contains("field 'format' is not \"eikon-fml-model\""));
  CHECK_THROWS_AS(apps::loadModel<Dense2>(modelDir("[1, 2]")), IoError);
  using Tiled2 = engine::TiledGrid<double, 2>;
  CHECK_THROWS_AS(apps::loadModel<Tiled2>(modelDir(header + R"("dims": 2, "tiled": true, "tile_side": "8"})")), IoError);
  const std::string options = R"(, "aoi": 1, "sat": 0.1, "solver": "fmm")";
  CHECK_THROWS_WITH(apps::loadModel<Dense2>(modelDir(modelJson("[3, 2]", options + R"(, "obstacles": "yes")"))),
                    Contains("field 'obstacles' must be true or false, not \"yes\""));
  std::filesystem::remove_all(scratchDir());
}

TEST_CASE("parseParams merges repeated --param entries and refuses a key given twice", "[apps][params]") {
  const auto p = apps::parseParams({"order=2", " tolerance = 1e-9 ,block=4", ""});
  CHECK(p.values().size() == 3);
  CHECK(p.values().at("order") == "2");
  CHECK(p.values().at("tolerance") == "1e-9");
  CHECK(p.values().at("block") == "4");
  CHECK(apps::parseParams({}).empty());
  // Across entries and within one, naming the key and both values.
  CHECK_THROWS_WITH(apps::parseParams({"order=1", "order=2"}),
                    "--param 'order' is given twice (order=1 and order=2)");
  CHECK_THROWS_WITH(apps::parseParams({"block=4,block=8"}), Contains("'block' is given twice"));
  CHECK_THROWS_WITH(apps::parseParams({"order"}), Contains("is not of the form key=value"));
  CHECK_THROWS_WITH(apps::parseParams({"order=1,,block=2"}), Contains("is not of the form key=value"));
}
