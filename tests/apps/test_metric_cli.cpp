// `eikon solve --metric`: the spec parser, the metric file reader, and solves
// through runSolve compared with the exact distance of a constant metric.

#include "commands.hpp"
#include "metric_spec.hpp"

#include "../test_support.hpp"

#include "eikon/engine/metric_fields.hpp"
#include "eikon/error.hpp"
#include "eikon/fml_io/npy_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratchDir() { return test::scratchDir("metric-cli"); }

// The entries of @p m repeated for every cell of a grid of @p cells cells, as a metric file holds them.
template <int N>
std::vector<double> repeated(const engine::SymMatrix<N>& m, std::int64_t cells) {
  std::vector<double> out;
  for (std::int64_t i = 0; i < cells; ++i) out.insert(out.end(), m.v.begin(), m.v.end());
  return out;
}

// Runs `eikon solve` with @p args writing the arrival to @p out, and reads it back.
std::vector<double> solveField(apps::SolveArgs args, const std::filesystem::path& out) {
  args.out = out.string();
  args.json = true;
  REQUIRE(apps::runSolve(args) == 0);
  return fml_io::readNpy(args.out).values;
}

}  // namespace

TEST_CASE("Metric specs build the documented metrics", "[apps][metric]") {
  const auto c = apps::parseMetricSpec<2>("const:10:30");
  CHECK(c.kind == apps::MetricSpec<2>::Kind::Constant);
  CHECK(c.constant == engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0));
  // 3-D and 4-D: the angle turns the long axis in the plane of axes 0 and 1, or a vector gives it.
  CHECK(apps::parseMetricSpec<3>("const:4:90").constant == engine::alongDirection<3>(engine::planeDirection<3>(90.0), 4.0));
  CHECK(apps::parseMetricSpec<3>("const:4:0,0,2").constant == engine::alongDirection<3>({0.0, 0.0, 1.0}, 4.0));
  CHECK(apps::parseMetricSpec<4>("const:2:1,1,1,1").constant(0, 1) == Approx(0.25 * (1.0 - 4.0)));
  // The long axis is fast: a step along it costs its length, across it RATIO times that.
  const auto m = apps::parseMetricSpec<2>("const:10:0").constant;
  CHECK(engine::metricLength<2>(m, {3.0, 0.0}) == Approx(3.0));
  CHECK(engine::metricLength<2>(m, {0.0, 3.0}) == Approx(30.0));

  // A direction's length does not matter, however small or large (its squares would under- or overflow).
  for (const char* tiny : {"const:100:3e-162,7e-162", "const:100:3e300,7e300", "const:100:3,7"}) {
    const auto t = apps::parseMetricSpec<2>(tiny).constant;
    const auto unit = engine::alongDirection<2>({3.0 / std::sqrt(58.0), 7.0 / std::sqrt(58.0)}, 100.0);
    for (int k = 0; k < 3; ++k) CHECK(t.v[k] == Approx(unit.v[k]).epsilon(1e-13).margin(1e-9));
  }

  const auto s = apps::parseMetricSpec<2>("spiral:5");
  CHECK(s.kind == apps::MetricSpec<2>::Kind::Spiral);
  const engine::GridGeometry<2> g({9, 7});
  const auto grid = apps::makeMetricGrid<2>(s, g);
  const auto expected = engine::spiralMetric<2>(g, 5.0);
  for (engine::Index i = 0; i < grid.size(); ++i) CHECK(grid[i] == expected[i]);
  CHECK(apps::parseMetricSpec<2>("field.npy").kind == apps::MetricSpec<2>::Kind::File);
}

TEST_CASE("Bad metric specs name the spec and the offending value", "[apps][metric][errors]") {
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:0.5:30"),
                    Contains("--metric 'const:0.5:30' ratio is 0.5; it must lie in [1, 10000]"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10000.000000000002:30"),
                    Contains("ratio is 10000.000000000002; it must lie in [1, 10000]"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:nan:30"), Contains("ratio is nan"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10"), Contains("--metric 'const:10' must be of the form const:RATIO:ANGLE_DEG"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10:30:1"), Contains("must be of the form"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10:inf"), Contains("has the angle inf; it must be finite"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10:3O"), Contains("angle: '3O' is not a number"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("const:10:1,2,3"), Contains("a direction of 3 components; the grid is 2-D"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<3>("const:10:0,0,0"), Contains("non-zero finite vector"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<3>("const:10:1,nan,0"), Contains("non-zero finite vector"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("spiral:x"), Contains("--metric 'spiral:x' ratio: 'x' is not a number"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("spiral"), Contains("must be of the form spiral:RATIO"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("spiral:0"), Contains("ratio is 0; it must lie in [1, 10000]"));
  CHECK_THROWS_WITH(apps::parseMetricSpec<2>("iso"), Contains("unknown --metric 'iso'; expected Riemannian metric"));
}

TEST_CASE("A metric file must have the grid's shape plus the entries, each cell a supported metric",
          "[apps][metric][errors]") {
  const auto dir = scratchDir();
  const engine::GridGeometry<2> g({4, 5});
  const std::string path = (dir / "m.npy").string();
  const auto spec = apps::parseMetricSpec<2>(path);
  auto values = repeated<2>(engine::alongDirection<2>({1.0, 2.0}, 3.0), 20);
  fml_io::writeNpy(path, {4, 5}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<2>(spec, g),
                    Contains("metric file '" + path + "' has shape 4x5 but the 4x5 grid needs 4x5x3"));
  fml_io::writeNpy(path, {5, 4, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<2>(spec, g), Contains("has shape 5x4x3 but the 4x5 grid needs 4x5x3"));
  // In 3-D a cell has 6 entries: 60 values are 20 cells of a 2-D metric, or 10 of a 3-D one.
  fml_io::writeNpy(path, {4, 5, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<3>(apps::parseMetricSpec<3>(path), engine::GridGeometry<3>({4, 5, 1})),
                    Contains("has shape 4x5x3 but the 4x5x1 grid needs 4x5x1x6"));

  const auto good = apps::makeMetricGrid<2>(spec, g);
  CHECK(good.at({3, 4}) == engine::alongDirection<2>({1.0, 2.0}, 3.0));
  // Cell (2, 3) is index 13: entries 39 (m00), 40 (m01), 41 (m11).
  values[40] = std::numeric_limits<double>::quiet_NaN();
  fml_io::writeNpy(path, {4, 5, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<2>(spec, g),
                    Contains("metric file '" + path + "': metric at cell (2, 3) entry m01 is nan"));
  values[40] = 2.0;  // m01² > m00 m11 = 1: indefinite
  values[39] = values[41] = 1.0;
  fml_io::writeNpy(path, {4, 5, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<2>(spec, g), Contains("metric at cell (2, 3) is not positive definite"));
  values[40] = 0.0;
  values[39] = -1.0;
  fml_io::writeNpy(path, {4, 5, 3}, values.data());
  CHECK_THROWS_WITH(apps::makeMetricGrid<2>(spec, g),
                    Contains("metric at cell (2, 3) diagonal entry m00 = -1 is outside [1e-20, 1e+20]"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("eikon solve --metric const: first-order close to the exact metric distance; fmm and fim agree",
          "[apps][metric][solve]") {
  const auto dir = scratchDir();
  const std::int64_t n = 256;
  apps::SolveArgs args;
  args.grid = "256x256";
  args.sources = {"128,128"};
  args.metric = "const:10:30";
  const auto fmm = solveField(args, dir / "fmm.npy");
  args.solver = "fim";
  args.threads = 2;
  const auto fim = solveField(args, dir / "fim.npy");

  const auto m = engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0);
  double maxErr = 0.0;
  double largest = 0.0;
  double maxRel = 0.0;
  for (std::int64_t i = 0; i < n; ++i) {
    for (std::int64_t j = 0; j < n; ++j) {
      const double exact = engine::metricLength<2>(m, {double(i - 128), double(j - 128)});
      const auto k = static_cast<std::size_t>(i * n + j);
      largest = std::max(largest, exact);
      maxErr = std::max(maxErr, std::abs(fmm[k] - exact));  // +inf where a cell was left unreached
      if (fmm[k] > 0) maxRel = std::max(maxRel, std::abs(fim[k] - fmm[k]) / fmm[k]);
    }
  }
  CHECK(fmm[128 * n + 128] == 0.0);
  CHECK(maxErr <= 0.03 * largest);
  CHECK(maxRel <= 1e-9);

  // The same metric from a file gives the same field, bit for bit.
  const auto values = repeated<2>(m, n * n);
  fml_io::writeNpy((dir / "m.npy").string(), {n, n, 3}, values.data());
  args.solver = "fmm";
  args.metric = (dir / "m.npy").string();
  CHECK(solveField(args, dir / "file.npy") == fmm);
  // And so does a tiled grid, whose constant metric is its tiles' uniform value.
  args.metric = "const:10:30";
  args.tiled = true;
  CHECK(solveField(args, dir / "tiled.npy") == fmm);
  std::filesystem::remove_all(dir);
}

TEST_CASE("eikon solve --metric spiral: dense and tiled give the same field; speed multiplies", "[apps][metric][solve]") {
  const auto dir = scratchDir();
  apps::SolveArgs args;
  // Every cell reached: the source's circle (radius 16) is well beyond the
  // stencils' reach (about 5 cells at ratio 10); see the README.
  args.grid = "64x64";
  args.sources = {"32,16"};
  args.metric = "spiral:10";
  const auto dense = solveField(args, dir / "dense.npy");
  args.tiled = true;
  CHECK(solveField(args, dir / "tiled.npy") == dense);
  // F = 2 halves every arrival: the step cost is sqrt(dx' M dx) / F.
  args.tiled = false;
  args.speed = "uniform:2";
  const auto fast = solveField(args, dir / "fast.npy");
  for (std::size_t k = 0; k < dense.size(); ++k) CHECK(fast[k] == Approx(0.5 * dense[k]).epsilon(1e-12));
  std::filesystem::remove_all(dir);
}

TEST_CASE("eikon solve --metric in 3-D with anisotropic spacing stays near the exact distance", "[apps][metric][solve]") {
  const auto dir = scratchDir();
  apps::SolveArgs args;
  args.grid = "40x40x20";
  args.spacing = "1,1,2";
  args.sources = {"20,20,10"};
  args.metric = "const:4:1,1,0";
  const auto t = solveField(args, dir / "t.npy");
  const auto m = engine::alongDirection<3>({1.0, 1.0, 0.0}, 4.0);
  double maxErr = 0.0;
  double largest = 0.0;
  for (std::int64_t i = 0; i < 40; ++i) {
    for (std::int64_t j = 0; j < 40; ++j) {
      for (std::int64_t k = 0; k < 20; ++k) {
        const double exact = engine::metricLength<3>(m, {double(i - 20), double(j - 20), 2.0 * double(k - 10)});
        maxErr = std::max(maxErr, std::abs(t[static_cast<std::size_t>((i * 40 + j) * 20 + k)] - exact));
        largest = std::max(largest, exact);
      }
    }
  }
  CHECK(maxErr <= 0.05 * largest);
  std::filesystem::remove_all(dir);
}

TEST_CASE("eikon solve --metric with a solver that cannot: the library's error, naming those that can",
          "[apps][metric][errors]") {
  apps::SolveArgs args;
  args.grid = "16x16";
  args.sources = {"3,3"};
  args.metric = "const:10:30";
  args.solver = "ufmm";
  CHECK_THROWS_WITH(apps::runSolve(args), Contains("solver 'ufmm' solves isotropic problems only; solvers for a "
                                                   "Riemannian metric in 2-D: fmm, fmm-binary"));
  args.solver = "lsm";
  args.grid = "16x16x16";
  args.sources = {"3,3,3"};
  args.metric = "const:10:1,2,3";
  CHECK_THROWS_WITH(apps::runSolve(args), Contains("solver 'lsm' solves Riemannian problems in up to 2 dimensions; "
                                                   "solvers for a Riemannian metric in 3-D: fmm, fmm-binary, fim"));
  args.grid = "16x16";
  args.sources = {"3,3"};
  args.metric = "const:10:30";
  args.solver = "fmm";
  args.order = 2;
  CHECK_THROWS_WITH(apps::runSolve(args), Contains("Riemannian metric at order 1 only"));
}

TEST_CASE("eikon solve --metric weighs the metric and its stencils before allocating", "[apps][metric][errors]") {
  apps::SolveArgs args;
  // 4e8 cells: 24 B of metric and 188 B of the stencils' scratch at worst a
  // cell, beside fmm's 56 B, are 107 GB; the message names what was weighed.
  args.grid = "20000x20000";
  args.sources = {"3,3"};
  args.metric = "const:10:30";
  CHECK_THROWS_WITH(apps::runSolve(args), Contains("speed, metric, arrival, the solver's and the stencils' scratch"));
}

// Not a test of its own: writes the metric files the command-line tests of
// tests/CMakeLists.txt read (EIKON_METRIC_FILES names their folder), with
// the project's .npy writer.
TEST_CASE("metric files for the command-line tests", "[.metric-files]") {
  const char* folder = std::getenv("EIKON_METRIC_FILES");
  REQUIRE(folder != nullptr);
  const std::filesystem::path dir(folder);
  std::filesystem::create_directories(dir);
  auto values = repeated<2>(engine::alongDirection<2>(engine::planeDirection<2>(30.0), 10.0), 32 * 32);
  fml_io::writeNpy((dir / "const.npy").string(), {32, 32, 3}, values.data());
  fml_io::writeNpy((dir / "flat.npy").string(), {32, 96}, values.data());
  // Cell (5, 7): index 167, entries 501 (m00), 502 (m01), 503 (m11).
  values[502] = std::numeric_limits<double>::quiet_NaN();
  fml_io::writeNpy((dir / "nan.npy").string(), {32, 32, 3}, values.data());
  values[501] = 1.0;
  values[502] = 1.5;
  values[503] = 1.0;
  fml_io::writeNpy((dir / "indefinite.npy").string(), {32, 32, 3}, values.data());
}
