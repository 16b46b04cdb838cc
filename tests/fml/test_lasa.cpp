// FML on the real LASA handwriting data (not in the repository: its licence
// forbids redistribution). The folder comes from EIKON_LASA_DIR; these tests
// are hidden from the default run and registered in ctest on their own.

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/workspace.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

using namespace eikon;

namespace {

std::vector<std::filesystem::path> lasaFiles() {
  const char* dir = std::getenv("EIKON_LASA_DIR");
  std::vector<std::filesystem::path> files;
  if (dir == nullptr || !std::filesystem::is_directory(dir)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".mat") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("lasa: every reproduction reaches the goal on every shape, from each demo and a lattice", "[.lasa]") {
  const auto files = lasaFiles();
  if (files.empty()) {
    WARN("LASA data not found (set EIKON_LASA_DIR to the folder of LASA .mat files): skipped");
    return;
  }
  REQUIRE(files.size() == 30);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{250, 185};  // the paper's settings
  // The paper's settings and the defaults (direction-aware).
  const bool paper = GENERATE(true, false);
  const fml::LearnOptions o = paper ? fml::LearnOptions::paper() : fml::LearnOptions{};
  for (const auto& file : files) {
    INFO(file.stem().string() << (paper ? " at the paper's settings" : " at the defaults"));
    const fml_io::DemoSet set = fml_io::readDemonstrationsMat(file.string());
    REQUIRE(set.dims == 2);
    REQUIRE(set.demos.size() == 7);
    for (const auto& d : set.demos) {
      REQUIRE(d.points.size() == 1000);
      REQUIRE(d.times.size() == 1000);
    }
    const auto experience = fml_io::toExperience<2>(set);
    const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
    const auto model = fml::FmlModel<2>::learn(experience, g, o);
    REQUIRE(model.report().secondWave.status == solvers::SolveStatus::Converged);
    for (const auto& demo : experience.demonstrations()) {
      const auto r = model.reproduce(demo.points.front());
      REQUIRE(r.reached());
      REQUIRE((r.path.back() - model.goal()).norm() == 0.0);
    }
    for (int i = 0; i < 11; ++i) {
      for (int j = 0; j < 11; ++j) {
        const engine::Coord<2> c{(g.extent(0) - 1) * i / 10, (g.extent(1) - 1) * j / 10};
        const auto r = model.reproduce(g.worldOf(c));
        INFO("start cell " << c[0] << "," << c[1]);
        REQUIRE(r.reached());
      }
    }
  }
}

TEST_CASE("lasa: the older SEDS library and the KUKA 3-D sets are read and every demonstration start reaches the goal",
          "[.lasa]") {
  const char* dir = std::getenv("EIKON_LASA_DIR");
  const std::filesystem::path shared = dir ? std::filesystem::path(dir).parent_path() : std::filesystem::path();
  if (!dir || !std::filesystem::is_directory(shared / "seds24") || !std::filesystem::is_directory(shared / "kuka3d")) {
    WARN("LASA data not found (SEDS and KUKA sets beside EIKON_LASA_DIR): skipped");
    return;
  }
  std::size_t sedsFiles = 0, kukaFiles = 0;
  for (const auto& e : std::filesystem::directory_iterator(shared / "seds24" / "recorded_motions")) {
    if (e.path().extension() != ".mat") continue;
    INFO(e.path().string());
    const auto set = fml_io::readDemonstrationsMat(e.path().string());
    REQUIRE(set.dims == 2);
    REQUIRE(!set.demos.front().times.empty());  // timed by the file's dt
    const auto experience = fml_io::toExperience<2>(set);
    fml::WorkspaceSpec<2> spec;
    spec.cells = engine::Coord<2>{250, 185};
    const auto model = fml::FmlModel<2>::learn(experience, fml::makeWorkspace<2>(experience.bounds(), spec));
    for (const auto& demo : experience.demonstrations()) REQUIRE(model.reproduce(demo.points.front()).reached());
    ++sedsFiles;
  }
  REQUIRE(sedsFiles == 24);
  for (const auto& e : std::filesystem::directory_iterator(shared / "kuka3d")) {
    if (e.path().extension() != ".mat") continue;
    INFO(e.path().string());
    const auto set = fml_io::readDemonstrationsMat(e.path().string());
    REQUIRE(set.dims == 3);  // the velocity rows are not taken as coordinates
    const auto experience = fml_io::toExperience<3>(set);
    fml::WorkspaceSpec<3> spec;
    spec.cells = engine::Coord<3>{48, 48, 48};
    fml::LearnOptions o = fml::LearnOptions::paper();
    o.aoi = 4;
    const auto model = fml::FmlModel<3>::learn(experience, fml::makeWorkspace<3>(experience.bounds(), spec), o);
    for (const auto& demo : experience.demonstrations()) REQUIRE(model.reproduce(demo.points.front()).reached());
    ++kukaFiles;
  }
  REQUIRE(kukaFiles == 8);
}
