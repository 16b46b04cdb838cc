#pragma once
/// @file
/// @brief The JSON forms of FML's reports, one implementation for every front
/// end: what `eikon learn --json` prints for a learn, and what `eikon lasa`
/// writes for a shape (NAME.json) and for a whole run (summary.json); the
/// Python package returns the same objects as dicts.
///
/// Each function returns the object as compact JSON text (nlohmann-json stays
/// a private dependency of eikon::fml_io); numbers are printed in their
/// shortest form that reads back exactly.

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/shape_evaluation.hpp"

#include <string>

namespace eikon::fml_io {

/// @brief The learn report: dims, grid, cells, tube_cells, seconds,
/// rasterise_seconds, dilate_seconds, first_wave_seconds, second_wave_seconds,
/// goal, solver, status (the second wave's), tiled, aoi, sat (and anisotropy),
/// auto (parameterSearchJson) and search_seconds after a parameter search, and for a tiled model
/// f_allocated_tiles, t_allocated_tiles and total_tiles.
template <int N, class GridT>
std::string learnReportJson(const fml::FmlModel<N, GridT>& model);

/// @brief What a parameter search chose and how (model.json's and the learn
/// report's "auto"): aoi, sat, anisotropy, score (the chosen setting's mean
/// held-out Fréchet distance, world units), start_score, folds, learns,
/// seconds, fold_seconds, stop, and tried (a row per setting scored: aoi, sat,
/// anisotropy, score, reached, failure). An infeasible score is null.
std::string parameterSearchJson(const fml::ParameterSearch& search);

/// @brief One shape of the LASA protocol: shape (@p name), demos, reached,
/// lattice, lattice_reached, frechet_mean, dtw_sum_mean, dtw_per_point_mean,
/// sea_mean, final_distance_max, learn_seconds, reproduce_seconds, grid, and
/// demonstrations (a row per demonstration: demo, reached, frechet, dtw_sum,
/// dtw_per_point, sea, final_distance, length, steps, reproduce_seconds).
std::string shapeEvaluationJson(const std::string& name, const fml::ShapeEvaluation& evaluation);

/// @brief The summary over shapes (the protocol's "overall"): the pooled
/// scores of @p summary with the settings they were found with: grid, aoi,
/// sat, solver, first_wave and resampled_points.
std::string evaluationSummaryJson(const fml::EvaluationSummary& summary, const fml::WorkspaceSpec<2>& spec,
                                  const fml::LearnOptions& options, const fml::ShapeEvaluationOptions& protocol);

}  // namespace eikon::fml_io
