// Model directories (eikon/fml_io/model_io.hpp): what saveModel writes,
// loadModel reads back bit for bit, and every corruption is refused by name.

#include "eikon/fml_io/model_io.hpp"
#include "eikon/fml_io/npy_io.hpp"

#include "../test_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratchDir() { return test::scratchDir("model-tests"); }

// A model learned from generated demonstrations, with a ball obstacle off their path.
template <class GridT>
fml::FmlModel<2, GridT> learnedModel(const fml::Experience<2>& experience) {
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{64, 48};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  using Model = fml::FmlModel<2, GridT>;
  typename Model::Mask mask(g, 0);
  fml::rasteriseObstaclesInto<2>(mask, {}, {{engine::WorldPoint<2>{-35.0, 5.0}, 3.0}});
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 4;
  return Model::learn(experience, g, o, &mask);
}

// Bitwise equality of two fields of the same layout, cell by cell.
template <class GridT>
bool sameBits(const GridT& a, const GridT& b) {
  if (a.geometry().shape() != b.geometry().shape()) return false;
  bool same = true;
  a.layout().forEachIndex([&](engine::Index i) {
    same = same && std::bit_cast<std::uint64_t>(static_cast<double>(a.get(i))) ==
                       std::bit_cast<std::uint64_t>(static_cast<double>(b.get(i)));
  });
  return same;
}

template <class ModelT>
void requireSameModel(const ModelT& saved, const ModelT& loaded) {
  REQUIRE(sameBits(saved.velocity(), loaded.velocity()));
  REQUIRE(sameBits(saved.demoVelocity(), loaded.demoVelocity()));
  REQUIRE(sameBits(saved.arrival(), loaded.arrival()));
  REQUIRE(loaded.obstacles().has_value());
  REQUIRE(sameBits(*saved.obstacles(), *loaded.obstacles()));
  REQUIRE(loaded.goal() == saved.goal());
  REQUIRE(loaded.geometry().spacing() == saved.geometry().spacing());
  REQUIRE(loaded.geometry().origin() == saved.geometry().origin());
  REQUIRE(loaded.options().aoi == saved.options().aoi);
  REQUIRE(loaded.options().sat == saved.options().sat);
  REQUIRE(loaded.options().solver == saved.options().solver);
}

std::set<std::string> filesIn(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("saveModel then loadModel gives the dense model back bit for bit, speed and names included", "[fml_io][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 200, 3);
  const auto saved = learnedModel<engine::DenseGrid2d>(experience);
  const auto speed = fml::SpeedProfile<2>::fromExperience(experience, saved.geometry());
  const std::string dir = (scratchDir() / "dense").string();  // made by saveModel
  fml_io::saveModel(saved, dir, {"a", "b"}, &speed);
  CHECK(filesIn(dir) == std::set<std::string>{"model.json", "F.npy", "F_demo.npy", "T.npy", "obstacles.npy", "speed.npy"});
  CHECK(fml_io::modelDims(dir) == 2);
  CHECK_FALSE(fml_io::modelTiled(dir));
  CHECK(fml_io::isModelDirectory(dir));
  const auto stored = fml_io::loadModel<2>(dir);
  requireSameModel(saved, stored.model);
  CHECK(stored.names == std::vector<std::string>{"a", "b"});
  REQUIRE(stored.speed.has_value());
  CHECK(sameBits(speed.cellSpeeds(), stored.speed->cellSpeeds()));
  // The loaded model descends exactly as the learned one.
  const auto start = experience.demonstrations()[1].points.front();
  CHECK(stored.model.reproduce(start).path == saved.reproduce(start).path);
  std::filesystem::remove_all(scratchDir());
}

TEST_CASE("saveModel then loadModel gives the tiled model back bit for bit, tiles included", "[fml_io][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(4, 200, 5);
  const auto saved = learnedModel<engine::TiledGrid2d>(experience);
  const std::string dir = (scratchDir() / "tiled").string();
  fml_io::saveModel(saved, dir);
  CHECK(fml_io::modelTiled(dir));
  const auto stored = fml_io::loadModel<engine::TiledGrid2d>(dir);
  requireSameModel(saved, stored.model);
  CHECK(stored.model.velocity().allocatedTiles() == saved.velocity().allocatedTiles());
  CHECK(stored.model.velocity().uniformValue() == saved.velocity().uniformValue());
  CHECK(stored.names == std::vector<std::string>{"x1", "x2"});  // none saved
  CHECK_FALSE(stored.speed.has_value());
  // A tiled model is not read as a dense one, nor as another dimension.
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir), Contains("model.json field 'tiled' differs from the grid kind"));
  CHECK_THROWS_WITH(fml_io::loadModel<engine::TiledGrid3d>(dir), Contains("model.json field 'dims' is not 3"));
  std::filesystem::remove_all(scratchDir());
}

TEST_CASE("saveModel writes every file through the caller's path mapping, none in place", "[fml_io][model]") {
  const auto experience = fml::syntheticDemonstrations<2>(3, 150, 7);
  const auto saved = learnedModel<engine::DenseGrid2d>(experience);
  const auto root = scratchDir();
  const auto staged = root / "staged";
  std::filesystem::create_directories(staged);
  std::vector<std::string> asked;
  fml_io::saveModel(saved, (root / "final").string(), {}, nullptr, [&](const std::string& path) {
    asked.push_back(path);
    return (staged / std::filesystem::path(path).filename()).string();
  });
  CHECK_FALSE(std::filesystem::exists(root / "final"));
  CHECK(std::set<std::string>(asked.begin(), asked.end()).size() == asked.size());  // each file once
  CHECK(filesIn(staged) == std::set<std::string>{"model.json", "F.npy", "F_demo.npy", "T.npy", "obstacles.npy"});
  for (const auto& p : asked) CHECK(p.rfind((root / "final").string() + "/", 0) == 0);
  requireSameModel(saved, fml_io::loadModel<2>(staged.string()).model);
  CHECK_THROWS_AS(fml_io::saveModel(saved, (root / "bad").string(), {"x"}), InvalidArgument);
  std::filesystem::remove_all(root);
}

TEST_CASE("loadModel of a corrupted field names the file and the value", "[fml_io][model][errors]") {
  const auto experience = fml::syntheticDemonstrations<2>(3, 150, 9);
  const auto saved = learnedModel<engine::DenseGrid2d>(experience);
  const auto dir = scratchDir() / "corrupt";
  fml_io::saveModel(saved, dir.string());
  const auto shape = fml_io::readNpy((dir / "F.npy").string()).shape;
  // F above 1 in one cell.
  auto f = fml_io::readNpy((dir / "F.npy").string());
  f.values[5] = 2.0;
  fml_io::writeNpy((dir / "F.npy").string(), shape, f.values.data());
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()),
                    Contains("F.npy") && Contains(" is 2; it must lie in [0, 1]"));
  fml_io::saveModel(saved, dir.string());
  // F_demo below sat: its range is [sat, 1], not [0, 1].
  auto demo = fml_io::readNpy((dir / "F_demo.npy").string());
  demo.values[0] = 0.0;
  fml_io::writeNpy((dir / "F_demo.npy").string(), shape, demo.values.data());
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()), Contains("F_demo.npy") && Contains("[0.1, 1]"));
  fml_io::saveModel(saved, dir.string());
  // T of the wrong shape, then cut short.
  const std::vector<double> small(6, 0.0);
  fml_io::writeNpy((dir / "T.npy").string(), {2, 3}, small.data());
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()), Contains("T.npy: its shape does not match"));
  std::filesystem::resize_file(dir / "F_demo.npy", 200);
  CHECK_THROWS_WITH(fml_io::loadModel<2>(dir.string()), Contains("F_demo.npy") && Contains("truncated"));
  std::filesystem::remove_all(scratchDir());
}

TEST_CASE("loadModel of a corrupted tile index names the file and the entry", "[fml_io][model][errors]") {
  const auto saved = learnedModel<engine::TiledGrid2d>(fml::syntheticDemonstrations<2>(3, 150, 11));
  const auto dir = scratchDir() / "corrupt-tiles";
  fml_io::saveModel(saved, dir.string());
  auto index = fml_io::readNpy((dir / "F.tile_index.npy").string());
  REQUIRE(index.values.size() >= 2);
  index.values[1] = index.values[0];
  fml_io::writeNpy((dir / "F.tile_index.npy").string(), index.shape, index.values.data());
  CHECK_THROWS_WITH(fml_io::loadModel<engine::TiledGrid2d>(dir.string()),
                    Contains("F.tile_index.npy: tile") && Contains("is listed twice (entry 1)"));
  index.values[1] = -1;
  fml_io::writeNpy((dir / "F.tile_index.npy").string(), index.shape, index.values.data());
  CHECK_THROWS_WITH(fml_io::loadModel<engine::TiledGrid2d>(dir.string()),
                    Contains("F.tile_index.npy: entry 1 is -1, not a tile of the grid"));
  std::filesystem::remove_all(scratchDir());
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
TEST_CASE("A model directory's model.json is checked before it is used", "[fml_io][model][errors]") {
  using Dense2 = engine::DenseGrid<double, 2>;
  // A grid extent beyond int64 was cast to an integer (undefined behaviour).
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(modelJson("[3, 3.5e101]"))),
                    Contains("model.json field 'grid' must hold integers, not 3.5e+101"));
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(modelJson("[3, 2.5]"))),
                    Contains("field 'grid' must hold integers, not 2.5"));
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(modelJson("[-3, 2]"))),
                    Contains("field 'grid' is -3; it must lie in [1, 2147483647]"));
  // Entries of the wrong JSON type escaped as nlohmann::json::type_error.
  const std::string header = R"({"format": "eikon-fml-model", "version": 1, )";
  CHECK_THROWS_WITH(fml_io::modelTiled(modelDir(header + R"("tiled": 1})")),
                    Contains("model.json field 'tiled' must be true or false, not 1"));
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(header + R"("dims": 2, "tiled": "no"})")),
                    Contains("field 'tiled' must be true or false"));
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(R"({"tiled": false})")),
                    Contains("field 'format' is not \"eikon-fml-model\""));
  CHECK_THROWS_AS(fml_io::loadModel<Dense2>(modelDir("[1, 2]")), IoError);
  using Tiled2 = engine::TiledGrid<double, 2>;
  CHECK_THROWS_AS(fml_io::loadModel<Tiled2>(modelDir(header + R"("dims": 2, "tiled": true, "tile_side": "8"})")), IoError);
  const std::string options = R"(, "aoi": 1, "sat": 0.1, "solver": "fmm")";
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(modelDir(modelJson("[3, 2]", options + R"(, "obstacles": "yes")"))),
                    Contains("field 'obstacles' must be true or false, not \"yes\""));
  std::filesystem::remove_all(scratchDir());
}

TEST_CASE("A learn's parameter search is stored in model.json as 'auto', checked against the model on load",
          "[fml_io][model][search]") {
  using Dense2 = engine::DenseGrid<double, 2>;
  const auto experience = fml::syntheticDemonstrations<2>(3, 120, 9);
  fml::WorkspaceSpec<2> spec;
  spec.cells = engine::Coord<2>{64, 48};
  const auto g = fml::makeWorkspace<2>(experience.bounds(), spec);
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 4;
  o.autoParameters = true;
  o.search.aois = {2, 4, 6};
  o.search.sats = {0.05, 0.1};
  o.search.maxCandidates = 3;
  const auto model = fml::FmlModel<2>::learn(experience, g, o);
  REQUIRE(model.report().search);
  const auto dir = scratchDir() / "searched";
  std::filesystem::remove_all(dir);
  fml_io::saveModel(model, dir.string());
  const std::string file = (dir / "model.json").string();
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  CHECK_THAT(text, Contains("\"auto\"") && Contains("\"tried\"") && Contains("\"folds\": 3"));
  const auto loaded = fml_io::loadModel<Dense2>(dir.string());
  CHECK(loaded.model.options().aoi == model.report().search->aoi);
  // A record that names another setting than the model's is refused by name.
  const std::string aoiKey = "\"aoi\": " + engine::exactString(model.report().search->aoi);
  const auto at = text.find(aoiKey, text.find("\"auto\""));
  REQUIRE(at != std::string::npos);
  std::string tampered = text;
  tampered.replace(at, aoiKey.size(), "\"aoi\": 17");
  std::ofstream(file) << tampered;
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(dir.string()),
                    Contains("field 'auto': the search record's aoi is 17, but the model's aoi is " +
                             engine::exactString(model.options().aoi)));
  // A loaded model keeps its record: saved again, model.json says the same.
  std::ofstream(file) << text;
  const auto again = fml_io::loadModel<Dense2>(dir.string());
  REQUIRE(again.model.report().search);
  const auto& r = *again.model.report().search;
  const auto& w = *model.report().search;
  CHECK((r.score == w.score && r.startScore == w.startScore && r.folds == w.folds && r.learns == w.learns &&
         r.stop == w.stop && r.tried.size() == w.tried.size()));
  for (std::size_t i = 0; i < r.tried.size(); ++i) {
    CHECK((r.tried[i].aoi == w.tried[i].aoi && r.tried[i].score == w.tried[i].score &&
           r.tried[i].reached == w.tried[i].reached && r.tried[i].failure == w.tried[i].failure));
  }
  // Malformed records: refused by field, each an IoError.
  auto withAuto = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto where = t.find(from, t.find("\"auto\""));
    REQUIRE(where != std::string::npos);
    t.replace(where, from.size(), to);
    std::ofstream(file) << t;
  };
  withAuto("\"tried\": [", "\"tried\": 5, \"x\": [");
  CHECK_THROWS_AS(fml_io::loadModel<Dense2>(dir.string()), IoError);
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(dir.string()), Contains("field 'auto' field 'tried' must be an array"));
  withAuto("\"stop\": \"", "\"stop\": \"never");
  CHECK_THROWS_AS(fml_io::loadModel<Dense2>(dir.string()), IoError);
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(dir.string()), Contains("'stop'") && Contains("got 'never"));
  withAuto("\"folds\": 3", "\"folds\": 1e300");
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(dir.string()), Contains("field 'folds' must hold integers"));
  withAuto("\"folds\": 3", "\"folds\": 1");
  CHECK_THROWS_AS(fml_io::loadModel<Dense2>(dir.string()), IoError);
  CHECK_THROWS_WITH(fml_io::loadModel<Dense2>(dir.string()), Contains("field 'folds' is 1; it must lie in [2,"));
  // A search cancelled before any feasible setting records no score (null): still a model.
  withAuto("\"score\": " + engine::exactString(w.score), "\"score\": null");
  CHECK(std::isinf(fml_io::loadModel<Dense2>(dir.string()).model.report().search->score));
  std::filesystem::remove_all(scratchDir());
}
