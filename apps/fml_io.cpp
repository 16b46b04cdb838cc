#include "fml_io.hpp"

#include "demo_io.hpp"
#include "npy_io.hpp"
#include "png_image.hpp"
#include "staged_outputs.hpp"

#include "eikon/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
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

template <int N>
engine::DenseGrid<double, N> readField(const std::string& path, const engine::GridGeometry<N>& g) {
  NpyArray a = readNpy(path);
  if (a.shape != npyShape(g)) throw IoError(path + ": shape does not match the model's grid");
  engine::DenseGrid<double, N> f(g);
  std::copy(a.values.begin(), a.values.end(), f.data());
  return f;
}

std::vector<double> jsonNumbers(const nlohmann::json& j, const char* key, std::size_t n, const std::string& file) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != n) {
    throw IoError(file + ": '" + key + "' must be an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const auto& v : j[key]) {
    if (!v.is_number()) throw IoError(file + ": '" + key + "' must hold numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

nlohmann::json readJson(const std::string& file) {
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

template <int N>
void saveModel(StagedOutputs& outputs, const std::string& dir, const fml::FmlModel<N>& model,
               const std::vector<std::string>& names, const fml::SpeedProfile<N>* speed) {
  const auto& g = model.geometry();
  const auto shape = npyShape(g);
  writeNpy(outputs.stage(dir + "/F.npy"), shape, model.velocity().data());
  writeNpy(outputs.stage(dir + "/F_demo.npy"), shape, model.demoVelocity().data());
  writeNpy(outputs.stage(dir + "/T.npy"), shape, model.arrival().data());
  if (speed) writeNpy(outputs.stage(dir + "/speed.npy"), shape, speed->cellSpeeds().data());
  if (model.obstacles()) {
    std::vector<double> occ(model.obstacles()->values().begin(), model.obstacles()->values().end());
    writeNpy(outputs.stage(dir + "/obstacles.npy"), shape, occ.data());
  }
  const auto& o = model.options();
  nlohmann::json j;
  j["format"] = "eikon-fml-model";
  j["version"] = 1;
  j["dims"] = N;
  j["grid"] = shape;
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
  std::ofstream out(outputs.stage(dir + "/model.json"));
  out << j.dump(2) << "\n";
  if (!out) throw IoError("cannot write " + dir + "/model.json");
}

int modelDims(const std::string& dir) {
  const std::string file = dir + "/model.json";
  const nlohmann::json j = readJson(file);
  if (!j.contains("format") || j["format"] != "eikon-fml-model") throw IoError(file + ": not an eikon FML model");
  if (!j.contains("dims") || !j["dims"].is_number_integer()) throw IoError(file + ": 'dims' is missing");
  const int dims = j["dims"].get<int>();
  if (dims < 2 || dims > 4) throw IoError(file + ": dims " + std::to_string(dims) + " is not 2, 3 or 4");
  return dims;
}

template <int N>
StoredModel<N> loadModel(const std::string& dir) {
  const std::string file = dir + "/model.json";
  const nlohmann::json j = readJson(file);
  const auto shapeV = jsonNumbers(j, "grid", N, file);
  const auto spacingV = jsonNumbers(j, "spacing", N, file);
  const auto originV = jsonNumbers(j, "origin", N, file);
  const auto goalV = jsonNumbers(j, "goal", N, file);
  engine::Coord<N> shape;
  std::array<double, N> spacing;
  for (int a = 0; a < N; ++a) {
    shape[a] = static_cast<std::int64_t>(shapeV[static_cast<std::size_t>(a)]);
    spacing[a] = spacingV[static_cast<std::size_t>(a)];
  }
  const engine::GridGeometry<N> g(shape, spacing, worldPoint<N>(originV, "origin"));
  fml::LearnOptions o;
  try {
    o.aoi = j.at("aoi").get<double>();
    o.sat = j.at("sat").get<double>();
    o.solver = j.at("solver").get<std::string>();
    o.solverParams = solvers::ParamSet::parse(j.value("solver_params", std::string()));
    o.firstWave = j.value("first_wave", std::string("solver")) == "exact" ? fml::FirstWave::Exact : fml::FirstWave::Solver;
    o.obstacleDistance = j.value("obstacle_distance", 0.0);
    o.variant = j.value("variant", std::string("paper")) == "authors" ? fml::Variant::Authors : fml::Variant::Paper;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(file + ": " + e.what());
  }
  std::optional<engine::DenseGrid<std::uint8_t, N>> obstacles;
  if (j.value("obstacles", false)) {
    const auto occ = readField<N>(dir + "/obstacles.npy", g);
    engine::DenseGrid<std::uint8_t, N> m(g, 0);
    for (engine::Index i = 0; i < m.size(); ++i) m[i] = occ[i] != 0.0 ? 1 : 0;
    obstacles = std::move(m);
  }
  auto model = fml::FmlModel<N>::fromFields(readField<N>(dir + "/F_demo.npy", g), readField<N>(dir + "/F.npy", g),
                                            readField<N>(dir + "/T.npy", g), worldPoint<N>(goalV, "goal"), o,
                                            std::move(obstacles));
  std::vector<std::string> names;
  if (j.contains("coordinates")) names = j["coordinates"].get<std::vector<std::string>>();
  if (names.size() != static_cast<std::size_t>(N)) {
    names.clear();
    for (int a = 0; a < N; ++a) {
      std::string n = "x";
      n += std::to_string(a + 1);
      names.push_back(std::move(n));
    }
  }
  std::optional<fml::SpeedProfile<N>> speed;
  if (j.value("speed", false)) speed.emplace(readField<N>(dir + "/speed.npy", g));
  return StoredModel<N>{std::move(model), std::move(names), std::move(speed)};
}

Figure fmlFigure(const fml::FmlModel<2>& model, const fml::Experience<2>* experience,
                 const std::vector<std::vector<engine::WorldPoint<2>>>& highlighted, int lattice) {
  const auto& g = model.geometry();
  const std::int64_t rows = g.extent(0), cols = g.extent(1);
  const int ppc = static_cast<int>(std::max<std::int64_t>(1, 900 / std::max(rows, cols)));
  Figure fig(rows, cols, ppc, g.origin()[0], g.origin()[1], g.spacing()[0], g.spacing()[1]);
  const auto& f = model.velocity().values();
  fig.drawScalar(std::vector<double>(f.begin(), f.end()), 0.0, 1.0);
  if (model.obstacles()) {
    const auto& m = model.obstacles()->values();
    fig.drawObstacles(std::vector<std::uint8_t>(m.begin(), m.end()));
  }
  const auto& t = model.arrival().values();
  fig.drawContours(std::vector<double>(t.begin(), t.end()), 20, colours::blue);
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

void writePathsCsv(const std::string& path, const std::vector<std::string>& names,
                   const std::vector<std::vector<std::vector<double>>>& paths,
                   const std::vector<std::vector<double>>* times) {
  std::ofstream out(path);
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
  if (!out) throw IoError("cannot write " + path);
}

#define EIKON_APPS_FML_IO(N)                                                                                     \
  template engine::DenseGrid<std::uint8_t, N> obstacleMask<N>(const ObstacleArgs&, const engine::GridGeometry<N>&); \
  template void saveModel<N>(StagedOutputs&, const std::string&, const fml::FmlModel<N>&,                       \
                             const std::vector<std::string>&, const fml::SpeedProfile<N>*);                     \
  template StoredModel<N> loadModel<N>(const std::string&);
EIKON_APPS_FML_IO(2)
EIKON_APPS_FML_IO(3)
EIKON_APPS_FML_IO(4)
#undef EIKON_APPS_FML_IO

}  // namespace eikon::apps
