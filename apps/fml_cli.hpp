#pragma once
// The FML subcommands' command-line side: obstacle options, figures, path
// files. Models and demonstrations on disk are eikon::fml_io's.

#include "eikon/fml/fml_model.hpp"

#include "commands.hpp"
#include "figure.hpp"

#include "eikon/engine/dense_grid.hpp"
#include "eikon/error.hpp"

#include <type_traits>
#include <string>
#include <vector>

namespace eikon::apps {

/// @brief The learn options @p args choose: fml::LearnOptions' defaults, or with
/// --paper LearnOptions::paper(), with --aoi, --sat, --metric, --anisotropy and
/// the search's options (--auto, --auto-candidates, --auto-budget) over them,
/// each checked; without --auto, either of the search's counts is refused.
/// @throw eikon::InvalidArgument naming the option and its value.
fml::LearnOptions chosenLearnOptions(const LearnChoiceArgs& args);

/// @brief The occupancy mask of @p args on @p g: the file's cells, and the cells
/// whose centres lie in a box or ball (fml::rasteriseObstaclesInto).
/// @throw eikon::InvalidArgument naming the option text that is malformed.
template <int N>
engine::DenseGrid<std::uint8_t, N> obstacleMask(const ObstacleOptions& args, const engine::GridGeometry<N>& g);

/// @brief @p v as an N-D point.
/// @throw eikon::InvalidArgument naming @p what unless it has N coordinates.
template <int N>
engine::WorldPoint<N> toPoint(const std::vector<double>& v, const std::string& what) {
  if (v.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(what + " has " + std::to_string(v.size()) + " coordinates; the model is " + std::to_string(N) +
                          "-D");
  }
  engine::WorldPoint<N> p;
  for (int a = 0; a < N; ++a) p[a] = v[static_cast<std::size_t>(a)];
  return p;
}

/// The first @p n coordinates of @p p (a WorldPoint) as a vector.
std::vector<double> toVector(const auto& p, int n) { return std::vector<double>(p.data(), p.data() + n); }

/// A 2-D figure like the FML paper's Fig. 3/4: velocity in grey, T contours,
/// demonstrations, streamlines from a lattice of starts, the goal.
template <class GridT>
Figure fmlFigure(const fml::FmlModel<2, GridT>& model, const fml::Experience<2>* experience,
                 const std::vector<std::vector<engine::WorldPoint<2>>>& highlighted, int lattice = 7);

/// For a tiled model: f_allocated_tiles, t_allocated_tiles and total_tiles.
template <class JsonT, class ModelT>
void addTileCounts(JsonT& j, const ModelT& model) {
  using Grid = typename ModelT::Grid;
  if constexpr (!engine::isDenseGrid<Grid>) {
    j["f_allocated_tiles"] = model.velocity().allocatedTiles();
    j["t_allocated_tiles"] = model.arrival().allocatedTiles();
    j["total_tiles"] = model.velocity().tileCount();
  }
}

/// Path rows "start,step,[t,]<names>".
void writePathsCsv(const std::string& path, const std::vector<std::string>& names,
                   const std::vector<std::vector<std::vector<double>>>& paths,
                   const std::vector<std::vector<double>>* times);

}  // namespace eikon::apps
