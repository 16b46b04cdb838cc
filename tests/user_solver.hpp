#pragma once
// A user's own solver for the registry tests: one a planner would register
// into a private registry. It hands each problem to the built-in binary-heap
// FMM, so it compiles in a moment for all six grid types; a built-in solver
// class used here instead would be compiled again in every test file that
// registers it (under the sanitizers the slowest files of the suite).

#include "eikon/solvers/registry.hpp"

#include <memory>
#include <string>
#include <utility>

namespace eikon::test {

template <class GridT>
class UserSolver final : public solvers::EikonalSolver<GridT> {
 public:
  /// @throw eikon::InvalidArgument if `scale` is outside [0.5, 2].
  UserSolver(solvers::SolverInfo info, const solvers::ParamSet& params)
      : info_(std::move(info)), inner_(solvers::Registry::global().create<GridT>("fmm-binary")) {
    (void)params.get(scaleSpec());  // checked as every solver checks its parameters; not used
  }
  const solvers::SolverInfo& info() const override { return info_; }

  static solvers::ParamSpec scaleSpec() {
    return {.name = "scale", .type = solvers::ParamType::Real, .defaultValue = 1.0, .min = 0.5, .max = 2.0,
            .description = "a parameter of the user's solver"};
  }

 protected:
  // The caller's threads and observer go on to the inner solve: progress and cancellation still work.
  solvers::SolveReport doSolve(const solvers::Problem<GridT>& problem, GridT& arrival,
                               const solvers::SolveContext& context) override {
    return inner_->solve(problem, arrival, solvers::SolveOptions{context.threads, context.observer});
  }

 private:
  solvers::SolverInfo info_;
  std::unique_ptr<solvers::EikonalSolver<GridT>> inner_;
};

/// The user's solver as a kind: its name, traits and typed parameter stated once.
struct UserKind {
  template <class GridT>
  using Solver = UserSolver<GridT>;
  static solvers::SolverInfo info() {
    // Traits other than the defaults, so that a registry dropping them would show.
    return {"mine-kind", "a user's solver kind",
            solvers::SolverTraits{.parallel = true, .exact = false, .order = 2, .earlyStop = false},
            {UserSolver<engine::DenseGrid2d>::scaleSpec()}};
  }
};

}  // namespace eikon::test
