// A planner-sized consumer of the installed (or add_subdirectory'd) eikon.
#include <eikon/engine/dense_grid.hpp>
#include <eikon/solvers/solve.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using Grid = eikon::engine::DenseGrid2d;
  const Grid speed(eikon::engine::GridGeometry<2>({51, 51}), 1.0);
  eikon::solvers::Problem<Grid> problem(speed);
  problem.addSource({25, 25});
  const auto solution = eikon::solvers::solve(problem, "fmm");
  const double t = solution.arrival.at({25, 35});
  std::printf("status %s, T(25, 35) = %g\n", std::string(eikon::solvers::toString(solution.report.status)).c_str(), t);
  return solution.report.status == eikon::solvers::SolveStatus::Converged && std::abs(t - 10.0) < 1e-12 ? 0 : 1;
}
