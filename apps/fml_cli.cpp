#include "fml_cli.hpp"

#include "png_image.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/fml_io/demonstrations_io.hpp"
#include "eikon/fml_io/npy_io.hpp"
#include "staged_outputs.hpp"

#include <cmath>
#include <sstream>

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

// "a:b" -> the two halves as points.
std::pair<std::vector<double>, std::vector<double>> splitPair(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InvalidArgument(what + " '" + text + "' needs the form A:B");
  return {fml_io::parsePoint(text.substr(0, colon), what), fml_io::parsePoint(text.substr(colon + 1), what)};
}

// A 2-D PNG map stretched over the workspace: x to the right, y upwards;
// dark pixels (< 128) are obstacles.
void markPng(engine::DenseGrid<std::uint8_t, 2>& mask, const std::string& file) {
  const GreyImage img = readPngGrey(file);
  const auto& g = mask.geometry();
  for (engine::Index i = 0; i < mask.size(); ++i) {
    const engine::Coord<2> c = mask.layout().cellOf(i);
    const auto px = static_cast<int>((static_cast<double>(c[0]) + 0.5) / static_cast<double>(g.extent(0)) * img.width);
    const auto py = static_cast<int>((static_cast<double>(c[1]) + 0.5) / static_cast<double>(g.extent(1)) * img.height);
    const int row = img.height - 1 - std::min(py, img.height - 1);
    const int col = std::min(px, img.width - 1);
    if (img.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(col)] < 128) {
      mask[i] = 1;
    }
  }
}

// An occupancy grid of the workspace's shape: non-zero cells are obstacles.
template <int N>
void markNpy(engine::DenseGrid<std::uint8_t, N>& mask, const std::string& file) {
  const fml_io::NpyArray a = fml_io::readNpy(file);
  const auto& shape = mask.geometry().shape();
  if (a.shape != std::vector<std::int64_t>(shape.begin(), shape.end())) {
    throw InvalidArgument(file + ": occupancy grid shape does not match the workspace grid " + engine::shapeString<N>(shape));
  }
  for (engine::Index i = 0; i < mask.size(); ++i) {
    const double v = a.values[static_cast<std::size_t>(i)];
    if (std::isnan(v)) throw InvalidArgument(file + ": occupancy value is NaN");
    mask[i] = v != 0.0 ? 1 : 0;
  }
}

bool endsWith(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

template <int N>
void markFile(engine::DenseGrid<std::uint8_t, N>& mask, const std::string& file) {
  if (endsWith(file, ".png")) {
    if constexpr (N != 2) {
      throw InvalidArgument("a PNG obstacle map is 2-D; give an .npy occupancy grid for " + std::to_string(N) + "-D");
    } else {
      markPng(mask, file);
    }
  } else if (endsWith(file, ".npy")) {
    markNpy<N>(mask, file);
  } else {
    throw InvalidArgument("obstacle file '" + file + "' must be a .png or an .npy");
  }
}

}  // namespace

fml::LearnOptions chosenLearnOptions(const LearnChoiceArgs& args) {
  fml::LearnChoice choice{args.aoi, args.sat, std::nullopt, args.anisotropy, args.paper};
  if (args.metric) choice.metric = fml::parseMetricKind(*args.metric, "--metric");
  fml::LearnOptions o = fml::chooseLearnOptions(choice, "--");
  const SearchArgs& search = args.search;
  if (!search.enabled && (search.candidates || search.budget)) {
    throw InvalidArgument(std::string(search.candidates ? "--auto-candidates" : "--auto-budget") + " needs --auto");
  }
  o.autoParameters = search.enabled;
  if (search.candidates) o.search.maxCandidates = fml::checkSearchCandidates(*search.candidates, "--auto-candidates");
  if (search.budget) o.search.budgetSeconds = fml::checkSearchBudget(*search.budget, "--auto-budget");
  return o;
}

template <int N>
engine::DenseGrid<std::uint8_t, N> obstacleMask(const ObstacleOptions& args, const engine::GridGeometry<N>& g) {
  engine::DenseGrid<std::uint8_t, N> mask(g, 0);
  if (!args.file.empty()) markFile<N>(mask, args.file);
  std::vector<fml::Box<N>> boxes;
  for (const std::string& box : args.boxes) {
    auto [lo, hi] = splitPair(box, "obstacle box");
    boxes.push_back({worldPoint<N>(lo, "obstacle box corner"), worldPoint<N>(hi, "obstacle box corner")});
  }
  std::vector<fml::Ball<N>> balls;
  for (const std::string& ball : args.balls) {
    auto [centre, radius] = splitPair(ball, "obstacle ball");
    if (radius.size() != 1) throw InvalidArgument("obstacle ball '" + ball + "' needs one radius after the colon");
    balls.push_back({worldPoint<N>(centre, "obstacle ball centre"), radius[0]});
  }
  fml::rasteriseObstaclesInto<N>(mask, boxes, balls);
  return mask;
}

// Values in C order over the grid's cells, whatever the grid's index scheme.
template <class GridT>
std::vector<double> cOrder(const GridT& grid) {
  const engine::DenseLayout<GridT::dims> dense(grid.geometry());
  std::vector<double> out(static_cast<std::size_t>(dense.indexSpace()));
  for (engine::Index i = 0; i < dense.indexSpace(); ++i) {
    out[static_cast<std::size_t>(i)] = static_cast<double>(grid.get(grid.layout().indexOf(dense.cellOf(i))));
  }
  return out;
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

template engine::DenseGrid<std::uint8_t, 2> obstacleMask<2>(const ObstacleOptions&, const engine::GridGeometry<2>&);
template engine::DenseGrid<std::uint8_t, 3> obstacleMask<3>(const ObstacleOptions&, const engine::GridGeometry<3>&);
template engine::DenseGrid<std::uint8_t, 4> obstacleMask<4>(const ObstacleOptions&, const engine::GridGeometry<4>&);

}  // namespace eikon::apps
