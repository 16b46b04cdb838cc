#pragma once
/// @file
/// @brief A solver kind: the one place a solver states what the registry
/// lists (name, summary, traits, parameters) and which class template solves.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/solvers/solver_traits.hpp"

#include <concepts>

namespace eikon::solvers {

/// @brief What a solver kind provides: `info()`, the SolverInfo users choose
/// by, and `Solver<GridT>`, the class solving on grids of type GridT,
/// constructible from (SolverInfo, const ParamSet&). Each solver's header
/// defines its kind beside the class template; Registry::add<KindT>() and the
/// built-in list (one list drives instantiation and registration) take kinds.
template <class T>
concept SolverKind = requires {
  { T::info() } -> std::same_as<SolverInfo>;
  typename T::template Solver<engine::DenseGrid2d>;
};

/// A list of solver kinds.
template <SolverKind... KindTs>
struct KindList {
  static constexpr std::size_t size = sizeof...(KindTs);
};

}  // namespace eikon::solvers
