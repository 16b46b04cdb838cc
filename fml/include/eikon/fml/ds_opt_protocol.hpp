#pragma once
/// @file
/// @brief The ds-opt evaluation protocol on one LASA shape, for comparing FML
/// with SEDS on the stored results the toolbox published.
///
/// Figueroa & Billard, "A Physically-Consistent Bayesian Non-Parametric
/// Mixture Model for Dynamical System Learning", CoRL 2018, and its toolbox's
/// `evaluate_SEDS.m` (GitHub epfl-lasa/icra19-lfd-tutorial-exercises,
/// exercise1_learning/ds-opt): every 2nd sample; demonstrations 1-4 learn,
/// 5-7 are held out; on every sample of each set the velocity RMSE
/// (1/n) Σ ‖f(x) − ẋ‖/√d and the direction error ė = (1/n) Σ |1 − cos∠(f(x), ẋ)|
/// (a zero velocity counts 0), ẋ the velocity recorded with the data; and the
/// DTWD, the raw DTW sum (fml/metrics.hpp) between each demonstration and a
/// reproduction started at its 20th sample, sampled every 0.01 s, at most 3000
/// samples. Definitions: ../shared/data/lasa/METRICS.md.
///
/// For FML (Gómez et al. 2017) f(x) is the learned speed (SpeedProfile of the
/// training demonstrations) along the direction a reproduction from x sets off
/// in (FmlModel::descentDirection), and a reproduction is the model's descent
/// from the start, time-parametrised by that speed every dt, ending at the goal
/// (SEDS's simulation runs until its speed falls below 0.1 mm/s instead; the
/// tail it adds lies at the goal and adds almost nothing to a DTW sum).
///
/// The grid covers the positions of all the shape's demonstrations (the held
/// out ones included, so that every test start lies on it); nothing else of
/// the held-out demonstrations reaches the learn.
///
/// The model is learned with the full T (LearnOptions::fullArrival is set):
/// f takes a descent step at every sample.
///
/// Cost: `reps` learns; one descent step per sample for f; per demonstration a
/// reproduction, its time parametrisation (O(path × sampled cells)) and a DTW
/// of O(samples × reproduction samples).

#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/metrics.hpp"
#include "eikon/fml/workspace.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace eikon::fml {

/// The protocol's constants, as ds-opt sets them.
struct DsOptProtocol {
  int subsample = 2;               ///< every subsample-th sample, from the first; [1, 1000]
  int trainDemos = 4;              ///< the first trainDemos demonstrations learn; >= 1
  int testDemos = 3;               ///< the next testDemos are held out; >= 0
  int startSample = 19;            ///< a reproduction's start, 0-based, after subsampling (ds-opt's 20th)
  double dt = 0.01;                ///< the reproductions' time step, s; [1e-6, 1]
  std::int64_t maxSamples = 3000;  ///< samples of a reproduction at most (ds-opt's i_max); [2, 1e6]
  int reps = 1;                    ///< learns, for the learn time's median; [1, 1000]
};

/// @brief The one check of a protocol's constants.
/// @throw eikon::InvalidArgument naming the field and its value.
void checkDsOptProtocol(const DsOptProtocol& protocol);

/// The scores of one set of demonstrations (training or held out).
struct DsOptScores {
  double rmse = 0;   ///< velocity RMSE over every sample of the set, data units / s
  double edot = 0;   ///< ė over every sample of the set
  double dtwdMean = 0;
  std::vector<double> dtwd;          ///< per demonstration
  std::vector<Path<2>> reproductions;  ///< per demonstration, every dt (the samples DTW compares)
  std::size_t samples = 0;           ///< points f was evaluated at
  std::size_t reached = 0;           ///< reproductions that reached the goal within maxSamples
  std::size_t truncated = 0;         ///< reproductions cut at maxSamples before their end
};

/// What evaluateDsOpt returns.
struct DsOptEvaluation {
  DsOptEvaluation(FmlModel<2> learned, Experience<2> trainSet, std::optional<Experience<2>> testSet)
      : model(std::move(learned)), trainDemos(std::move(trainSet)), testDemos(std::move(testSet)) {}

  FmlModel<2> model;                        ///< learned from the training demonstrations
  Experience<2> trainDemos;                 ///< subsampled
  std::optional<Experience<2>> testDemos;   ///< subsampled; none if testDemos is 0
  DsOptScores train, test;
  double learnSeconds = 0;                  ///< median over reps
};

/// @brief Runs the protocol on one shape's demonstrations.
/// @param experience every demonstration of the shape, timed, with recorded
///        velocities (LASA's `vel`), at least trainDemos + testDemos of them.
/// @param spec the workspace (e.g. 250 × 185 cells).
/// @throw eikon::InvalidArgument if the protocol's constants are out of range,
///        there are too few demonstrations, one is untimed, has no recorded
///        velocities or fewer than startSample + 1 samples after subsampling,
///        or for what learning throws.
DsOptEvaluation evaluateDsOpt(const Experience<2>& experience, const WorkspaceSpec<2>& spec,
                              const LearnOptions& options, const DsOptProtocol& protocol = {});

}  // namespace eikon::fml
