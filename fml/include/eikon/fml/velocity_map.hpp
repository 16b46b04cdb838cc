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
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/param_set.hpp"
#include "eikon/solvers/solve_report.hpp"

#include <cstdint>
#include <string>

namespace eikon::fml {

/// How F_p, the distance from the tube's outside, is computed.
enum class FirstWave {
  Solver,  ///< a solve with the named solver from every cell outside the tube (the paper's FMM)
  Exact,   ///< the exact Euclidean distance transform (what the FMM approximates; faster)
};

/// Parameters of the demonstration velocity map.
struct VelocityOptions {
  double aoi = 25.0;   ///< area of influence: dilation radius in cells (of the smallest spacing)
  double sat = 0.1;    ///< velocity away from the demonstrations, in (0, 1)
  FirstWave firstWave = FirstWave::Solver;
  std::string solver = "fmm";    ///< registered solver for FirstWave::Solver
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

/// @brief The demonstration velocity map F in [sat, 1]: 1 on the demonstrations'
/// medial line, falling linearly with F_p to sat at the tube's edge, sat outside.
/// @param demoCells non-zero where a demonstration passes (rasteriseDemonstrations).
/// @throw eikon::InvalidArgument if aoi is not finite and ≥ 0, sat is not in
///        (0, 1), no cell is marked, the tube covers the whole grid (no cell to
///        start the first wave from), or as the solver registry and solve.
template <int N>
engine::DenseGrid<double, N> demonstrationVelocity(const engine::DenseGrid<std::uint8_t, N>& demoCells,
                                                   const VelocityOptions& options, VelocityReport* report = nullptr);

/// @brief The saturated FM² velocity: 0 in obstacle cells, d/distance within
/// @p distance (world units) of the nearest obstacle cell, 1 beyond (and
/// everywhere if there is no obstacle).
/// @throw eikon::InvalidArgument unless distance is finite and > 0.
template <int N>
engine::DenseGrid<double, N> fm2Velocity(const engine::DenseGrid<std::uint8_t, N>& obstacles, double distance);

/// @brief Eq. 5: F := min(sat · F_o, F) where sat · F_o < sat, with F_o the FM²
/// velocity of @p obstacles over @p distance. Obstacle cells get F = 0.
/// @throw eikon::InvalidArgument if the layouts differ, sat is not in (0, 1] or
///        distance is not finite and > 0.
template <int N>
void mergeObstacles(engine::DenseGrid<double, N>& velocity, const engine::DenseGrid<std::uint8_t, N>& obstacles,
                    double sat, double distance);

/// Throws eikon::InvalidArgument unless sat is in (0, 1).
void checkSaturation(double sat);

extern template engine::DenseGrid<double, 2> demonstrationVelocity<2>(const engine::DenseGrid<std::uint8_t, 2>&,
                                                                      const VelocityOptions&, VelocityReport*);
extern template engine::DenseGrid<double, 3> demonstrationVelocity<3>(const engine::DenseGrid<std::uint8_t, 3>&,
                                                                      const VelocityOptions&, VelocityReport*);
extern template engine::DenseGrid<double, 4> demonstrationVelocity<4>(const engine::DenseGrid<std::uint8_t, 4>&,
                                                                      const VelocityOptions&, VelocityReport*);
extern template engine::DenseGrid<double, 2> fm2Velocity<2>(const engine::DenseGrid<std::uint8_t, 2>&, double);
extern template engine::DenseGrid<double, 3> fm2Velocity<3>(const engine::DenseGrid<std::uint8_t, 3>&, double);
extern template engine::DenseGrid<double, 4> fm2Velocity<4>(const engine::DenseGrid<std::uint8_t, 4>&, double);
extern template void mergeObstacles<2>(engine::DenseGrid<double, 2>&, const engine::DenseGrid<std::uint8_t, 2>&,
                                       double, double);
extern template void mergeObstacles<3>(engine::DenseGrid<double, 3>&, const engine::DenseGrid<std::uint8_t, 3>&,
                                       double, double);
extern template void mergeObstacles<4>(engine::DenseGrid<double, 4>&, const engine::DenseGrid<std::uint8_t, 4>&,
                                       double, double);

}  // namespace eikon::fml
