#pragma once
/// @file
/// @brief `auto`: the solver that picks, per problem, one of the registered solvers.

#include "eikon/error.hpp"
#include "eikon/solvers/auto_choice.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/problem_features.hpp"
#include "eikon/solvers/registry.hpp"

#include <memory>
#include <string>
#include <utility>

namespace eikon::solvers {

template <engine::FieldGrid GridT>
class AutoSolver;

/// `auto` as the registry lists it.
struct AutoKind {
  template <class GridT>
  using Solver = AutoSolver<GridT>;
  /// `exact`: 1 to choose only solvers that converge to the exact discrete solution.
  static ParamSpec exactSpec() {
    return {.name = "exact", .type = ParamType::Integer, .defaultValue = 0, .min = 0, .max = 1,
            .description = "1: choose only solvers exact for the discrete scheme (never an untidy queue)"};
  }
  static SolverInfo info() {
    // Scratch: the most any solver it chooses takes (fmm's 40 B a cell).
    return {"auto",
            "chooses fmm, ufmm, pufmm, lsm or fim per problem (size, speed roughness, stop conditions, metric, "
            "threads) by rules measured with eikon bench (auto_choice.hpp)",
            SolverTraits{.parallel = true, .exact = false, .order = 1, .earlyStop = true, .riemannian = true,
                         .periodic = true, .scratchBytesPerCell = 40},
            {exactSpec()}};
  }
};

/// @brief Chooses a registered solver per problem (chooseSolver on
/// describeProblem's features) and hands it the solve.
///
/// The solve is the chosen solver's, bit for bit: its field, its report
/// (SolveReport::solver names it, SolveReport::choice says why), and its
/// semantics where they differ: a cancelled solve keeps only final values when
/// a marcher ran, upper bounds when a sweeper did (SolveStatus::Cancelled).
/// The choice never depends on the thread count, so the field is the same bits
/// with any. Choosing costs validation's pass over the speeds plus, when no
/// metric or stop condition decides it, O(N · 8192) to sample the roughness.
/// The chosen solver is created from Registry::global() and kept, with its
/// scratch, until a solve chooses another: at most one solver's scratch is held.
template <engine::FieldGrid GridT>
class AutoSolver final : public EikonalSolver<GridT> {
 public:
  /// @throw eikon::InvalidArgument if `exact` is not 0 or 1.
  AutoSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), exact_(params.get(AutoKind::exactSpec()) != 0.0) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  /// @throw eikon::Error if a rule chose a solver that cannot honour the
  ///        problem (a bug in the rules, never a silently wrong solve).
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    const ProblemFeatures features = describeProblem(problem, context.stats);
    const SolverChoice choice = chooseSolver(features, exact_);
    EikonalSolver<GridT>& chosen = solverNamed(choice.solver);
    requireHonours(chosen.traits(), features, choice.solver);
    SolveReport report = EikonalSolver<GridT>::delegateSolve(chosen, problem, arrival, context);
    report.choice = choice.reason;
    return report;
  }

 private:
  EikonalSolver<GridT>& solverNamed(const std::string& name) {
    if (!current_ || current_->name() != name) {
      current_.reset();  // its scratch goes before the next solver's comes
      current_ = Registry::global().create<GridT>(name);
    }
    return *current_;
  }

  void requireHonours(const SolverTraits& traits, const ProblemFeatures& f, const std::string& name) const {
    const bool ok = (!f.stop || traits.earlyStop) && (!f.metric || traits.riemannian) &&
                    (!f.periodic || traits.periodic) && (!exact_ || traits.exact);
    if (!ok) throw Error("auto chose '" + name + "', which cannot honour this problem: a bug in auto_choice.cpp");
  }

  SolverInfo info_;
  bool exact_;
  std::unique_ptr<EikonalSolver<GridT>> current_;
};

}  // namespace eikon::solvers
