#pragma once
/// @file
/// @brief FML's parameters chosen from the demonstrations themselves, by
/// leave-one-demonstration-out cross-validation.
///
/// The FML paper (Gómez et al. 2017, §6) names methods that set aoi and sat
/// automatically as further work. A setting (aoi, sat, and R for an
/// anisotropic metric) is scored by K folds, one per demonstration: learn from
/// the other K − 1, reproduce from the left-out demonstration's start, and
/// take the discrete Fréchet distance between reproduction and left-out
/// demonstration (both resampled by arc length, fml/metrics.hpp). The score is
/// the mean over the folds; a setting whose learn fails or one of whose
/// reproductions does not reach the goal is infeasible. So the search prefers
/// a motion that generalises to a start it has not seen, not one that copies
/// its demonstrations.
///
/// The search is a pattern search on the ladders of ParameterSearchOptions
/// (Hooke & Jeeves, "Direct search solution of numerical and statistical
/// problems", J. ACM 8(2), 1961, with unit moves on a lattice): from the
/// start's rungs, score both neighbours of the current best along each
/// parameter in turn, move to any that scores lower, and stop when a whole
/// round moves nowhere or maxCandidates settings have been scored. Every
/// setting is scored once. Ties keep the earlier setting, so a search is
/// deterministic: the same demonstrations and options choose the same
/// setting on any machine and with any number of threads (unless
/// budgetSeconds is set).
///
/// Cost: at most maxCandidates × K learns without the full second wave
/// (LearnOptions::fullArrival = false), each followed by one reproduction,
/// whose wave stops at the left-out start (FmlModel::query). The folds of a
/// setting run in parallel on SolveOptions::threads threads (0: OpenMP's
/// default), each fold's solves on one. The observer (SolveOptions::observer)
/// is polled for cancellation between settings only: the folds' solves run
/// without it, as an observer need not be thread-safe. A search cancelled
/// before any setting was feasible returns the start's values (score infinity).

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_geometry.hpp"
#include "eikon/fml/experience.hpp"
#include "eikon/fml/learn_options.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::fml {

/// One setting the search scored.
struct SearchCandidate {
  double aoi = 0, sat = 0, anisotropy = 0;
  /// Mean held-out Fréchet distance (world units); infinity when infeasible.
  double score = 0;
  std::size_t reached = 0;  ///< held-out reproductions that reached the goal
  std::string failure;      ///< why the setting is infeasible; empty if it is not
};

/// Why a search stopped.
enum class SearchStop {
  Converged,      ///< a whole round found no better neighbour
  MaxCandidates,  ///< ParameterSearchOptions::maxCandidates settings were scored
  Budget,         ///< ParameterSearchOptions::budgetSeconds ran out
  Cancelled,      ///< the solve observer asked to stop
};

/// The stop's name ("converged", "max-candidates", "budget", "cancelled"), as model.json stores it.
std::string_view toString(SearchStop s);

/// @brief The stop named @p name.
/// @throw eikon::InvalidArgument "WHAT must be one of ..., got 'NAME'".
SearchStop parseSearchStop(std::string_view name, std::string_view what = "stop");

/// What a search chose, and the settings it scored to get there.
struct ParameterSearch {
  double aoi = 0, sat = 0, anisotropy = 0;  ///< the setting chosen: the lowest score
  double score = 0;                         ///< its mean held-out Fréchet distance, world units
  double startScore = 0;                    ///< the start setting's (infinity if infeasible)
  std::size_t folds = 0;                    ///< demonstrations: learns per setting
  std::size_t learns = 0;                   ///< learns run, over every setting
  double seconds = 0;                       ///< the whole search
  double foldSeconds = 0;                   ///< mean time of one fold: a learn and a reproduction
  SearchStop stop = SearchStop::Converged;
  std::vector<SearchCandidate> tried;       ///< in the order scored, the start first
};

/// @brief The one check of ParameterSearchOptions::maxCandidates: in [1, maxSearchCandidates].
/// @throw eikon::InvalidArgument naming @p what and the value.
int checkSearchCandidates(int candidates, std::string_view what = "search candidates");

/// @brief The one check of ParameterSearchOptions::budgetSeconds: finite, in [0, 1e9].
/// @throw eikon::InvalidArgument naming @p what and the value.
double checkSearchBudget(double seconds, std::string_view what = "search budget");

/// @brief The one check of a search's options: ladders non-empty, ascending,
/// each value in its parameter's range (checkAoi, checkSaturation,
/// engine::checkAnisotropyRatio), maxCandidates in [1, maxSearchCandidates],
/// budgetSeconds finite and ≥ 0, resampled in [2, 100000].
/// @throw eikon::InvalidArgument naming @p what's field and the value.
void checkSearchOptions(const ParameterSearchOptions& options, std::string_view what = "search");

/// @brief The folds a search with @p options runs at once: SolveOptions::threads,
/// or OpenMP's default for 0. Each holds a learn's memory (FmlModel::estimateLearnBytes).
int searchThreads(const LearnOptions& options);

/// @brief @p options with the search's choice: aoi, sat, anisotropy, and
/// autoParameters off.
LearnOptions withSearchChoice(LearnOptions options, const ParameterSearch& search);

/// @brief Chooses aoi, sat (and R when options.metric is anisotropic) for
/// @p experience on @p geometry (see the file comment). The search starts at
/// each ladder's rung nearest (in ratio) to @p options' value; every other
/// option (solver, first wave, variant, metric, obstacle distance) is kept.
/// @param obstacles the mask every fold learns with, or nullptr.
/// @throw eikon::InvalidArgument for fewer than two demonstrations, bad search
///        options (checkSearchOptions), a solver the metric cannot use
///        (checkLearnSolver), or when no setting scored is feasible (naming the
///        start's failure); eikon::ResourceError as learn.
template <int N, class GridT = engine::DenseGrid<double, N>>
ParameterSearch searchParameters(const Experience<N>& experience, const engine::GridGeometry<N>& geometry,
                                 const LearnOptions& options,
                                 const typename GridT::template Rebind<std::uint8_t>* obstacles = nullptr);

}  // namespace eikon::fml
