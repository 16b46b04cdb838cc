#pragma once
/// @file
/// @brief The FM² (Fast Marching Square) planner, saturated variant.
///
/// Garrido, Moreno, Blanco, Jurewicz, "Path Planning for Mobile Robot
/// Navigation using Voronoi Diagram and Fast Marching", IJRA 2(1), 2011, and
/// Valero-Gómez, Gómez, Garrido, Moreno, "The Path to Efficiency: Fast Marching
/// Method for Safer, More Efficient Mobile Robot Trajectories", IEEE RAM 20(4),
/// 2013: a first wave from the obstacles gives each cell its distance to the
/// nearest obstacle; normalised to [0, 1] and saturated (values above sat set
/// to 1) it is a velocity map that keeps paths clear of obstacles without
/// the long detours of an unsaturated map; a second wave from the goal over
/// that map gives T, and the path descends T from the start.
/// The distance here is the exact Euclidean distance transform, which the
/// paper's first FMM wave approximates.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/fml/reproduce.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/param_set.hpp"
#include "eikon/solvers/solve_report.hpp"

#include <cstdint>
#include <string>

namespace eikon::fml {

struct Fm2Options {
  double sat = 0.2;  ///< saturation of the normalised distance map, in (0, 1]
  std::string solver = "auto";
  solvers::ParamSet solverParams;
  solvers::SolveOptions solveOptions;
  DescentOptions descent;
};

template <int N>
struct Fm2Plan {
  engine::DenseGrid<double, N> velocity;
  engine::DenseGrid<double, N> arrival;
  Reproduction<N> path;
  solvers::SolveReport wave;
  double seconds = 0.0;  ///< velocity map, wave and descent
};

/// @brief Plans from @p start to @p goal (world coordinates) around the
/// obstacle cells of @p obstacles (non-zero = occupied).
/// @throw eikon::InvalidArgument if sat is not in (0, 1], the goal is outside
///        the grid or in an obstacle, or as the solver registry and solve.
///        A start that cannot reach the goal is a status of the path.
template <int N>
Fm2Plan<N> planFm2(const engine::DenseGrid<std::uint8_t, N>& obstacles, const engine::WorldPoint<N>& start,
                   const engine::WorldPoint<N>& goal, const Fm2Options& options = {});

extern template Fm2Plan<2> planFm2<2>(const engine::DenseGrid<std::uint8_t, 2>&, const engine::WorldPoint<2>&,
                                      const engine::WorldPoint<2>&, const Fm2Options&);
extern template Fm2Plan<3> planFm2<3>(const engine::DenseGrid<std::uint8_t, 3>&, const engine::WorldPoint<3>&,
                                      const engine::WorldPoint<3>&, const Fm2Options&);
extern template Fm2Plan<4> planFm2<4>(const engine::DenseGrid<std::uint8_t, 4>&, const engine::WorldPoint<4>&,
                                      const engine::WorldPoint<4>&, const Fm2Options&);

}  // namespace eikon::fml
