#pragma once
/// @file
/// @brief The options of a Fast Marching Learning learn (FmlModel::learn), and
/// of the search that can choose its parameters (parameter_search.hpp).

#include "eikon/fml/direction_field.hpp"
#include "eikon/fml/velocity_map.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/param_set.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eikon::fml {

/// How the demonstrations' tube and the obstacles combine.
enum class Variant {
  /// The paper (§3.2, Eq. 5): F := min(F_o,sat, F) where F_o,sat < sat; consecutive
  /// samples joined by straight segments.
  Paper,
  /// The authors' MATLAB code: the tube's velocity (F − sat) is added to the
  /// saturated obstacle map sat · F_o, and consecutive samples whose segment
  /// crosses an obstacle are joined by an FM² path around it instead.
  Authors,
};

/// The variant's name ("paper", "authors"): on the command line, in Python, in model files.
constexpr std::string_view toString(Variant v) { return v == Variant::Authors ? "authors" : "paper"; }

/// @brief The variant named @p name ("paper" or "authors").
/// @throw eikon::InvalidArgument "WHAT must be 'paper' or 'authors', got 'NAME'".
Variant parseVariant(std::string_view name, std::string_view what = "variant");

/// How the automatic parameter search runs (parameter_search.hpp). Each
/// ladder is the values one parameter may take, ascending; the search moves
/// between neighbouring rungs.
struct ParameterSearchOptions {
  std::vector<double> aois{2, 3, 5, 7, 10, 15, 25};             ///< cells
  std::vector<double> sats{0.002, 0.005, 0.01, 0.02, 0.05, 0.1};  ///< in [minSaturation, 1)
  std::vector<double> anisotropies{3, 10, 30};                  ///< R (anisotropic metrics only)
  /// The most parameter settings scored, the start included: each costs one
  /// learn and one reproduction per demonstration. In [1, maxSearchCandidates].
  int maxCandidates = 8;
  /// Stop once the search has run this long (seconds; 0: no limit). The
  /// result then depends on the machine's speed: off by default, so that a
  /// search gives the same choice everywhere.
  double budgetSeconds = 0.0;
  /// Points each path is resampled to before the Fréchet distance; [2, 100000].
  std::size_t resampled = 250;
};

/// The most candidates one search scores.
inline constexpr int maxSearchCandidates = 1000;

/// @brief How FmlModel::learn learns.
///
/// The defaults are the best fixed setting measured on the 30 LASA shapes at
/// 250×185 (benchmarks/results/NOTES.md): direction-aware (anisotropic, R 10),
/// aoi 3 cells, sat 0.005. paper() gives the paper's settings (isotropic,
/// aoi 25, sat 0.1), which need no riemannian solver.
struct LearnOptions {
  double aoi = 3.0;    ///< area of influence, cells (the paper's aoi)
  double sat = 0.005;  ///< velocity away from the demonstrations (the paper's sat), in (0, 1)
  FirstWave firstWave = FirstWave::Solver;
  std::string solver = "auto";  ///< registered solver for both waves (auto: chosen per wave, auto_choice.hpp)
  solvers::ParamSet solverParams;
  solvers::SolveOptions solveOptions;
  /// Distance (world units) over which an obstacle slows the motion down
  /// (the FM² saturation distance); 0: aoi cells.
  double obstacleDistance = 0.0;
  Variant variant = Variant::Paper;
  /// How the second wave measures a step (direction_field.hpp): isotropic as
  /// the paper, or along the demonstrated direction at F and across it at
  /// F / anisotropy. Anisotropic needs a solver whose traits say riemannian.
  MetricKind metric = MetricKind::Anisotropic;
  double anisotropy = 10.0;  ///< R of MetricKind::Anisotropic, in [1, engine::maxAnisotropyRatio]
  /// Solve T over the whole grid at learn time (figures, many queries). If
  /// false, every reproduction runs its own second wave, stopped once the
  /// start's cell is accepted: a query touches a fraction of the grid.
  bool fullArrival = true;
  /// Choose aoi, sat (and anisotropy, for an anisotropic metric) by the
  /// leave-one-demonstration-out search of parameter_search.hpp before
  /// learning, starting from the values above; LearnReport::search says what
  /// it chose and why. Needs at least two demonstrations.
  bool autoParameters = false;
  ParameterSearchOptions search;

  /// The FML paper's settings (Gómez et al. 2017, §4): isotropic, aoi 25, sat 0.1.
  static LearnOptions paper() {
    LearnOptions o;
    o.aoi = 25.0;
    o.sat = 0.1;
    o.metric = MetricKind::Isotropic;
    return o;
  }
};

/// The learn settings a front end was given (the command line's --aoi, --sat,
/// --metric, --anisotropy, --paper; Python's keywords): unset ones keep
/// LearnOptions' defaults, or with paper those of LearnOptions::paper().
struct LearnChoice {
  std::optional<double> aoi;
  std::optional<double> sat;
  std::optional<MetricKind> metric;
  std::optional<double> anisotropy;
  bool paper = false;
};

/// @brief The options @p choice gives, each value checked (checkAoi,
/// checkSaturation, engine::checkAnisotropyRatio) under its name with
/// @p prefix ("--" on the command line, "" in Python).
/// @throw eikon::InvalidArgument naming the value, or if paper is set with any
///        of aoi, sat, metric, anisotropy.
LearnOptions chooseLearnOptions(const LearnChoice& choice, std::string_view prefix = "");

/// @brief The check learn makes of @p options' metric and solver before any
/// work: an anisotropic metric needs R in range and a solver that solves a
/// metric problem in @p dims dimensions.
/// @throw eikon::InvalidArgument naming the solver and those that would do,
///        or for an unknown solver name.
void checkLearnSolver(const LearnOptions& options, int dims);

}  // namespace eikon::fml
