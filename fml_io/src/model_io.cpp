#include "eikon/fml_io/model_io.hpp"

#include "model_json.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"
#include "eikon/fml_io/checked_files.hpp"
#include "eikon/fml_io/npy_io.hpp"
#include "eikon/fml_io/report_json.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/solvers/metric_stencil.hpp"
#include "eikon/solvers/registry.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <type_traits>

namespace eikon::fml_io {

using detail::ModelJson;

namespace {

template <int N>
engine::WorldPoint<N> worldPoint(const std::vector<double>& v) {
  engine::WorldPoint<N> p;
  for (int a = 0; a < N; ++a) p[a] = v[static_cast<std::size_t>(a)];
  return p;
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
void writeField(const OutputPathFn& outputPath, const std::string& dir, const std::string& name, const GridT& f,
                nlohmann::json& uniforms) {
  constexpr int N = GridT::dims;
  if constexpr (!isTiled<GridT>) {
    std::vector<double> values(f.values().begin(), f.values().end());
    writeNpy(outputPath(dir + "/" + name + ".npy"), npyShape<N>(f.geometry()), values.data());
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
    writeNpy(outputPath(dir + "/" + name + ".tiles.npy"), {static_cast<std::int64_t>(tiles.size()), cells},
             values.data());
    writeNpy(outputPath(dir + "/" + name + ".tile_index.npy"), {static_cast<std::int64_t>(tiles.size())},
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

// The metric's entries as fields: metric_IJ for i <= j, in SymMatrix's order (m00, m01, ...).
template <int N>
std::vector<std::string> metricFieldNames() {
  std::vector<std::string> names;
  for (int i = 0; i < N; ++i) {
    for (int j = i; j < N; ++j) names.push_back("metric_" + std::to_string(i) + std::to_string(j));
  }
  return names;
}

template <class GridT, class MetricT>
void writeMetric(const OutputPathFn& path, const std::string& dir, const MetricT& metric, nlohmann::json& uniforms) {
  constexpr int N = GridT::dims;
  const auto names = metricFieldNames<N>();
  const engine::SymMatrix<N> identity = engine::SymMatrix<N>::scaledIdentity(1.0);
  for (int k = 0; k < engine::SymMatrix<N>::entries; ++k) {
    // Off the tube the metric is I: its entry is the component's uniform value (a tiled grid stores no tile there).
    GridT entry(metric.layout(), identity.v[static_cast<std::size_t>(k)]);
    metric.layout().forEachIndex([&](engine::Index i) { entry.set(i, metric.get(i).v[static_cast<std::size_t>(k)]); });
    writeField(path, dir, names[static_cast<std::size_t>(k)], entry, uniforms);
  }
}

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

// model.json's description of a model: everything but the fields.
template <int N, class GridT>
nlohmann::json describeModel(const fml::FmlModel<N, GridT>& model, const std::vector<std::string>& names, bool speed,
                             const nlohmann::json& uniforms) {
  const auto& g = model.geometry();
  const auto& o = model.options();
  nlohmann::json j;
  j["format"] = "eikon-fml-model";
  // Version 2: an anisotropic model (its metric fields); an older reader must refuse it, not drop the metric.
  j["version"] = o.metric == fml::MetricKind::Anisotropic ? 2 : 1;
  j["dims"] = N;
  j["grid"] = npyShape(g);
  j["tiled"] = isTiled<GridT>;
  if constexpr (isTiled<GridT>) {
    j["tile_side"] = GridT::LayoutType::tileSide;
    j["uniform"] = uniforms;
  }
  j["spacing"] = std::vector<double>(g.spacing().begin(), g.spacing().end());
  j["origin"] = std::vector<double>(g.origin().data(), g.origin().data() + N);
  if (g.anyPeriodic()) j["periodic"] = g.periodicity();
  j["goal"] = std::vector<double>(model.goal().data(), model.goal().data() + N);
  if (!names.empty()) j["coordinates"] = names;
  j["aoi"] = o.aoi;
  j["sat"] = o.sat;
  j["solver"] = o.solver;
  j["solver_params"] = paramString(o.solverParams);
  j["first_wave"] = o.firstWave == fml::FirstWave::Exact ? "exact" : "solver";
  j["obstacle_distance"] = model.obstacleDistance();
  j["variant"] = o.variant == fml::Variant::Authors ? "authors" : "paper";
  j["metric"] = std::string(fml::toString(o.metric));
  if (o.metric == fml::MetricKind::Anisotropic) j["anisotropy"] = o.anisotropy;
  j["learn_seconds"] = model.report().seconds;
  j["speed"] = speed;
  j["obstacles"] = model.obstacles().has_value();
  if (model.report().search) j["auto"] = nlohmann::json::parse(parameterSearchJson(*model.report().search));
  return j;
}

// Without a caller's mapping the files go straight into DIR, made if missing.
OutputPathFn inPlace(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create the model directory '" + dir + "': " + ec.message());
  return [](const std::string& path) { return path; };
}

}  // namespace

template <int N, class GridT>
void saveModel(const fml::FmlModel<N, GridT>& model, const std::string& dir, const std::vector<std::string>& names,
               const std::type_identity_t<fml::SpeedProfile<N>>* speed, const OutputPathFn& outputPath) {
  if (!names.empty() && names.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument("saveModel: " + std::to_string(names.size()) + " coordinate names for a " +
                          std::to_string(N) + "-D model");
  }
  const OutputPathFn path = outputPath ? outputPath : inPlace(dir);
  const auto& g = model.geometry();
  nlohmann::json uniforms = nlohmann::json::object();
  writeField(path, dir, "F", model.velocity(), uniforms);
  writeField(path, dir, "F_demo", model.demoVelocity(), uniforms);
  writeField(path, dir, "T", model.arrival(), uniforms);
  if (speed) writeNpy(path(dir + "/speed.npy"), npyShape(g), speed->cellSpeeds().data());
  if (model.obstacles()) {
    GridT occ(g, 0.0);
    const auto& m = *model.obstacles();
    m.layout().forEachIndex([&](engine::Index i) {
      if (m.get(i)) occ.set(i, 1.0);
    });
    writeField(path, dir, "obstacles", occ, uniforms);
  }
  if (model.metric()) writeMetric<GridT>(path, dir, *model.metric(), uniforms);
  writeFileChecked(path(dir + "/model.json"), describeModel(model, names, speed != nullptr, uniforms).dump(2) + "\n");
}

namespace {

ModelJson checkedModelJson(const nlohmann::json& j, const std::string& file) {
  ModelJson m(j, file);
  if (m.string("format", "") != "eikon-fml-model") m.fail("format", "is not \"eikon-fml-model\": not an eikon FML model");
  m.integer("version", 1, 2);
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
  std::vector<std::string> fields = {"F", "F_demo", "T", "obstacles", "speed"};
  for (const std::string& m : metricFieldNames<4>()) fields.push_back(m);  // every N's names are among 4-D's
  for (const std::string& field : fields) {
    for (const char* suffix : {".npy", ".tiles.npy", ".tile_index.npy"}) {
      if (name == field + suffix) return true;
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

namespace {

template <int N>
engine::GridGeometry<N> readGeometry(const ModelJson& j) {
  const auto shapeV = j.integers("grid", N, 1, std::numeric_limits<std::int32_t>::max());
  const auto spacingV = j.numbers("spacing", N);
  const auto originV = j.numbers("origin", N);
  const auto periodicV = j.booleans("periodic", N);
  engine::Coord<N> shape;
  std::array<double, N> spacing;
  engine::Periodicity<N> periodic{};
  for (int a = 0; a < N; ++a) {
    shape[a] = shapeV[static_cast<std::size_t>(a)];
    spacing[a] = engine::requireSpacing(spacingV[static_cast<std::size_t>(a)], j.field("spacing"));
    engine::requireCoordinate(originV[static_cast<std::size_t>(a)], j.field("origin"));
    periodic[a] = periodicV[static_cast<std::size_t>(a)];
    if (periodic[a] && shape[a] < engine::GridGeometry<N>::minPeriodicExtent) {
      j.fail("periodic", "makes axis " + std::to_string(a) + " periodic, but it has " + std::to_string(shape[a]) +
                             " cells; a periodic axis needs at least 3");
    }
  }
  return engine::GridGeometry<N>(shape, spacing, worldPoint<N>(originV), periodic);
}

template <int N>
engine::WorldPoint<N> readGoal(const ModelJson& j) {
  const auto goalV = j.numbers("goal", N);
  for (double x : goalV) engine::requireCoordinate(x, j.field("goal"));
  return worldPoint<N>(goalV);
}

// A distance or a time in model.json: finite and >= 0 (a score, seconds); null
// for a score stands for an infeasible setting.
double nonNegative(const ModelJson& j, const std::string& key, bool nullIsInfinite = false) {
  if (nullIsInfinite && j.at(key).is_null()) return std::numeric_limits<double>::infinity();
  const double v = j.number(key);
  if (!(std::isfinite(v) && v >= 0)) j.fail(key, "is " + engine::exactString(v) + "; it must be finite and >= 0");
  return v;
}

// "auto", the record of a parameter search, read whole; FmlModel::setSearchRecord
// checks that it names the model's own setting.
std::optional<fml::ParameterSearch> readSearchRecordFields(const ModelJson& model);

// A record's range errors, like its type errors, are IoErrors: it is a file's content.
std::optional<fml::ParameterSearch> readSearchRecord(const ModelJson& model) {
  try {
    return readSearchRecordFields(model);
  } catch (const InvalidArgument& e) {
    throw IoError(e.what());
  }
}

std::optional<fml::ParameterSearch> readSearchRecordFields(const ModelJson& model) {
  if (!model.has("auto")) return std::nullopt;
  const ModelJson a(model.at("auto"), model.field("auto"));
  fml::ParameterSearch s;
  s.aoi = a.number("aoi");
  s.sat = a.number("sat");
  s.anisotropy = a.number("anisotropy");
  s.score = nonNegative(a, "score", true);  // null: a search cancelled before any feasible setting
  s.startScore = nonNegative(a, "start_score", true);
  s.folds = static_cast<std::size_t>(a.integer("folds", 2, static_cast<std::int64_t>(fml::maxStartsPerBatch)));
  s.learns = static_cast<std::size_t>(a.integer("learns", 0, std::int64_t{1} << 40));
  s.seconds = nonNegative(a, "seconds");
  s.foldSeconds = nonNegative(a, "fold_seconds");
  if (!a.has("stop")) a.fail("stop", "is missing");
  s.stop = fml::parseSearchStop(a.string("stop", ""), a.field("stop"));
  const nlohmann::json& tried = a.at("tried");
  if (!tried.is_array() || tried.size() > static_cast<std::size_t>(fml::maxSearchCandidates)) {
    a.fail("tried", "must be an array of at most " + std::to_string(fml::maxSearchCandidates) + " settings");
  }
  for (std::size_t i = 0; i < tried.size(); ++i) {
    const ModelJson t(tried[i], a.field("tried") + " entry " + std::to_string(i));
    fml::SearchCandidate c;
    c.aoi = t.number("aoi");
    c.sat = t.number("sat");
    c.anisotropy = t.number("anisotropy");
    c.score = nonNegative(t, "score", true);
    c.reached = static_cast<std::size_t>(t.integer("reached", 0, static_cast<std::int64_t>(s.folds)));
    c.failure = t.string("failure", "");
    s.tried.push_back(std::move(c));
  }
  return s;
}

// The learn options, each with the check learning gives it.
template <class GridT>
fml::LearnOptions readOptions(const ModelJson& j) {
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
  o.metric = fml::parseMetricKind(j.choice("metric", "isotropic", {"isotropic", "anisotropic"}));
  const bool anisotropic = o.metric == fml::MetricKind::Anisotropic;
  if (j.integer("version", 1, 2) != (anisotropic ? 2 : 1)) {
    j.fail("version", anisotropic ? "is 1, but the model is anisotropic (version 2)"
                                  : "is 2, but the model is isotropic (version 1)");
  }
  if (anisotropic) {
    o.anisotropy = engine::checkAnisotropyRatio(j.number("anisotropy"), j.field("anisotropy"));
    if (!solvers::Registry::global().info(o.solver).traits.riemannian) {
      j.fail("solver", "is not riemannian, and the model is anisotropic");
    }
  } else if (j.has("anisotropy")) {
    j.fail("anisotropy", "is given, but the model is isotropic");
  }
  return o;
}

std::vector<std::string> readNames(const ModelJson& j, int n) {
  std::vector<std::string> names;
  if (!j.has("coordinates")) {
    for (int a = 0; a < n; ++a) names.push_back("x" + std::to_string(a + 1));
    return names;
  }
  const auto& c = j.at("coordinates");
  if (!c.is_array() || c.size() != static_cast<std::size_t>(n)) {
    j.fail("coordinates", "must be an array of " + std::to_string(n) + " names");
  }
  for (const auto& name : c) {
    if (!name.is_string()) j.fail("coordinates", "must hold strings, not " + name.dump());
    names.push_back(name.get<std::string>());
  }
  return names;
}

// The metric's entry fields, each a matrix the solvers accept (metricDefect), else an error naming file and cell.
template <class GridT>
typename GridT::template Rebind<engine::SymMatrix<GridT::dims>> readMetric(const std::string& dir,
                                                                          const engine::GridGeometry<GridT::dims>& g,
                                                                          const nlohmann::json& uniforms,
                                                                          double anisotropy) {
  constexpr int N = GridT::dims;
  const auto names = metricFieldNames<N>();
  std::vector<GridT> entries;
  for (const std::string& name : names) entries.push_back(readField<GridT>(dir, name, g, uniforms));
  typename GridT::template Rebind<engine::SymMatrix<N>> metric(entries.front().layout(),
                                                               engine::SymMatrix<N>::scaledIdentity(1.0));
  metric.layout().forEachIndex([&](engine::Index i) {
    engine::SymMatrix<N> m;
    for (std::size_t k = 0; k < entries.size(); ++k) m.v[k] = entries[k].get(i);
    std::string defect = solvers::metricDefect<N>(m);
    if (defect.empty()) defect = fml::learnedMetricDefect<N>(m, anisotropy);
    if (!defect.empty()) {
      throw IoError(dir + ": the metric (fields metric_IJ) at cell " + engine::toString<N>(metric.layout().cellOf(i)) +
                    ": " + defect);
    }
    metric.set(i, m);
  });
  return metric;
}

}  // namespace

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
  const engine::GridGeometry<N> g = readGeometry<N>(j);
  const engine::WorldPoint<N> goal = readGoal<N>(j);
  const fml::LearnOptions o = readOptions<GridT>(j);
  std::optional<fml::ParameterSearch> search = readSearchRecord(j);
  std::vector<std::string> names = readNames(j, N);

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
  std::optional<typename Model::MetricGrid> metric;
  if (o.metric == fml::MetricKind::Anisotropic) metric = readMetric<GridT>(dir, g, uniforms, o.anisotropy);
  auto model = [&] {
    try {
      return Model::fromFields(std::move(demo), std::move(velocity), std::move(arrival), goal, o, std::move(obstacles),
                               std::move(metric));
    } catch (const InvalidArgument& e) {
      throw IoError(dir + ": " + e.what());
    }
  }();
  try {
    model.setSearchRecord(std::move(search));
  } catch (const InvalidArgument& e) {
    throw IoError(j.field("auto") + ": " + e.what());
  }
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

#define EIKON_FML_IO_MODEL_IO(N)                                                                                        \
  template void saveModel<N, engine::DenseGrid<double, N>>(const fml::FmlModel<N, engine::DenseGrid<double, N>>&,       \
                                                           const std::string&, const std::vector<std::string>&,         \
                                                           const fml::SpeedProfile<N>*, const OutputPathFn&);           \
  template void saveModel<N, engine::TiledGrid<double, N>>(const fml::FmlModel<N, engine::TiledGrid<double, N>>&,       \
                                                           const std::string&, const std::vector<std::string>&,         \
                                                           const fml::SpeedProfile<N>*, const OutputPathFn&);           \
  template StoredModel<engine::DenseGrid<double, N>> loadModel<engine::DenseGrid<double, N>>(const std::string&);       \
  template StoredModel<engine::TiledGrid<double, N>> loadModel<engine::TiledGrid<double, N>>(const std::string&);
EIKON_FML_IO_MODEL_IO(2)
EIKON_FML_IO_MODEL_IO(3)
EIKON_FML_IO_MODEL_IO(4)
#undef EIKON_FML_IO_MODEL_IO

}  // namespace eikon::fml_io
