#pragma once
/// @file
/// @brief Stored SEDS results on LASA (ds-opt protocol) to compare FML with.
///
/// The table `../shared/data/lasa/reference/seds_ds-opt_stats.csv`: per-shape
/// means over 10 repetitions of SEDS (Khansari-Zadeh & Billard 2011) evaluated
/// by the ds-opt toolbox's `evaluate_SEDS.m` (Figueroa & Billard 2018): velocity
/// RMSE and ė on the training (demonstrations 1-4) and test (5-7) points, and
/// DTWD, the raw DTW sum, of reproductions from each demonstration's 20th point.
/// See that folder's METRICS.md for the definitions.

#include <string>
#include <vector>

namespace eikon::fml_io {

/// One shape's row of the stored table (mm/s, dimensionless, mm).
struct SedsShapeStats {
  std::string shape;
  double rmseTrain = 0, rmseTest = 0;
  double edotTrain = 0, edotTest = 0;
  double dtwdTrain = 0, dtwdTest = 0;
};

/// The most rows a reference table may have (LASA has 30 shapes).
inline constexpr std::size_t maxReferenceShapes = 10000;

/// @brief Reads a table with a header naming at least the columns `shape`,
/// `rmse_train_mean`, `rmse_test_mean`, `edot_train_mean`, `edot_test_mean`,
/// `dtwd_train_mean` and `dtwd_test_mean`, in any order (others are ignored),
/// and one row per shape. O(file size).
/// @throw eikon::IoError if the file cannot be read; eikon::InvalidArgument
///        naming the file and line for a missing or repeated column, a row of
///        the wrong field count, an empty or repeated shape name, a shape name
///        that is not a plain file name (it names SHAPE.mat), a value that
///        is not a finite number >= 0 (printed as given), no row, or more than
///        maxReferenceShapes rows.
std::vector<SedsShapeStats> readSedsReference(const std::string& path);

}  // namespace eikon::fml_io
