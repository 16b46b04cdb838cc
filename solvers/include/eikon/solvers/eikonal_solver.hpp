#pragma once
/// @file
/// @brief The interface every Eikonal solver implements.

#include "eikon/solvers/problem.hpp"
#include "eikon/solvers/solve_report.hpp"
#include "eikon/solvers/solver_traits.hpp"

#include <string_view>

namespace eikon::solvers {

/// Run-time options of one solve.
struct SolveOptions {
  /// Threads for parallel solvers; 0 = the OpenMP default. Serial solvers ignore it.
  int threads = 0;
};

/// @brief An Eikonal solver for grids of type @p GridT.
///
/// Created configured (parameters are fixed at creation, see Registry), then
/// solved any number of times. A solve is one virtual call; the cell loops are
/// concrete templates behind it. Solvers own their scratch and are not copyable.
/// One solver object runs one solve at a time; create one per thread for
/// concurrent solves.
template <engine::FieldGrid GridT>
class EikonalSolver {
 public:
  using GridType = GridT;

  EikonalSolver() = default;
  EikonalSolver(const EikonalSolver&) = delete;
  EikonalSolver& operator=(const EikonalSolver&) = delete;
  virtual ~EikonalSolver() = default;

  virtual const SolverInfo& info() const = 0;
  std::string_view name() const { return info().name; }
  const SolverTraits& traits() const { return info().traits; }

  /// @brief Solves @p problem into @p arrival.
  /// @param arrival overwritten: final arrival times; +inf where a cell is an
  ///        obstacle, unreachable, or not accepted before a stop condition fired
  ///        (so every finite value is final).
  /// @return how the solve ended (SolveReport).
  /// @throw eikon::InvalidArgument for bad speeds, sources on obstacles, a
  ///        mismatched arrival grid (see validateProblem), or stop conditions
  ///        the solver does not support.
  virtual SolveReport solve(const Problem<GridT>& problem, GridT& arrival,
                            const SolveOptions& options = {}) = 0;
};

}  // namespace eikon::solvers
