// The ds-opt protocol (fml/ds_opt_protocol.hpp), the stored SEDS table's reader
// (fml_io/seds_reference.hpp) and the model's descent direction, on synthetic
// motions; the "[.lasa]" cases read the real LASA files (EIKON_LASA_DIR).

#include "../test_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/ds_opt_protocol.hpp"
#include "eikon/fml/speed_profile.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/seds_reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace eikon;
using Catch::Matchers::Contains;
using P2 = engine::WorldPoint<2>;

namespace {

std::string writeScratch(const std::string& name, const std::string& text) {
  const auto path = (test::scratchDir("ds-opt") / name).string();
  std::ofstream(path) << text;
  return path;
}

// Seven straight demonstrations along −x at unit speed from (10, y) to (0, y),
// y = spread · (d − 3), sampled every 0.1 s, with their velocities (the last
// one 0, as LASA's). With spread 0 they lie on the tube's ridge, where −∇T
// runs along the tube; off the ridge an isotropic T also points towards it.
fml::Experience<2> straightMotions(double spread = 0.0) {
  std::vector<fml::Demonstration<2>> demos;
  for (int d = 0; d < 7; ++d) {
    fml::Demonstration<2> demo;
    const double y = spread * (d - 3);
    for (int k = 0; k <= 100; ++k) {
      demo.points.push_back(P2(10.0 - 0.1 * k, y));
      demo.times.push_back(0.1 * k);
      demo.velocities.push_back(k < 100 ? P2(-1.0, 0.0) : P2(0.0, 0.0));
    }
    demos.push_back(std::move(demo));
  }
  return fml::Experience<2>(std::move(demos));
}

fml::WorkspaceSpec<2> cells(std::int64_t nx, std::int64_t ny) {
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{nx, ny};
  return spec;
}

const std::string header =
    "shape,K_mean,rmse_train_mean,rmse_test_mean,edot_train_mean,edot_test_mean,dtwd_train_mean,dtwd_test_mean\n";

}  // namespace

TEST_CASE("ds-opt: the SEDS table is read by column name, in any order", "[fml_io][ds-opt]") {
  const auto path = writeScratch("reordered.csv",
                                 "dtwd_test_mean,extra,shape,rmse_test_mean,rmse_train_mean,edot_train_mean,"
                                 "edot_test_mean,dtwd_train_mean\n4000,x,Angle,9.5,4.5,0.02,0.03,2100\n\n"
                                 "12,y,Line,1,2,0,0,3\n");
  const auto rows = fml_io::readSedsReference(path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].shape == "Angle");
  CHECK(rows[0].rmseTrain == 4.5);
  CHECK(rows[0].rmseTest == 9.5);
  CHECK(rows[0].edotTrain == 0.02);
  CHECK(rows[0].edotTest == 0.03);
  CHECK(rows[0].dtwdTrain == 2100);
  CHECK(rows[0].dtwdTest == 4000);
  CHECK(rows[1].shape == "Line");
  CHECK(rows[1].dtwdTest == 12);
}

TEST_CASE("ds-opt: a malformed SEDS table names the file, line and field", "[fml_io][ds-opt][errors]") {
  auto fails = [](const std::string& name, const std::string& text, const std::string& message) {
    const auto path = writeScratch(name, text);
    CHECK_THROWS_WITH(fml_io::readSedsReference(path), Contains(path) && Contains(message));
  };
  fails("empty.csv", "", "empty file, expected a header");
  fails("no_rows.csv", header, "no shape rows after the header");
  fails("no_column.csv", "shape,rmse_train_mean\nA,1\n", ":1: the header has no column 'rmse_test_mean'");
  fails("twice.csv", "shape," + header, ":1: the header names 'shape' twice");
  fails("negative.csv", header + "A,5,1,2,3,4,5,-6e-1\n", ":2, dtwd_test_mean: '-6e-1' is negative");
  fails("nan.csv", header + "A,5,1,nan,3,4,5,6\n", ":2, rmse_test_mean: 'nan' is not finite");
  fails("text.csv", header + "A,5,1,2,3,4,five,6\n", ":2, dtwd_train_mean: 'five' is not a number");
  fails("short.csv", header + "A,5,1,2\n", ":2: 4 fields, the header has 8");
  fails("no_name.csv", header + ",5,1,2,3,4,5,6\n", ":2: empty shape name");
  fails("repeated.csv", header + "A,5,1,2,3,4,5,6\nA,5,1,2,3,4,5,6\n", ":3: shape 'A' appears twice");
  fails("path.csv", header + "../A,5,1,2,3,4,5,6\n", ":2: shape '../A' is not a plain file name");
  fails("dir.csv", header + "d/A,5,1,2,3,4,5,6\n", ":2: shape 'd/A' is not a plain file name");
  fails("hidden.csv", header + ".A,5,1,2,3,4,5,6\n", ":2: shape '.A' is not a plain file name");
  CHECK_THROWS_AS(fml_io::readSedsReference("/nonexistent/ref.csv"), IoError);
}

TEST_CASE("ds-opt: the descent direction follows a straight tube and is zero where no motion starts",
          "[fml][ds-opt]") {
  const fml::Experience<2> e = straightMotions(0.05);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 5;
  o.sat = 0.05;
  const auto g = fml::makeWorkspace<2>(e.bounds(), cells(120, 40));
  const auto model = fml::FmlModel<2>::learn(e, g, o);
  for (double x : {9.0, 6.3, 2.5}) {
    const P2 d = model.descentDirection(P2(x, 0.0));
    CHECK(d.norm() == Approx(1.0));
    CHECK(d[0] < -0.99);  // along the motion, towards the goal at x = 0
  }
  CHECK(model.descentDirection(model.goal()) == P2(0, 0));
  CHECK(model.descentDirection(P2(1e6, 0)) == P2(0, 0));
}

TEST_CASE("ds-opt: the protocol on straight motions: velocities, reproductions, DTWD", "[fml][ds-opt]") {
  const fml::Experience<2> e = straightMotions();
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 5;
  o.sat = 0.05;
  const fml::DsOptEvaluation r = fml::evaluateDsOpt(e, cells(120, 40), o);
  CHECK(r.trainDemos.size() == 4);
  REQUIRE(r.testDemos);
  CHECK(r.testDemos->size() == 3);
  CHECK(r.train.samples == 4 * 51);  // every 2nd of 101 samples
  CHECK(r.test.samples == 3 * 51);
  CHECK(r.train.reached == 4);
  CHECK(r.test.reached == 3);
  CHECK(r.train.truncated + r.test.truncated == 0);
  // The seven demonstrations coincide: the held-out set is scored on the training points.
  CHECK(r.test.rmse == Approx(r.train.rmse).epsilon(1e-12));
  CHECK(r.test.edot == Approx(r.train.edot).epsilon(1e-12));
  // Unit speed learned, so per sample ‖f − ẋ‖/√2 = √(1 − cos) = √ė_i: the mean of
  // the roots is at most the root of the mean (the last sample, recorded 0, adds ≤ 1/51).
  CHECK(r.train.rmse > 0);
  CHECK(r.train.rmse <= std::sqrt(r.train.edot) + 1.0 / 51.0);
  // The isotropic descent leans towards the tube's ridge (half a cell away: the
  // demonstration lies between two rows of cells) but moves along −x.
  CHECK(r.train.edot < 0.5);
  for (std::size_t d = 0; d < r.train.reproductions.size(); ++d) {
    const fml::Path<2>& p = r.train.reproductions[d];
    const fml::Demonstration<2>& demo = r.trainDemos.demonstrations()[d];
    CHECK(p.front() == demo.points[19]);  // ds-opt starts at the 20th sample
    for (std::size_t k = 1; k + 1 < p.size(); ++k) CHECK((p[k] - p[k - 1]).norm() < 0.0105);  // dt at unit speed
    CHECK(r.train.dtwd[d] == fml::dtwDistance<2>(demo.points, p).sum);
  }
  CHECK(r.train.dtwdMean > 0);
}

TEST_CASE("ds-opt: a reproduction longer than maxSamples is cut there and does not count as reached",
          "[fml][ds-opt]") {
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 5;
  o.sat = 0.05;
  fml::DsOptProtocol p;
  p.maxSamples = 10;  // 0.1 s of the 8 s the motions take
  const fml::DsOptEvaluation r = fml::evaluateDsOpt(straightMotions(), cells(120, 40), o, p);
  CHECK(r.train.truncated == 4);
  CHECK(r.test.truncated == 3);
  CHECK(r.train.reached + r.test.reached == 0);
  for (const auto& path : r.train.reproductions) CHECK(path.size() == 10);
}

TEST_CASE("ds-opt: a time-parametrised prefix is the start of the whole", "[fml][ds-opt]") {
  const fml::Experience<2> e = straightMotions();
  const auto g = fml::makeWorkspace<2>(e.bounds(), cells(120, 40));
  const auto speed = fml::SpeedProfile<2>::fromExperience(e, g);
  const std::vector<P2> path{P2(10, 0), P2(4, 0), P2(0, 0)};
  const auto whole = speed.timeParametrise(path, 0.01);
  for (std::int64_t n : {1, 5, 700}) {
    const auto prefix = speed.timeParametrise(path, 0.01, n);
    REQUIRE(prefix.size() == static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < prefix.size(); ++k) CHECK(prefix[k] == whole[k]);
  }
  CHECK(speed.timeParametrise(path, 0.01, 100000) == whole);  // longer than the path: all of it
  CHECK_THROWS_WITH(speed.timeParametrise(path, 0.01, -1), Contains("samples to keep of a time-parametrised path is -1"));
}

TEST_CASE("ds-opt: the protocol refuses what it cannot score", "[fml][ds-opt][errors]") {
  const fml::Experience<2> e = straightMotions();
  fml::LearnOptions o = fml::LearnOptions::paper();
  fml::DsOptProtocol p;
  p.trainDemos = 5;
  CHECK_THROWS_WITH(fml::evaluateDsOpt(e, cells(60, 20), o, p),
                    Contains("needs 8 demonstrations (5 to learn, 3 held out), got 7"));
  p = {};
  p.startSample = 60;
  CHECK_THROWS_WITH(fml::evaluateDsOpt(e, cells(60, 20), o, p),
                    Contains("demonstration 0 has 51 samples after subsampling; the protocol starts its reproduction "
                             "at sample 60"));
  p = {};
  p.dt = 0;
  CHECK_THROWS_WITH(fml::evaluateDsOpt(e, cells(60, 20), o, p), Contains("ds-opt time step is 0"));
  std::vector<fml::Demonstration<2>> bare = e.demonstrations();
  bare[5].velocities.clear();
  CHECK_THROWS_WITH(fml::evaluateDsOpt(fml::Experience<2>(bare), cells(60, 20), o),
                    Contains("demonstration 5 has no recorded velocities"));
}

TEST_CASE("lasa: the .mat velocities are LASA's forward differences, the last one 0", "[.lasa]") {
  const char* dir = std::getenv("EIKON_LASA_DIR");
  if (dir == nullptr || !std::filesystem::is_regular_file(std::filesystem::path(dir) / "Angle.mat")) {
    WARN("LASA data not found (set EIKON_LASA_DIR to the folder of LASA .mat files): skipped");
    return;
  }
  const auto e = fml_io::readDemonstrations<2>((std::filesystem::path(dir) / "Angle.mat").string());
  REQUIRE(e.hasVelocities());
  for (const fml::Demonstration<2>& d : e.demonstrations()) {
    REQUIRE(d.velocities.size() == d.points.size());
    for (std::size_t k = 0; k + 1 < d.points.size(); ++k) {
      const P2 forward = (d.points[k + 1] - d.points[k]) / (d.times[k + 1] - d.times[k]);
      CHECK((d.velocities[k] - forward).norm() <= 1e-9 * (1.0 + forward.norm()));
    }
    CHECK(d.velocities.back() == P2(0, 0));
  }
}

TEST_CASE("lasa: the stored SEDS table's means over its 26 shapes are METRICS.md's pooled figures", "[.lasa]") {
  const char* dir = std::getenv("EIKON_LASA_DIR");
  const auto path = std::filesystem::path(dir ? dir : "") / "reference" / "seds_ds-opt_stats.csv";
  if (dir == nullptr || !std::filesystem::is_regular_file(path)) {
    WARN("LASA data not found (the SEDS table beside EIKON_LASA_DIR): skipped");
    return;
  }
  const auto rows = fml_io::readSedsReference(path.string());
  REQUIRE(rows.size() == 26);
  double rmseTrain = 0, rmseTest = 0, dtwdTrain = 0, dtwdTest = 0;
  for (const auto& r : rows) {
    rmseTrain += r.rmseTrain / 26;
    rmseTest += r.rmseTest / 26;
    dtwdTrain += r.dtwdTrain / 26;
    dtwdTest += r.dtwdTest / 26;
  }
  // METRICS.md pools the 10 repetitions of every shape; equal counts make it the mean of the shape means.
  CHECK(rmseTrain == Approx(3.58).margin(0.005));
  CHECK(rmseTest == Approx(6.34).margin(0.005));
  CHECK(dtwdTrain == Approx(2782).margin(0.5));
  CHECK(dtwdTest == Approx(3954).margin(0.5));
}
