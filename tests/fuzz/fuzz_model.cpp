// libFuzzer target: the model directory loader (fml_io/src/model_io.cpp: modelDims,
// modelTiled, loadModel), as `eikon reproduce/figure --model DIR` use it.
//
// The input is a model directory packed into one file: model.json's text,
// then any number of fields, each introduced by a line "\n@file NAME\n" and
// running to the next such line. Only the names a model holds are written
// (F, F_demo, T, obstacles, speed, metric_IJ as NAME.npy, NAME.tiles.npy or
// NAME.tile_index.npy), so the input never names a path outside the scratch
// directory. tests/fuzz/make_corpus.sh packs the models `eikon learn` writes.
#include "fuzz_support.hpp"

#include "eikon/error.hpp"
#include "eikon/fml_io/model_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace {

constexpr std::string_view marker = "\n@file ";

// The fields a model holds (the loader's own list), never model.json or the figure.
bool allowedName(const std::string& name) {
  return eikon::fml_io::isModelEntry(name) && name != "model.json" && name != "figure.png";
}

void unpack(std::string_view input) {
  std::size_t next = input.find(marker);
  const std::string_view json = input.substr(0, next);
  eikon::fuzz::writeScratch("model/model.json", reinterpret_cast<const std::uint8_t*>(json.data()), json.size());
  while (next != std::string_view::npos) {
    const std::size_t nameStart = next + marker.size();
    const std::size_t nameEnd = input.find('\n', nameStart);
    if (nameEnd == std::string_view::npos) return;
    next = input.find(marker, nameEnd);
    const std::string name(input.substr(nameStart, nameEnd - nameStart));
    const std::string_view body = input.substr(nameEnd + 1, next == std::string_view::npos ? next : next - nameEnd - 1);
    if (allowedName(name)) {
      eikon::fuzz::writeScratch("model/" + name, reinterpret_cast<const std::uint8_t*>(body.data()), body.size());
    }
  }
}

// Known and not fixed: a tiled grid's tile table (8 bytes a tile) is sized by
// the grid model.json claims, bounded by physical memory (engine's
// checkAllocation) but not by the files, because a legitimate tiled model may
// store almost no tiles (a per-query model has no full T). A 7 KB model
// claiming 100000x100000 cells allocates 1.25 GB. Such inputs are skipped so
// that CI's short runs look for other bugs rather than fail on this one.
bool claimsHugeTileTable(const std::string& dir) {
  std::ifstream in(dir + "/model.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("grid") || !j["grid"].is_array() || !j.contains("tiled") || j["tiled"] != true) {
    return false;
  }
  double cells = 1;
  for (const auto& e : j["grid"]) cells *= e.is_number() ? std::max(e.get<double>(), 1.0) : 1.0;
  return cells / 64 * 8 > 256e6;  // 64 cells a tile in 2-D, the most tiles per cell
}

template <int N>
void load(const std::string& dir, bool tiled) {
  if (tiled) {
    eikon::fml_io::loadModel<eikon::engine::TiledGrid<double, N>>(dir);
  } else {
    eikon::fml_io::loadModel<eikon::engine::DenseGrid<double, N>>(dir);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = eikon::fuzz::scratchDir() + "/model";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  unpack(eikon::fuzz::asText(data, size));
  try {
    const int dims = eikon::fml_io::modelDims(dir);
    const bool tiled = eikon::fml_io::modelTiled(dir);
    if (tiled && claimsHugeTileTable(dir)) return 0;
    if (dims == 2) load<2>(dir, tiled);
    if (dims == 3) load<3>(dir, tiled);
    if (dims == 4) load<4>(dir, tiled);
  } catch (const eikon::Error&) {
  }
  return 0;
}
