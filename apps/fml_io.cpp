#include "fml_io.hpp"
#include "input_file.hpp"

#include "demo_io.hpp"
#include "npy_io.hpp"
#include "png_image.hpp"
#include "staged_outputs.hpp"

#include "eikon/engine/grid_convert.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <type_traits>
#include <fstream>
#include <sstream>
#include <limits>

namespace eikon::apps {

namespace {

template <int N>
engine::WorldPoint<N> worldPoint(const std::vector<double>& v, const std::string& what) {
  if (v.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " has " + std::to_string(v.size()) + " coordinates, the workspace " + std::to_string(N));
  }
  engine::WorldPoint<N> p;
  for (int a = 0; a < N; ++a) p[a] = v[static_cast<std::size_t>(a)];
  return p;
}

// "a:b" → the two halves as points.
std::pair<std::vector<double>, std::vector<double>> splitPair(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InvalidArgument(what + " '" + text + "' needs the form A:B");
  return {parsePoint(text.substr(0, colon), what), parsePoint(text.substr(colon + 1), what)};
}

template <int N>
std::vector<std::int64_t> npyShape(const engine::GridGeometry<N>& g) {
  return std::vector<std::int64_t>(g.shape().begin(), g.shape().end());
}

template <class GridT>
constexpr bool isTiled = !engine::isDenseGrid<GridT>;

// A field on disk: NAME.npy (the grid's shape) for dense grids; for tiled
// grids the allocated tiles only, NAME.tiles.npy (tiles x cells-per-tile, in
// the tile's own row-major order) and NAME.tile_index.npy, with the uniform
// value of the rest in model.json.
template <class GridT>
void writeField(StagedOutputs& outputs, const std::string& dir, const std::string& name, const GridT& f,
                nlohmann::json& uniforms) {
  constexpr int N = GridT::dims;
  if constexpr (!isTiled<GridT>) {
    std::vector<double> values(f.values().begin(), f.values().end());
    writeNpy(outputs.stage(dir + "/" + name + ".npy"), npyShape<N>(f.geometry()), values.data());
  } else {
    const auto tiles = f.allocatedTileList();
    constexpr auto cells = GridT::LayoutType::tileCells;
    std::vector<double> values, index;
    values.reserve(tiles.size() * static_cast<std::size_t>(cells));
    for (engine::Index t : tiles) {
      const auto* data = f.tileData(t);
      values.insert(values.end(), data, data + cells);
      index.push_back(static_cast<double>(t));
    }
    writeNpy(outputs.stage(dir + "/" + name + ".tiles.npy"), {static_cast<std::int64_t>(tiles.size()), cells},
             values.data());
    writeNpy(outputs.stage(dir + "/" + name + ".tile_index.npy"), {static_cast<std::int64_t>(tiles.size())},
             index.data());
    // JSON has no infinity: +inf (an unreached T) is stored as the string "inf".
    const double u = static_cast<double>(f.uniformValue());
    uniforms[name] = std::isfinite(u) ? nlohmann::json(u) : nlohmann::json(u > 0 ? "inf" : "-inf");
  }
}

// The file a field is read from, for messages.
template <class GridT>
std::string fieldPath(const std::string& dir, const std::string& name) {
  return dir + "/" + name + (isTiled<GridT> ? ".tiles.npy" : ".npy");
}

template <class GridT>
GridT readField(const std::string& dir, const std::string& name, const engine::GridGeometry<GridT::dims>& g,
                const nlohmann::json& uniforms) {
  if constexpr (!isTiled<GridT>) {
    const std::string path = dir + "/" + name + ".npy";
    NpyArray a = readNpy(path);
    if (a.shape != npyShape<GridT::dims>(g)) {
      throw IoError(path + ": its shape does not match the model's grid " + engine::shapeString<GridT::dims>(g.shape()));
    }
    GridT f(g);
    std::copy(a.values.begin(), a.values.end(), f.data());
    return f;
  } else {
    const std::string tilesPath = dir + "/" + name + ".tiles.npy", indexPath = dir + "/" + name + ".tile_index.npy";
    double uniform = 0;
    if (uniforms.contains(name) && uniforms[name].is_number()) {
      uniform = uniforms[name].get<double>();
    } else if (uniforms.contains(name) && uniforms[name] == "inf") {
      uniform = std::numeric_limits<double>::infinity();
    } else {
      throw IoError(dir + "/model.json field 'uniform': no uniform value (a number or \"inf\") for the tiled field " +
                    name);
    }
    GridT f(g, uniform);
    const NpyArray values = readNpy(tilesPath), index = readNpy(indexPath);
    constexpr auto cells = GridT::LayoutType::tileCells;
    if (values.shape.size() != 2 || values.shape[1] != cells || index.shape.size() != 1 || index.shape[0] != values.shape[0]) {
      throw IoError(tilesPath + ": tiles do not match the model's tile size or its tile index");
    }
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(f.tileCount()), 0);
    for (std::size_t k = 0; k < index.values.size(); ++k) {
      const double t = index.values[k];
      if (!(t >= 0 && t < static_cast<double>(f.tileCount()) && t == std::floor(t))) {
        throw IoError(indexPath + ": entry " + std::to_string(k) + " is " + engine::exactString(t) +
                      ", not a tile of the grid (0 to " + std::to_string(f.tileCount() - 1) + ")");
      }
      if (seen[static_cast<std::size_t>(t)]++) {
        throw IoError(indexPath + ": tile " + engine::exactString(t) + " is listed twice (entry " + std::to_string(k) + ")");
      }
      const auto base = static_cast<engine::Index>(t) << GridT::LayoutType::tileBits;
      for (engine::Index l = 0; l < cells; ++l) f.set(base + l, values.values[k * static_cast<std::size_t>(cells) + static_cast<std::size_t>(l)]);
    }
    return f;
  }
}

// Typed access to model.json: every missing field or wrong type is an
// IoError naming the file and the field (never a raw nlohmann exception).
class ModelJson {
 public:
  ModelJson(const nlohmann::json& j, std::string file) : j_(j), file_(std::move(file)) {
    if (!j_.is_object()) fail("", "is not a JSON object");
  }
  const std::string& file() const { return file_; }
  std::string field(const std::string& key) const { return file_ + " field '" + key + "'"; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw IoError(key.empty() ? file_ + ": " + problem : field(key) + " " + problem);
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& at(const std::string& key) const {
    if (!j_.contains(key)) fail(key, "is missing");
    return j_[key];
  }
  double number(const std::string& key) const {
    const auto& v = at(key);
    if (!v.is_number()) fail(key, "must be a number, not " + v.dump());
    return v.get<double>();
  }
  std::string string(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_string()) fail(key, "must be a string, not " + v.dump());
    return v.get<std::string>();
  }
  std::string choice(const std::string& key, const std::string& fallback, std::initializer_list<const char*> allowed) const {
    const std::string v = string(key, fallback);
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return v;
      list += list.empty() ? "" : ", ";
      list += a;
    }
    fail(key, "is '" + v + "'; it must be one of " + list);
  }
  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_boolean()) fail(key, "must be true or false, not " + v.dump());
    return v.get<bool>();
  }
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
    return integerValue(at(key), key, lo, hi);
  }
  std::vector<double> numbers(const std::string& key, std::size_t n) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != n) fail(key, "must be an array of " + std::to_string(n) + " numbers, not " + v.dump());
    std::vector<double> out;
    for (const auto& x : v) {
      if (!x.is_number()) fail(key, "must hold numbers, not " + x.dump());
      out.push_back(x.get<double>());
    }
    return out;
  }
  std::vector<std::int64_t> integers(const std::string& key, std::size_t n, std::int64_t lo, std::int64_t hi) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != n) fail(key, "must be an array of " + std::to_string(n) + " integers, not " + v.dump());
    std::vector<std::int64_t> out;
    for (const auto& x : v) out.push_back(integerValue(x, key, lo, hi));
    return out;
  }

 private:
  std::int64_t integerValue(const nlohmann::json& v, const std::string& key, std::int64_t lo, std::int64_t hi) const {
    if (!v.is_number_integer()) fail(key, "must hold integers, not " + v.dump());
    const auto x = v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                       ? hi + 1
                       : v.get<std::int64_t>();
    return engine::requireInRange(x, lo, hi, field(key));
  }
  const nlohmann::json& j_;
  std::string file_;
};

nlohmann::json readJson(const std::string& file) {
  requireInputFile(file, maxJsonInputBytes, "model");
  std::ifstream in(file);
  if (!in) throw IoError("cannot open " + file + " (is the folder a learned model?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(file + ": not valid JSON: " + e.what());
  }
}

std::string paramString(const solvers::ParamSet& params) {
  std::string out;
  for (const auto& [k, v] : params.values()) {
    if (!out.empty()) out += ',';
    out.append(k).append("=").append(v);
  }
  return out;
}

}  // namespace

template <int N>
engine::DenseGrid<std::uint8_t, N> obstacleMask(const ObstacleArgs& args, const engine::GridGeometry<N>& g) {
  engine::DenseGrid<std::uint8_t, N> mask(g, 0);
  const engine::DenseLayout<N>& layout = mask.layout();
  if (!args.file.empty()) {
    const std::string& f = args.file;
    if (f.size() >= 4 && f.compare(f.size() - 4, 4, ".png") == 0) {
      if constexpr (N != 2) {
        throw InvalidArgument("a PNG obstacle map is 2-D; give an .npy occupancy grid for " + std::to_string(N) + "-D");
      } else {
        const GreyImage img = readPngGrey(f);
        // The picture spans the workspace: x to the right, y upwards.
        for (engine::Index i = 0; i < mask.size(); ++i) {
          const engine::Coord<2> c = layout.cellOf(i);
          const auto px = static_cast<int>((static_cast<double>(c[0]) + 0.5) / static_cast<double>(g.extent(0)) * img.width);
          const auto py = static_cast<int>((static_cast<double>(c[1]) + 0.5) / static_cast<double>(g.extent(1)) * img.height);
          const int row = img.height - 1 - std::min(py, img.height - 1);
          const int col = std::min(px, img.width - 1);
          if (img.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(col)] < 128) mask[i] = 1;
        }
      }
    } else if (f.size() >= 4 && f.compare(f.size() - 4, 4, ".npy") == 0) {
      const NpyArray a = readNpy(f);
      if (a.shape != npyShape(g)) {
        throw InvalidArgument(f + ": occupancy grid shape does not match the workspace grid " + engine::shapeString<N>(g.shape()));
      }
      for (engine::Index i = 0; i < mask.size(); ++i) {
        const double v = a.values[static_cast<std::size_t>(i)];
        if (std::isnan(v)) throw InvalidArgument(f + ": occupancy value is NaN");
        mask[i] = v != 0.0 ? 1 : 0;
      }
    } else {
      throw InvalidArgument("obstacle file '" + f + "' must be a .png or an .npy");
    }
  }
  for (const std::string& box : args.boxes) {
    auto [lo, hi] = splitPair(box, "obstacle box");
    const auto a = worldPoint<N>(lo, "obstacle box corner"), b = worldPoint<N>(hi, "obstacle box corner");
    for (engine::Index i = 0; i < mask.size(); ++i) {
      const engine::WorldPoint<N> p = g.worldOf(layout.cellOf(i));
      bool inside = true;
      for (int k = 0; k < N; ++k) inside = inside && p[k] >= std::min(a[k], b[k]) && p[k] <= std::max(a[k], b[k]);
      if (inside) mask[i] = 1;
    }
  }
  for (const std::string& ball : args.balls) {
    auto [centre, radius] = splitPair(ball, "obstacle ball");
    const auto c = worldPoint<N>(centre, "obstacle ball centre");
    if (radius.size() != 1 || !(radius[0] > 0)) throw InvalidArgument("obstacle ball '" + ball + "' needs a positive radius");
    for (engine::Index i = 0; i < mask.size(); ++i) {
      if ((g.worldOf(layout.cellOf(i)) - c).norm() <= radius[0]) mask[i] = 1;
    }
  }
  return mask;
}

template <class GridT>
void saveModel(StagedOutputs& outputs, const std::string& dir, const fml::FmlModel<GridT::dims, GridT>& model,
               const std::vector<std::string>& names, const fml::SpeedProfile<GridT::dims>* speed) {
  constexpr int N = GridT::dims;
  const auto& g = model.geometry();
  const auto shape = npyShape(g);
  nlohmann::json uniforms = nlohmann::json::object();
  writeField(outputs, dir, "F", model.velocity(), uniforms);
  writeField(outputs, dir, "F_demo", model.demoVelocity(), uniforms);
  writeField(outputs, dir, "T", model.arrival(), uniforms);
  if (speed) writeNpy(outputs.stage(dir + "/speed.npy"), shape, speed->cellSpeeds().data());
  if (model.obstacles()) {
    GridT occ(g, 0.0);
    const auto& m = *model.obstacles();
    m.layout().forEachIndex([&](engine::Index i) {
      if (m.get(i)) occ.set(i, 1.0);
    });
    writeField(outputs, dir, "obstacles", occ, uniforms);
  }
  const auto& o = model.options();
  nlohmann::json j;
  j["format"] = "eikon-fml-model";
  j["version"] = 1;
  j["dims"] = N;
  j["grid"] = shape;
  j["tiled"] = isTiled<GridT>;
  if constexpr (isTiled<GridT>) {
    j["tile_side"] = GridT::LayoutType::tileSide;
    j["uniform"] = uniforms;
  }
  j["spacing"] = std::vector<double>(g.spacing().begin(), g.spacing().end());
  j["origin"] = std::vector<double>(g.origin().data(), g.origin().data() + N);
  j["goal"] = std::vector<double>(model.goal().data(), model.goal().data() + N);
  j["coordinates"] = names;
  j["aoi"] = o.aoi;
  j["sat"] = o.sat;
  j["solver"] = o.solver;
  j["solver_params"] = paramString(o.solverParams);
  j["first_wave"] = o.firstWave == fml::FirstWave::Exact ? "exact" : "solver";
  j["obstacle_distance"] = model.obstacleDistance();
  j["variant"] = o.variant == fml::Variant::Authors ? "authors" : "paper";
  j["learn_seconds"] = model.report().seconds;
  j["speed"] = speed != nullptr;
  j["obstacles"] = model.obstacles().has_value();
  writeFileChecked(outputs.stage(dir + "/model.json"), j.dump(2) + "\n");
}

namespace {

ModelJson checkedModelJson(const nlohmann::json& j, const std::string& file) {
  ModelJson m(j, file);
  if (m.string("format", "") != "eikon-fml-model") m.fail("format", "is not \"eikon-fml-model\": not an eikon FML model");
  m.integer("version", 1, 1);
  return m;
}

}  // namespace

int modelDims(const std::string& dir) {
  const std::string file = dir + "/model.json";
  const nlohmann::json j = readJson(file);
  return static_cast<int>(checkedModelJson(j, file).integer("dims", 2, 4));
}

bool modelTiled(const std::string& dir) {
  const std::string file = dir + "/model.json";
  const nlohmann::json j = readJson(file);
  return checkedModelJson(j, file).boolean("tiled", false);
}

bool isModelEntry(const std::string& name) {
  if (name == "model.json" || name == "figure.png") return true;
  for (const char* field : {"F", "F_demo", "T", "obstacles", "speed"}) {
    for (const char* suffix : {".npy", ".tiles.npy", ".tile_index.npy"}) {
      if (name == std::string(field) + suffix) return true;
    }
  }
  return false;
}

bool isModelDirectory(const std::string& dir) {
  try {
    (void)modelDims(dir);
    return true;
  } catch (const Error&) {
    return false;
  }
}

template <class GridT>
StoredModel<GridT> loadModel(const std::string& dir) {
  constexpr int N = GridT::dims;
  const std::string file = dir + "/model.json";
  const nlohmann::json json = readJson(file);
  const ModelJson j = checkedModelJson(json, file);
  if (j.integer("dims", 2, 4) != N) j.fail("dims", "is not " + std::to_string(N));
  if (j.boolean("tiled", false) != isTiled<GridT>) j.fail("tiled", "differs from the grid kind asked for");
  nlohmann::json uniforms = nlohmann::json::object();
  if constexpr (isTiled<GridT>) {
    const auto side = GridT::LayoutType::tileSide;
    j.integer("tile_side", side, side);
    uniforms = j.at("uniform");
    if (!uniforms.is_object()) j.fail("uniform", "must be an object");
  }
  const auto shapeV = j.integers("grid", N, 1, std::numeric_limits<std::int32_t>::max());
  const auto spacingV = j.numbers("spacing", N);
  const auto originV = j.numbers("origin", N);
  const auto goalV = j.numbers("goal", N);
  engine::Coord<N> shape;
  std::array<double, N> spacing;
  for (int a = 0; a < N; ++a) {
    shape[a] = shapeV[static_cast<std::size_t>(a)];
    spacing[a] = engine::requireSpacing(spacingV[static_cast<std::size_t>(a)], j.field("spacing"));
    engine::requireCoordinate(originV[static_cast<std::size_t>(a)], j.field("origin"));
    engine::requireCoordinate(goalV[static_cast<std::size_t>(a)], j.field("goal"));
  }
  const engine::GridGeometry<N> g(shape, spacing, worldPoint<N>(originV, "origin"));
  fml::LearnOptions o;
  o.aoi = fml::checkAoi(j.number("aoi"), j.field("aoi"));
  o.sat = j.number("sat");
  fml::checkSaturation(o.sat, j.field("sat"));
  o.solver = j.string("solver", "");
  try {
    o.solverParams = solvers::ParamSet::parse(j.string("solver_params", ""));
    (void)solvers::Registry::global().create<GridT>(o.solver, o.solverParams);  // a known solver, known parameters
  } catch (const InvalidArgument& e) {
    throw IoError(j.field("solver") + " / 'solver_params': " + e.what());
  }
  o.firstWave = j.choice("first_wave", "solver", {"solver", "exact"}) == "exact" ? fml::FirstWave::Exact
                                                                                  : fml::FirstWave::Solver;
  o.obstacleDistance = j.has("obstacle_distance") ? j.number("obstacle_distance") : 0.0;
  if (o.obstacleDistance != 0.0) fml::checkObstacleDistance(o.obstacleDistance, j.field("obstacle_distance"));
  o.variant = j.choice("variant", "paper", {"paper", "authors"}) == "authors" ? fml::Variant::Authors : fml::Variant::Paper;
  std::vector<std::string> names;
  if (j.has("coordinates")) {
    const auto& c = j.at("coordinates");
    if (!c.is_array() || c.size() != static_cast<std::size_t>(N)) j.fail("coordinates", "must be an array of " + std::to_string(N) + " names");
    for (const auto& n : c) {
      if (!n.is_string()) j.fail("coordinates", "must hold strings, not " + n.dump());
      names.push_back(n.get<std::string>());
    }
  } else {
    for (int a = 0; a < N; ++a) {
      std::string n = "x";
      n += std::to_string(a + 1);
      names.push_back(std::move(n));
    }
  }

  // Each field is checked against its range as it is read, naming its file.
  auto field = [&](const char* name, double lo, double hi) {
    GridT f = readField<GridT>(dir, name, g, uniforms);
    fml::requireFieldInRange(f, lo, hi, fieldPath<GridT>(dir, name));
    return f;
  };
  using Model = fml::FmlModel<N, GridT>;
  std::optional<typename Model::Mask> obstacles;
  if (j.boolean("obstacles", false)) {
    const GridT occ = field("obstacles", 0.0, 1.0);
    typename Model::Mask m(g, 0);
    m.layout().forEachIndex([&](engine::Index i) {
      if (occ.get(i) != 0.0) m.set(i, 1);
    });
    obstacles = std::move(m);
  }
  GridT demo = field("F_demo", o.sat, 1.0);
  GridT velocity = field("F", 0.0, 1.0);
  GridT arrival = field("T", 0.0, std::numeric_limits<double>::infinity());
  auto model = [&] {
    try {
      return Model::fromFields(std::move(demo), std::move(velocity), std::move(arrival), worldPoint<N>(goalV, "goal"), o,
                               std::move(obstacles));
    } catch (const InvalidArgument& e) {
      throw IoError(dir + ": " + e.what());
    }
  }();
  std::optional<fml::SpeedProfile<N>> speed;
  if (j.boolean("speed", false)) {
    try {
      speed.emplace(readField<engine::DenseGrid<double, N>>(dir, "speed", g, uniforms));
    } catch (const InvalidArgument& e) {
      throw IoError(dir + "/speed.npy: " + e.what());
    }
  }
  return StoredModel<GridT>{std::move(model), std::move(names), std::move(speed)};
}

// Values in C order over the grid's cells, whatever the grid's index scheme.
template <class GridT>
std::vector<double> cOrder(const GridT& grid) {
  const auto dense = engine::convertGrid<engine::DenseGrid<double, GridT::dims>>(grid);
  return std::vector<double>(dense.values().begin(), dense.values().end());
}

template <class GridT>
Figure fmlFigure(const fml::FmlModel<2, GridT>& model, const fml::Experience<2>* experience,
                 const std::vector<std::vector<engine::WorldPoint<2>>>& highlighted, int lattice) {
  const auto& g = model.geometry();
  const std::int64_t rows = g.extent(0), cols = g.extent(1);
  const int ppc = static_cast<int>(std::max<std::int64_t>(1, 900 / std::max(rows, cols)));
  Figure fig(rows, cols, ppc, g.origin()[0], g.origin()[1], g.spacing()[0], g.spacing()[1]);
  fig.drawScalar(cOrder(model.velocity()), 0.0, 1.0);
  if (model.obstacles()) {
    const auto m = cOrder(*model.obstacles());
    fig.drawObstacles(std::vector<std::uint8_t>(m.begin(), m.end()));
  }
  if (model.options().fullArrival) fig.drawContours(cOrder(model.arrival()), 20, colours::blue);
  auto toPixels = [](const std::vector<engine::WorldPoint<2>>& path) {
    std::vector<std::array<double, 2>> out;
    for (const auto& p : path) out.push_back({p[0], p[1]});
    return out;
  };
  for (int a = 0; a < lattice; ++a) {
    for (int b = 0; b < lattice; ++b) {
      const engine::Coord<2> c{(rows - 1) * a / (lattice - 1), (cols - 1) * b / (lattice - 1)};
      const auto r = model.reproduce(g.worldOf(c));
      if (r.path.size() > 1) fig.drawPolyline(toPixels(r.path), colours::cyan, 1);
    }
  }
  if (experience) {
    for (const auto& d : experience->demonstrations()) fig.drawPolyline(toPixels(d.points), colours::orange, 2);
  }
  for (const auto& path : highlighted) fig.drawPolyline(toPixels(path), colours::magenta, 2);
  fig.drawMarker({model.goal()[0], model.goal()[1]}, colours::red, 4);
  return fig;
}

template Figure fmlFigure<engine::DenseGrid2d>(const fml::FmlModel<2, engine::DenseGrid2d>&, const fml::Experience<2>*,
                                               const std::vector<std::vector<engine::WorldPoint<2>>>&, int);
template Figure fmlFigure<engine::TiledGrid2d>(const fml::FmlModel<2, engine::TiledGrid2d>&, const fml::Experience<2>*,
                                               const std::vector<std::vector<engine::WorldPoint<2>>>&, int);

void writePathsCsv(const std::string& path, const std::vector<std::string>& names,
                   const std::vector<std::vector<std::vector<double>>>& paths,
                   const std::vector<std::vector<double>>* times) {
  std::ostringstream out;
  out.precision(17);
  out << "start,step";
  if (times) out << ",t";
  for (const auto& n : names) out << "," << n;
  out << "\n";
  for (std::size_t s = 0; s < paths.size(); ++s) {
    for (std::size_t k = 0; k < paths[s].size(); ++k) {
      out << s << "," << k;
      if (times) out << "," << (*times)[s][k];
      for (double v : paths[s][k]) out << "," << v;
      out << "\n";
    }
  }
  writeFileChecked(path, out.str());
}

#define EIKON_APPS_FML_IO(N)                                                                                     \
  template engine::DenseGrid<std::uint8_t, N> obstacleMask<N>(const ObstacleArgs&, const engine::GridGeometry<N>&); \
  template void saveModel<engine::DenseGrid<double, N>>(StagedOutputs&, const std::string&,                        \
                                                        const fml::FmlModel<N, engine::DenseGrid<double, N>>&,     \
                                                        const std::vector<std::string>&, const fml::SpeedProfile<N>*); \
  template void saveModel<engine::TiledGrid<double, N>>(StagedOutputs&, const std::string&,                        \
                                                        const fml::FmlModel<N, engine::TiledGrid<double, N>>&,     \
                                                        const std::vector<std::string>&, const fml::SpeedProfile<N>*); \
  template StoredModel<engine::DenseGrid<double, N>> loadModel<engine::DenseGrid<double, N>>(const std::string&); \
  template StoredModel<engine::TiledGrid<double, N>> loadModel<engine::TiledGrid<double, N>>(const std::string&);
EIKON_APPS_FML_IO(2)
EIKON_APPS_FML_IO(3)
EIKON_APPS_FML_IO(4)
#undef EIKON_APPS_FML_IO

}  // namespace eikon::apps
