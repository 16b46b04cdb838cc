#pragma once
/// @file
/// @brief Learned FML models on disk: the directory `eikon learn` writes and
/// `eikon reproduce` reads, for any program that links eikon::fml_io.
///
/// A model directory holds model.json (format "eikon-fml-model", version 1:
/// grid, spacing, origin, goal, coordinate names, the learn options, which
/// optional fields follow) and the fields F_demo, F, T, and optionally
/// obstacles and speed. A dense model stores each field as NAME.npy (float64,
/// C order, the grid's shape); a tiled model stores only the allocated tiles,
/// NAME.tiles.npy (tiles × cells per tile, in the tile's own row-major order)
/// and NAME.tile_index.npy (the tiles' indices), with the uniform value of the
/// rest in model.json's "uniform" (+inf as the string "inf").
///
/// Writing and reading are O(stored cells). Nothing here prints; every error is
/// an exception naming the file, the field and the offending value.

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/speed_profile.hpp"

#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace eikon::fml_io {

/// @brief What a model directory holds: the model, its coordinate names and,
/// if the demonstrations were timed (dense models only), the learned speed.
template <class GridT>
struct StoredModel {
  fml::FmlModel<GridT::dims, GridT> model;
  std::vector<std::string> names;  ///< as saved, or x1..xN if model.json has none
  std::optional<fml::SpeedProfile<GridT::dims>> speed;
};

/// @brief Where saveModel writes a file: given DIR/NAME, the path to write its
/// content to. The command line maps it to a staged path (StagedOutputs), so
/// that a model appears whole or not at all; a caller that needs no staging
/// passes nothing and the files are written in place.
using OutputPathFn = std::function<std::string(const std::string& finalPath)>;

/// @brief Writes @p model to the directory @p dir: model.json and the fields
/// F, F_demo, T, obstacles (if the model has them) and speed (if given).
/// @param names the coordinate names (model.json's "coordinates"): N names, or
///        none (a loader then names them x1..xN).
/// @param speed the learned speed profile, stored as speed.npy, or nullptr.
/// @param outputPath maps every file's final path to the path written; when
///        empty, @p dir is created if missing and the files are written in it.
/// @throw eikon::InvalidArgument if @p names has neither 0 nor N entries;
///        eikon::IoError naming the file if a write fails (a full disk included).
template <int N, class GridT>
void saveModel(const fml::FmlModel<N, GridT>& model, const std::string& dir, const std::vector<std::string>& names = {},
               const std::type_identity_t<fml::SpeedProfile<N>>* speed = nullptr, const OutputPathFn& outputPath = {});

/// @brief Reads a model directory written by saveModel, as a model on @p GridT
/// (DenseGrid or TiledGrid of double, 2 to 4 dimensions).
///
/// Every field of model.json is type- and range-checked with the checks
/// learning uses (engine/ranges.hpp, fml's checkAoi, checkSaturation,
/// checkObstacleDistance), the solver and its parameters against the registry,
/// every field file against its range (F_demo in [sat, 1], F and obstacles in
/// [0, 1], T >= 0) and the grid's shape or tiles.
/// @throw eikon::IoError / eikon::InvalidArgument naming the file, the field and
///        the value; also if the stored dimension or grid kind is not @p GridT's.
template <class GridT>
StoredModel<GridT> loadModel(const std::string& dir);

/// loadModel of a dense N-D model.
template <int N>
StoredModel<engine::DenseGrid<double, N>> loadModel(const std::string& dir) {
  return loadModel<engine::DenseGrid<double, N>>(dir);
}

/// The dimension stored in DIR/model.json; throws eikon::IoError.
int modelDims(const std::string& dir);
/// Whether DIR/model.json describes a tiled model; throws eikon::IoError.
bool modelTiled(const std::string& dir);
/// Whether a file name is one a model directory holds (model.json,
/// figure.png, the fields in either storage).
bool isModelEntry(const std::string& name);
/// Whether DIR holds an eikon model (its model.json says so); never throws.
bool isModelDirectory(const std::string& dir);

}  // namespace eikon::fml_io
