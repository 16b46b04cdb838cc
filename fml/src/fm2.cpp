#include "eikon/fml/fm2.hpp"

#include "eikon/engine/distance_transform.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/solve.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace eikon::fml {

template <int N>
Fm2Plan<N> planFm2(const engine::DenseGrid<std::uint8_t, N>& obstacles, const engine::WorldPoint<N>& start,
                   const engine::WorldPoint<N>& goal, const Fm2Options& options) {
  if (!(options.sat > 0.0 && options.sat <= 1.0)) {
    throw InvalidArgument("FM2 saturation is " + engine::exactString(options.sat) + "; it must lie in (0, 1]");
  }
  const engine::Stopwatch watch;
  const auto& g = obstacles.geometry();
  if (!goal.allFinite()) throw InvalidArgument("goal has a non-finite coordinate");
  const engine::Coord<N> goalCell = g.nearestCellOf(goal);
  if (!g.contains(goalCell)) {
    throw InvalidArgument("goal " + engine::toString<N>(goalCell) + " is outside the " + engine::shapeString<N>(g.shape()) +
                          " map");
  }
  if (obstacles.at(goalCell)) throw InvalidArgument("goal " + engine::toString<N>(goalCell) + " lies in an obstacle");

  engine::DenseGrid<double, N> velocity = engine::distanceToMask(obstacles, options.solveOptions.threads);
  double largest = 0.0;
  for (double d : velocity.values()) {
    if (d < std::numeric_limits<double>::infinity()) largest = std::max(largest, d);
  }
  // Normalised to [0, 1], then saturated: everything beyond sat · max moves at full speed.
  const double saturation = options.sat * largest;
  for (double& v : velocity.values()) v = saturation > 0 ? std::min(1.0, v / saturation) : 1.0;

  solvers::Problem<engine::DenseGrid<double, N>> problem(velocity);
  problem.addSource(goalCell, 0.0);
  auto solution = solvers::solve(problem, options.solver, options.solverParams, options.solveOptions);
  Fm2Plan<N> plan{std::move(velocity), std::move(solution.arrival), {}, solution.report, 0.0};
  DescentOptions descent = options.descent;
  descent.maxSpeed = 1.0;
  plan.path = descend(plan.arrival, plan.velocity, goal, start, descent);
  plan.seconds = watch.seconds();
  return plan;
}

template Fm2Plan<2> planFm2<2>(const engine::DenseGrid<std::uint8_t, 2>&, const engine::WorldPoint<2>&,
                               const engine::WorldPoint<2>&, const Fm2Options&);
template Fm2Plan<3> planFm2<3>(const engine::DenseGrid<std::uint8_t, 3>&, const engine::WorldPoint<3>&,
                               const engine::WorldPoint<3>&, const Fm2Options&);
template Fm2Plan<4> planFm2<4>(const engine::DenseGrid<std::uint8_t, 4>&, const engine::WorldPoint<4>&,
                               const engine::WorldPoint<4>&, const Fm2Options&);

}  // namespace eikon::fml
