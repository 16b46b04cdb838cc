#pragma once
/// @file
/// @brief Velocity maps of Fast Marching Learning and FM².
///
/// Gómez, Álvarez, Garrido, Moreno, "Fast Marching-based globally stable
/// motion learning", Soft Computing 21(10), 2017, Algorithm 1 and §3.2:
/// the cells the demonstrations pass through are dilated by a ball of radius
/// aoi, a first wave from every cell outside that tube gives F_p, which is
/// rescaled to [sat, 1]; obstacles enter as the FM² map saturated at sat,
/// F := min(F_o,sat, F) where F_o,sat < sat (Eq. 5).
/// FM²: Valero-Gómez, Gómez, Garrido, Moreno, "The Path to Efficiency: Fast
/// Marching Method for Safer, More Efficient Mobile Robot Trajectories",
/// IEEE RAM 20(4), 2013: the velocity is the distance to the nearest obstacle,
/// normalised and saturated.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/engine/grid_concept.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/param_set.hpp"
#include "eikon/solvers/solve_report.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace eikon::fml {

/// How F_p, the distance from the tube's outside, is computed.
enum class FirstWave {
  Solver,  ///< a solve with the named solver from every cell outside the tube (the paper's FMM)
  Exact,   ///< the exact Euclidean distance transform (what the FMM approximates; faster)
};

/// The first wave's name ("solver", "exact"): on the command line, in Python, in model files.
constexpr std::string_view toString(FirstWave w) { return w == FirstWave::Exact ? "exact" : "solver"; }

/// @brief The first wave named @p name ("solver" or "exact").
/// @throw eikon::InvalidArgument "WHAT must be 'solver' or 'exact', got 'NAME'".
FirstWave parseFirstWave(std::string_view name, std::string_view what = "first wave");

/// Parameters of the demonstration velocity map.
struct VelocityOptions {
  double aoi = 25.0;   ///< area of influence: dilation radius in cells (of the smallest spacing)
  double sat = 0.1;    ///< velocity away from the demonstrations, in (0, 1)
  FirstWave firstWave = FirstWave::Solver;
  std::string solver = "auto";   ///< registered solver for FirstWave::Solver
  solvers::ParamSet solverParams;
  solvers::SolveOptions solveOptions;
};

/// What building the demonstration velocity map did.
struct VelocityReport {
  double dilateSeconds = 0.0;     ///< distance transform and tube
  double firstWaveSeconds = 0.0;  ///< F_p and the rescaling
  std::int64_t tubeCells = 0;     ///< cells within aoi of a demonstration
  solvers::SolveReport firstWave; ///< the solver's report (FirstWave::Solver)
};

/// The smallest supported sat: below it the speed contrast 1/sat makes the
/// second wave's arrival times span more than the solvers resolve well.
inline constexpr double minSaturation = 1e-6;

/// The largest supported aoi, in cells.
inline constexpr double maxAoi = 10000.0;

/// @brief The one check of aoi (cells), shared by learning, the CLI and the model loader.
/// @throw eikon::InvalidArgument unless aoi is in [0, maxAoi], printing it exactly.
double checkAoi(double aoi, std::string_view what = "aoi");

/// @brief The one check of an obstacle influence distance (world units): in
/// (0, engine::maxCoordinate].
/// @throw eikon::InvalidArgument naming @p what and the exact value.
double checkObstacleDistance(double distance, std::string_view what = "obstacle influence distance");

/// @brief The one check of sat, shared by learning, the CLI and the model loader.
/// @param what names the value's origin ("sat", "--sat", "M/model.json field 'sat'").
/// @throw eikon::InvalidArgument unless sat is in [minSaturation, 1), printing it exactly.
void checkSaturation(double sat, std::string_view what = "sat");

/// @brief The demonstration velocity map F in [sat, 1]: 1 on the demonstrations'
/// medial line, falling linearly with F_p to sat at the tube's edge, sat outside.
/// Works on dense and tiled grids; on a tiled grid only the tube's tiles are stored.
/// @tparam GridT the field grid type (DenseGrid or TiledGrid of double).
/// @param demoCells non-zero where a demonstration passes (rasteriseDemonstrations).
/// @throw eikon::InvalidArgument if aoi is not finite and ≥ 0, sat is not in
///        (0, 1), no cell is marked, the tube covers the whole grid (no cell to
///        start the first wave from), or as the solver registry and solve.
template <engine::FieldGrid GridT>
GridT demonstrationVelocity(const typename GridT::template Rebind<std::uint8_t>& demoCells,
                            const VelocityOptions& options, VelocityReport* report = nullptr);

/// The dense-grid form of demonstrationVelocity.
template <int N>
engine::DenseGrid<double, N> demonstrationVelocity(const engine::DenseGrid<std::uint8_t, N>& demoCells,
                                                   const VelocityOptions& options, VelocityReport* report = nullptr) {
  return demonstrationVelocity<engine::DenseGrid<double, N>>(demoCells, options, report);
}

/// @brief The saturated FM² velocity: 0 in obstacle cells, d/distance within
/// @p distance (world units) of the nearest obstacle cell, 1 beyond (and
/// everywhere if there is no obstacle). @p threads: the distance transform's
/// (0: OpenMP's default; engine::squaredDistanceTransform).
/// @throw eikon::InvalidArgument unless distance is finite and > 0.
template <engine::FieldGrid GridT>
GridT fm2Velocity(const typename GridT::template Rebind<std::uint8_t>& obstacles, double distance, int threads = 0);

template <int N>
engine::DenseGrid<double, N> fm2Velocity(const engine::DenseGrid<std::uint8_t, N>& obstacles, double distance,
                                         int threads = 0) {
  return fm2Velocity<engine::DenseGrid<double, N>>(obstacles, distance, threads);
}

/// @brief Eq. 5: F := min(sat · F_o, F) where sat · F_o < sat, with F_o the FM²
/// velocity of @p obstacles over @p distance. Obstacle cells get F = 0.
/// @p threads as in fm2Velocity.
/// @throw eikon::InvalidArgument if the layouts differ, sat is not in (0, 1] or
///        distance is not finite and > 0.
template <engine::FieldGrid GridT>
void mergeObstacles(GridT& velocity, const typename GridT::template Rebind<std::uint8_t>& obstacles, double sat,
                    double distance, int threads = 0);

}  // namespace eikon::fml

#include "eikon/fml/detail/velocity_map_impl.hpp"
