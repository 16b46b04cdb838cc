#pragma once
/// @file
/// @brief How fast marching reaches cells on a problem with a metric: the
/// state, values and bookkeeping of GenericMarch, with the neighbourhood and
/// update of the Riemannian scheme (metric_scheme.hpp).
///
/// When a cell x is accepted, the cells updated are those whose stencil reads
/// x (MetricScheme::forEachDependent), each from its own stencil's frozen
/// cells. The scheme is causal (an update exceeds every value it uses), so
/// cells are still accepted in increasing arrival order and the monotone
/// queue of `fmm` applies unchanged: the march solves the discrete scheme
/// exactly, as it does the isotropic one.

#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/metric_scheme.hpp"

namespace eikon::solvers {

/// @brief The access model of FmmSolver for problems with a metric, on any grid.
template <class GridT>
class MetricMarch : public GenericMarch<GridT> {
  using Base = GenericMarch<GridT>;

 public:
  static constexpr int n = GridT::dims;
  using Key = typename Base::Key;
  using Neighbour = typename Base::Neighbour;

  /// Binds the problem and builds its stencils.
  /// @throw eikon::InvalidArgument for an unsupported metric (MetricScheme::build).
  void begin(const Problem<GridT>& problem, GridT& arrival) {
    speed_ = &problem.speed();
    layout_ = &problem.layout();
    std::vector<engine::Index> sources;
    for (const Source& src : problem.sources()) sources.push_back(src.index);
    // An early-stopped wave reaches a fraction of the cells: no list of every cell's dependents.
    scheme_.build(problem.speed(), *problem.metric(), sources, !problem.stop().any());
    Base::begin(problem.speed(), arrival);
  }

  /// Keys are plain grid indices.
  std::size_t keyCount() const { return static_cast<std::size_t>(layout_->indexSpace()); }

  /// Calls fn(Neighbour) for each cell whose stencil reads @p k and that is
  /// neither frozen nor a source and has positive speed, in reach() order.
  template <class FnT>
  void forEachOpenNeighbour(Key k, FnT&& fn) const {
    scheme_.forEachDependent(layout_->cellOf(k), [&](engine::Index j, const engine::Coord<n>& cell) {
      const Neighbour nb{j, cell};
      if (open(nb)) fn(nb);
    });
  }
  bool open(const Neighbour& nb) const {
    const CellState s = Base::state(nb.index);
    return s != CellState::Frozen && s != CellState::Fixed && static_cast<double>(speed_->get(nb.index)) > 0.0;
  }

  /// The Riemannian update at @p nb from its frozen stencil cells (first order only).
  double update(const Neighbour& nb, int /*order*/) const {
    const double f = static_cast<double>(speed_->get(nb.index));
    return scheme_.update(
        nb.index, nb.cell, 1.0 / (f * f), [&](engine::Index j) { return Base::value(j); },
        [&](engine::Index j) { return Base::state(j) == CellState::Frozen; });
  }

  std::size_t bytes() const { return Base::bytes() + scheme_.bytes(); }

 private:
  const GridT* speed_ = nullptr;
  const typename GridT::LayoutType* layout_ = nullptr;
  MetricScheme<GridT> scheme_;
};

}  // namespace eikon::solvers
