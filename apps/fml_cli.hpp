#pragma once
// The FML subcommands' command-line side: obstacle options, figures, path
// files. Models and demonstrations on disk are eikon::fml_io's.

#include "eikon/fml/fml_model.hpp"

#include "figure.hpp"

#include <type_traits>
#include <string>
#include <vector>

namespace eikon::apps {

/// Obstacles given on the command line, in world coordinates or as files.
struct ObstacleArgs {
  std::string file;                ///< .png (2-D, stretched over the workspace) or .npy (grid's shape)
  std::vector<std::string> boxes;  ///< "x0,y0,..:x1,y1,.."
  std::vector<std::string> balls;  ///< "cx,cy,..:r"
  bool any() const { return !file.empty() || !boxes.empty() || !balls.empty(); }
};

/// @brief The occupancy mask of @p args on @p g: the file's cells, and the cells
/// whose centres lie in a box or ball (fml::rasteriseObstaclesInto).
/// @throw eikon::InvalidArgument naming the option text that is malformed.
template <int N>
engine::DenseGrid<std::uint8_t, N> obstacleMask(const ObstacleArgs& args, const engine::GridGeometry<N>& g);

/// A 2-D figure like the FML paper's Fig. 3/4: velocity in grey, T contours,
/// demonstrations, streamlines from a lattice of starts, the goal.
template <class GridT>
Figure fmlFigure(const fml::FmlModel<2, GridT>& model, const fml::Experience<2>* experience,
                 const std::vector<std::vector<engine::WorldPoint<2>>>& highlighted, int lattice = 7);

/// For a tiled model: f_allocated_tiles, t_allocated_tiles and total_tiles.
template <class JsonT, class ModelT>
void addTileCounts(JsonT& j, const ModelT& model) {
  using Grid = typename ModelT::Grid;
  if constexpr (!std::is_same_v<Grid, engine::DenseGrid<typename Grid::value_type, Grid::dims>>) {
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
