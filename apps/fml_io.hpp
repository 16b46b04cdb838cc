#pragma once
// Learned models on disk, obstacle inputs and FML figures for the command line.

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/speed_profile.hpp"

#include "figure.hpp"

#include <optional>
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

/// The occupancy mask of @p args on @p g (a cell is occupied when its centre is).
template <int N>
engine::DenseGrid<std::uint8_t, N> obstacleMask(const ObstacleArgs& args, const engine::GridGeometry<N>& g);

/// What a model directory holds besides the fields.
template <class GridT>
struct StoredModel {
  fml::FmlModel<GridT::dims, GridT> model;
  std::vector<std::string> names;
  std::optional<fml::SpeedProfile<GridT::dims>> speed;
};

/// Writes model.json and the fields F, F_demo, T (+ obstacles, speed) as staged
/// outputs: .npy of the grid's shape for dense models, the allocated tiles for
/// tiled ones (NAME.tiles.npy, NAME.tile_index.npy).
class StagedOutputs;
template <class GridT>
void saveModel(StagedOutputs& outputs, const std::string& dir, const fml::FmlModel<GridT::dims, GridT>& model,
               const std::vector<std::string>& names, const fml::SpeedProfile<GridT::dims>* speed);

/// The dimension stored in DIR/model.json; throws eikon::IoError.
int modelDims(const std::string& dir);
/// Whether DIR/model.json describes a tiled model; throws eikon::IoError.
bool modelTiled(const std::string& dir);
/// Whether a file name is one a model directory holds (model.json, figure.png, the fields).
bool isModelEntry(const std::string& name);
/// Whether DIR holds an eikon model (its model.json says so).
bool isModelDirectory(const std::string& dir);

/// @brief Reads a model directory written by saveModel. Every field of
/// model.json is type- and range-checked (the same checks as learning), every
/// field file against its range (F_demo in [sat, 1], F and obstacles in [0, 1],
/// T >= 0), the solver and its parameters against the registry.
/// @throw eikon::IoError / eikon::InvalidArgument naming the file, the field and the value.
template <class GridT>
StoredModel<GridT> loadModel(const std::string& dir);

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
