#pragma once
/// @file
/// @brief Numbers the distinct metric values of a grid, so that a scheme
/// computes what it needs of a metric (a stencil, a table of constants) once
/// per distinct value instead of once per cell: a constant metric is one
/// value, a tiled metric one per distinct value in its allocated tiles plus
/// the uniform one. Used by every Riemannian scheme (MetricScheme, RingScheme).

#include "eikon/engine/coord.hpp"
#include "eikon/engine/sym_matrix.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/metric_stencil.hpp"
#include "eikon/solvers/scratch.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

namespace eikon::solvers {

/// @brief A metric id per cell, in a grid of @p GridT's kind.
template <class GridT>
class MetricIds {
 public:
  static constexpr int n = GridT::dims;
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<n>>;
  using IdGrid = typename GridT::template Rebind<std::uint32_t>;

  /// @brief Gives every passable cell (speed > 0) the id of its metric's
  /// value, compared by bits; other cells keep id 0, the uniform value's
  /// (tiled) or the first passable cell's (dense). Calls add(m) once per
  /// distinct value, in the order of the first cell holding it (index order;
  /// a tiled metric's uniform value first), and takes the id add returns.
  /// Complexity: one pass over the cells and a hash lookup where the metric
  /// differs from the cell before.
  /// @param always allocate the id grid even if every passable cell has the
  ///        uniform value's id; with false, the grid is allocated only once a
  ///        cell's id differs, and a constant metric costs no memory a cell.
  /// @return the id grid, which the caller may mark (ids below 2^31 leave it
  ///         the top bit); null if @p always is false and no cell needs it.
  /// @throw eikon::InvalidArgument naming the first cell (index order) whose
  ///        metric is not supported (metricDefect), with the reason, or the
  ///        tiled metric's uniform value; or more than 2^31 distinct values.
  /// @pre add returns 0, 1, 2, ... in the order it is called.
  template <class AddT>
  IdGrid* number(const GridT& speed, const MetricGrid& metric, AddT&& add, bool always = true) {
    std::unordered_map<engine::SymMatrix<n>, std::uint32_t, engine::SymMatrixBitsHash<n>, engine::SymMatrixBitsEqual<n>>
        seen;
    const auto lookup = [&](const engine::SymMatrix<n>& m, const engine::Index* cell) {
      const auto found = seen.find(m);
      if (found != seen.end()) return found->second;
      const std::string defect = metricDefect<n>(m);
      if (!defect.empty()) {
        const std::string where = cell != nullptr ? "metric at cell " + engine::toString<n>(speed.layout().cellOf(*cell))
                                                  : "the metric's uniform value";
        throw InvalidArgument(where + " " + defect);
      }
      if (seen.size() >= (std::size_t{1} << 31)) throw InvalidArgument("metric: more than 2^31 distinct values");
      const std::uint32_t id = add(m);
      seen.emplace(m, id);
      return id;
    };
    // Cells of unallocated tiles share the uniform value: its id (0) is the
    // id grid's own uniform value, so that grid allocates only where they
    // differ. On a dense grid the first passable cell's id is 0 too.
    if constexpr (requires { metric.uniformValue(); }) (void)lookup(metric.uniformValue(), nullptr);
    const auto& layout = speed.layout();
    IdGrid* ids = always ? &ids_.get(layout, 0) : nullptr;
    engine::SymMatrix<n> previous{};
    std::uint32_t previousId = std::numeric_limits<std::uint32_t>::max();
    layout.forEachIndex([&](engine::Index i) {
      if (!(static_cast<double>(speed.get(i)) > 0.0)) return;
      const engine::SymMatrix<n> m = metric.get(i);
      if (previousId == std::numeric_limits<std::uint32_t>::max() || !m.sameBits(previous)) {
        previousId = lookup(m, &i);
        previous = m;
      }
      if (previousId == 0) return;
      if (ids == nullptr) ids = &ids_.get(layout, 0);  // the cells before this one all hold id 0
      ids->set(i, previousId);
    });
    return ids;
  }

  std::size_t bytes() const { return ids_.bytes(); }

 private:
  Scratch<IdGrid> ids_;
};

}  // namespace eikon::solvers
