// The command line's file formats and value parsers, tested directly.

#include "cli_parse.hpp"
#include "commands.hpp"
#include "eikon/fml_io/npy_io.hpp"
#include "speed_spec.hpp"

#include "../test_support.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratchDir() { return test::scratchDir("tests"); }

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
  fml_io::writeNpy((dir / "s.npy").string(), {2, 3}, values.data());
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
  fml_io::writeNpy((dir / "ring.npy").string(), {12, 12}, speed.data());
  apps::SolveArgs args;
  args.grid = "12x12";
  args.speed = (dir / "ring.npy").string();
  args.sources = {"0,0"};
  args.out = (dir / "t.npy").string();
  args.json = true;
  CHECK(apps::runSolve(args) == 0);
  const auto t = fml_io::readNpy(args.out);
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
  const auto t = fml_io::readNpy(args.out);
  CHECK(t.shape == std::vector<std::int64_t>{21, 31});
  CHECK(t.values[10 * 31 + 15] == 0.0);
  CHECK(t.values[10 * 31 + 16] == Approx(0.5));  // one cell along axis 1 at h = 0.5
  CHECK(t.values[0 * 31 + 15] == Approx(5.0));   // ten cells along axis 0
  CHECK(std::filesystem::file_size(args.png) > 100);
  std::filesystem::remove_all(dir);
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
