#pragma once
/// @file
/// @brief The LASA evaluation protocol for one shape: learn from its
/// demonstrations, reproduce from each demonstration's start and from a
/// lattice of starts over the workspace, score the reproductions.
///
/// Scores follow fml/metrics.hpp: demonstration and reproduction are both
/// resampled to the same number of points equally spaced in arc length, then
/// compared by discrete Fréchet distance, DTW (sum and per point) and swept
/// error area. Global stability is the share of lattice starts that reach the
/// goal. Cost: `reps` learns, `reps` reproductions per demonstration, lattice²
/// reproductions, and O(resampled²) per demonstration for Fréchet and DTW.

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/metrics.hpp"
#include "eikon/fml/workspace.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace eikon::fml {

/// How the protocol runs.
struct ShapeEvaluationOptions {
  int reps = 1;                 ///< learns and reproductions per start, for the timings (medians); [1, 1000]
  int lattice = 11;             ///< lattice × lattice starts over the grid's cells, corners included; [2, 1000]
  std::size_t resampled = 1000; ///< points per path before comparing; >= 2
};

/// One demonstration's reproduction and its scores against the demonstration.
struct DemoScore {
  Path<2> path;                  ///< the reproduction from the demonstration's start
  bool reached = false;
  double frechet = 0;            ///< discreteFrechet of the resampled paths
  DtwDistance dtw{0, 0};         ///< dtwDistance(demonstration, reproduction), resampled
  double sea = 0;                ///< sweptErrorArea of the resampled paths
  double finalDistance = 0;      ///< Reproduction::finalDistance if reached, else last point to goal
  double length = 0;
  std::int64_t steps = 0;
  double reproduceSeconds = 0;   ///< median over reps
};

/// What evaluateShape returns: the model learned and every score.
struct ShapeEvaluation {
  explicit ShapeEvaluation(FmlModel<2> learned) : model(std::move(learned)) {}

  FmlModel<2> model;
  std::vector<DemoScore> demos;  ///< in the order of the demonstrations
  std::size_t reached = 0;       ///< demonstrations whose reproduction reached the goal
  std::size_t latticeStarts = 0, latticeReached = 0;
  double learnSeconds = 0;       ///< median over reps
  double reproduceSeconds = 0;   ///< median over the demonstrations' medians
  double frechetMean = 0, dtwSumMean = 0, dtwPerPointMean = 0, seaMean = 0;
  double finalDistanceMax = 0;
};

/// Scores pooled over several shapes (the protocol's summary line).
struct EvaluationSummary {
  std::size_t shapes = 0, demos = 0, reached = 0, latticeStarts = 0, latticeReached = 0;
  double frechetMean = 0, dtwSumMean = 0, dtwPerPointMean = 0, seaMean = 0;  ///< over every demonstration
  double learnSecondsMean = 0, learnSecondsMedian = 0;                       ///< over the shapes
  double reproduceSecondsMean = 0, reproduceSecondsMedian = 0;               ///< over every demonstration
};

/// @brief Accumulates shapes' scores into an EvaluationSummary. O(demonstrations)
/// memory; summary() is O(n log n) for the medians.
class EvaluationTotals {
 public:
  void add(const ShapeEvaluation& e);
  EvaluationSummary summary() const;

 private:
  std::vector<double> frechet_, dtwSum_, dtwPerPoint_, sea_, learn_, reproduce_;
  EvaluationSummary counts_;
};

/// @brief The one check of a repetition count: in [1, 1000].
/// @throw eikon::InvalidArgument naming @p what and the value.
int checkRepetitions(int reps, std::string_view what = "repetitions");

/// @brief The one check of a lattice's size: in [2, 1000] starts an axis.
/// @throw eikon::InvalidArgument naming @p what and the value.
int checkLattice(int lattice, std::string_view what = "lattice");

/// @brief Runs the protocol on one shape's demonstrations.
/// @param spec the workspace (e.g. cells 250 × 185, the paper's setting).
/// @param options learning options (aoi, sat, solver, first wave...).
/// @throw eikon::InvalidArgument for out-of-range options, or what learning throws.
ShapeEvaluation evaluateShape(const Experience<2>& experience, const WorkspaceSpec<2>& spec,
                              const LearnOptions& options, const ShapeEvaluationOptions& protocol = {});

}  // namespace eikon::fml
