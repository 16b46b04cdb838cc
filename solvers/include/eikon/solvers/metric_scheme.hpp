#pragma once
/// @file
/// @brief The Riemannian scheme of a problem with a metric: every cell's
/// stencil (metric_stencil.hpp), the cells an accepted cell can update, and
/// the local update, for the marching and iterative solvers alike.
///
/// Cells whose metric has the same bits share one decomposition, computed
/// once: a constant metric costs one decomposition, a tiled metric one per
/// distinct value in its allocated tiles plus the uniform one. Building costs
/// one pass over the cells and one decomposition per distinct metric
/// (Selling: O(log κ) flips; 4-D: a small linear program).
///
/// A cell's stencil may not let the wave reach it. Near the grid's border a
/// stencil vector may leave the grid (a neighbour outside is unusable, its
/// term drops): within a stencil length of a corner whole families of cells
/// read only each other (cells on a lattice line that leaves the grid at both
/// ends). Where the metric turns fast (a spiral's centre), the cells around a
/// source may have no stencil that reads it; beside an obstacle, a stencil
/// may read only obstacle cells. At those cells (a stencil that leaves the
/// grid, one that reads an obstacle, within a stencil length of a source) the
/// update is the smaller of the metric update and a fallback: the isotropic
/// scheme on the face neighbours at the slowest speed the metric allows
/// (coefficient λ_min(D) on every axis, λ_min(D)·I ≤ D). Both are monotone
/// and causal, so their minimum is too, and its Hamiltonian is the larger of
/// the two, the metric's (λ_min|p|² ≤ pᵀDp): the minimum stays consistent.
/// The fallback everywhere would reach every cell a face path reaches and
/// lowered the error (1024², ratio 10 at 30°: mean 5.4 → 3.1 cells), but it
/// cost fmm 1.4x and fim 8x the updates (its face paths run ahead of the wave
/// across the slow direction and keep a wide band active), so it is kept to
/// where a stencil can fail. Where the metric turns within a stencil length
/// (spiral:100 on 256²) cells can still stay unreached (+inf).
///
/// The cells an accepted cell x can update (forEachDependent) are those whose
/// stencil reads x. On a dense grid, for a solve that is not stopped early,
/// they are listed once, when the scheme is built: each cell's dependents as indices into reach(), in reach() order
/// (2 bytes each, 2·terms + 2n at most a cell, and 8 bytes a cell for where
/// its list starts). Without the list each acceptance would test every offset
/// of reach() (the union of all stencils' vectors: hundreds where the metric
/// turns from cell to cell, as a learned direction field does). Tiled grids
/// keep the test, so that the list does not cost memory in unallocated tiles,
/// and so do early-stopped waves (an FML query), which accept a fraction of
/// the cells the list would cost. Where every cell has the same stencil (a
/// constant metric) no list is needed: the dependents of a cell a stencil
/// length from the border are the stencil's offsets, and the face steps
/// whose cell takes the fallback, in reach() order as the list would hold them.
///
/// Wide stencils have a property of every such scheme (Mirebeau 2019): a
/// stencil vector e steps over the cells between x and x ± e, so an obstacle
/// thinner than the longest vector (|e|∞ cells, about the anisotropy ratio at
/// worst) can be crossed diagonally. Obstacles meant to block must be at least
/// that thick; isotropic and axis-aligned metrics have unit vectors only.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/sym_matrix.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/metric_ids.hpp"
#include "eikon/solvers/metric_stencil.hpp"
#include "eikon/solvers/scratch.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <set>
#include <span>
#include <vector>

namespace eikon::solvers {

/// @brief Stencils of a metric field over a grid of type @p GridT.
template <class GridT>
class MetricScheme {
 public:
  static constexpr int n = GridT::dims;
  using Offset = std::array<std::int32_t, n>;
  using Decomposition = StencilDecomposition<n>;
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<n>>;
  using IdGrid = typename GridT::template Rebind<std::uint32_t>;

  /// @brief Decomposes the metric of every passable cell (speed > 0) and
  /// marks the cells that take the fallback (see the file comment): those
  /// within a stencil length of a source, those whose stencil reads an
  /// obstacle; those whose stencil leaves the grid are found as they update.
  /// @throw eikon::InvalidArgument naming the first cell (index order) whose
  ///        metric is not supported (metricDefect), with the reason.
  /// @param listDependents list every cell's dependents (dense grids; see the
  ///        file comment): worth its O(cells) cost when the solve reaches most
  ///        cells, not for an early-stopped wave that touches a fraction of them.
  void build(const GridT& speed, const MetricGrid& metric, std::span<const engine::Index> sources,
             bool listDependents = true) {
    layout_ = &speed.layout();
    table_.clear();
    fallback_.clear();
    stencilReach_.clear();
    reach_.clear();
    dependentsStart_.clear();
    dependents_.clear();
    IdGrid& ids = *ids_.number(speed, metric, [&](const engine::SymMatrix<n>& m) { return addMetric(m); });
    idGrid_ = &ids;
    collectReach();
    markFallbacks(speed, ids, sources);
    stepReach();
    // One stencil for every cell: its dependents are the same offsets
    // everywhere, which forEachDependent finds without a list.
    uniformRungs_.clear();
    if (table_.size() == 1 && !reachStep_.empty()) {
      for (const Offset& u : reach_) uniformRungs_.push_back(uses(table_[0], u) ? 1 : 0);
    } else if (listDependents) {
      listAllDependents();
    }
  }

  const Decomposition& at(engine::Index i) const { return table_[idGrid_->get(i) & ~fallbackBit]; }
  /// The fallback coefficient λ_min(D) of the cell's metric (see the file comment).
  double fallbackRho(engine::Index i) const { return fallback_[idGrid_->get(i) & ~fallbackBit]; }
  /// Whether the cell takes the fallback (a marked cell, or one whose stencil leaves the grid).
  bool takesFallback(engine::Index i, const engine::Coord<n>& cell) const {
    const std::uint32_t id = idGrid_->get(i);
    return (id & fallbackBit) != 0 || (!inside(cell, stencilReach_[id & ~fallbackBit]) && leavesGrid(at(i), cell));
  }
  /// The longest step of any stencil, max |e|∞ (at least 1).
  std::int64_t longestStep() const { return margin_; }
  /// Every ±offset of every stencil, sorted: the cells a cell's acceptance can update lie there.
  std::span<const Offset> reach() const { return reach_; }
  std::size_t distinctStencils() const { return table_.size(); }
  std::size_t bytes() const {
    return ids_.bytes() + table_.capacity() * sizeof(Decomposition) + fallback_.capacity() * sizeof(double) +
           stencilReach_.capacity() * sizeof(std::int32_t) +
           dependentsStart_.capacity() * sizeof(std::uint64_t) + dependents_.capacity() * sizeof(std::uint16_t);
  }

  /// @brief Calls fn(j, cell_j) for each cell y = x + u (u in reach()) inside
  /// the grid whose own stencil contains x, in reach() order: the cells whose
  /// update reads x.
  template <class FnT>
  void forEachDependent(const engine::Coord<n>& x, FnT&& fn) const {
    // A stencil length from every border no step leaves the grid: no bounds checks.
    const bool deep = inside(x, margin_);
    if (!dependentsStart_.empty()) {
      const engine::Index i = layout_->indexOf(x);
      const auto begin = dependentsStart_[static_cast<std::size_t>(i)];
      const auto end = dependentsStart_[static_cast<std::size_t>(i) + 1];
      for (auto p = begin; p < end; ++p) {
        const std::size_t r = dependents_[p];
        const Offset& u = reach_[r];
        engine::Coord<n> y{};
        if (deep) {
          for (int a = 0; a < n; ++a) y[a] = x[a] + u[a];
          fn(i + reachStep_[r], y);
        } else {
          // Near a border: an index step unless this step leaves the grid
          // (listed only where it lands in it, round a periodic axis).
          bool within = true;
          for (int a = 0; a < n; ++a) {
            y[a] = x[a] + u[a];
            within = within && y[a] >= 0 && y[a] < layout_->shape()[a];
          }
          if (within) {
            fn(i + reachStep_[r], y);
          } else {
            (void)shift(x, u, y);
            fn(layout_->indexOf(y), y);
          }
        }
      }
      return;
    }
    if (deep && !uniformRungs_.empty()) {
      // The one stencil's ±e_k always read x; the face steps where y takes the fallback.
      const engine::Index i = layout_->indexOf(x);
      for (std::size_t r = 0; r < reach_.size(); ++r) {
        engine::Coord<n> y;
        for (int a = 0; a < n; ++a) y[a] = x[a] + reach_[r][a];
        const engine::Index j = i + reachStep_[r];
        if (uniformRungs_[r] != 0 || takesFallback(j, y)) fn(j, y);
      }
      return;
    }
    for (const Offset& u : reach_) {
      engine::Coord<n> y;
      if (deep) {
        for (int a = 0; a < n; ++a) y[a] = x[a] + u[a];
      } else if (!shift(x, u, y)) {
        continue;
      }
      const engine::Index j = layout_->indexOf(y);
      const Decomposition& d = at(j);
      // The fallback reads the face neighbours.
      if (uses(d, u) || (isAxisStep(u) && takesFallback(j, y))) fn(j, y);
    }
  }

  /// @brief The Riemannian upwind update at @p cell (metricGather) from the
  /// cells known(j) says may be used, with values value(j).
  template <class ValueFnT, class KnownFnT>
  double update(engine::Index i, const engine::Coord<n>& cell, double rhs, const ValueFnT& value,
                const KnownFnT& known) const {
    const Decomposition& d = at(i);
    const double fallback = takesFallback(i, cell) ? fallbackUpdate(i, cell, rhs, value, known)
                                                   : std::numeric_limits<double>::infinity();
    // The cell's own stencil decides, not the longest: where the metric is
    // I (FML outside the tube) the unit steps leave the grid from the border layer only.
    if (inside(cell, stencilReach_[idGrid_->get(i) & ~fallbackBit])) {
      // Every x ± e_k is in the grid: the neighbour is an index step away (dense) or a cell step.
      return std::min(fallback, metricGather<n>(d, rhs, [&](int k, int side) {
        const Offset& e = d.offset[static_cast<std::size_t>(k)];
        engine::Index j;
        if constexpr (requires { layout_->strides(); }) {
          j = i;
          for (int a = 0; a < n; ++a) j += side * e[a] * layout_->strides()[a];
        } else {
          engine::Coord<n> y;
          for (int a = 0; a < n; ++a) y[a] = cell[a] + side * e[a];
          j = layout_->indexOf(y);
        }
        return known(j) ? static_cast<double>(value(j)) : std::numeric_limits<double>::infinity();
      }));
    }
    return std::min(fallback, metricGather<n>(d, rhs, [&](int k, int side) {
      const Offset& e = d.offset[static_cast<std::size_t>(k)];
      engine::Coord<n> y;
      if (!shift(cell, e, side, y)) return std::numeric_limits<double>::infinity();
      const engine::Index j = layout_->indexOf(y);
      return known(j) ? static_cast<double>(value(j)) : std::numeric_limits<double>::infinity();
    }));
  }

  /// Whether a vector of @p d leads outside the grid from @p cell, on either side.
  bool leavesGrid(const Decomposition& d, const engine::Coord<n>& cell) const {
    for (int k = 0; k < d.count; ++k) {
      const Offset& e = d.offset[static_cast<std::size_t>(k)];
      engine::Coord<n> y;
      if (!shift(cell, e, 1, y) || !shift(cell, e, -1, y)) return true;
    }
    return false;
  }

 private:
  // Whether @p c lies at least @p margin cells from every border.
  bool inside(const engine::Coord<n>& c, std::int64_t margin) const {
    for (int a = 0; a < n; ++a) {
      if (c[a] < margin || c[a] >= layout_->shape()[a] - margin) return false;
    }
    return true;
  }

  template <class ValueFnT, class KnownFnT>
  double fallbackUpdate(engine::Index i, const engine::Coord<n>& cell, double rhs, const ValueFnT& value,
                        const KnownFnT& known) const {
    Decomposition axes;
    for (int a = 0; a < n; ++a) {
      Offset e{};
      e[a] = 1;
      axes.add(fallbackRho(i), e);
    }
    return metricGather<n>(axes, rhs, [&](int k, int side) {
      engine::Coord<n> y;
      if (!shift(cell, axes.offset[static_cast<std::size_t>(k)], side, y)) return std::numeric_limits<double>::infinity();
      const engine::Index j = layout_->indexOf(y);
      return known(j) ? static_cast<double>(value(j)) : std::numeric_limits<double>::infinity();
    });
  }
  static bool isAxisStep(const Offset& u) {
    int sum = 0;
    for (int a = 0; a < n; ++a) sum += std::abs(u[a]);
    return sum == 1;
  }
  static double smallestEigenvalue(const engine::SymMatrix<n>& d) {
    Eigen::Matrix<double, n, n> a;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = d(i, j);
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, n, n>>(a, Eigen::EigenvaluesOnly).eigenvalues()(0);
  }
  static Offset negate(const Offset& e) {
    Offset out;
    for (int a = 0; a < n; ++a) out[a] = -e[a];
    return out;
  }
  // Whether the stencil d reads the cell at -u from its centre (u or -u among its vectors).
  static bool uses(const Decomposition& d, const Offset& u) {
    for (int k = 0; k < d.count; ++k) {
      const Offset& e = d.offset[static_cast<std::size_t>(k)];
      bool same = true, opposite = true;
      for (int a = 0; a < n; ++a) {
        same = same && e[a] == u[a];
        opposite = opposite && e[a] == -u[a];
      }
      if (same || opposite) return true;
    }
    return false;
  }
  // y = x + u; false where it leaves the grid. Periodic axes wrap.
  bool shift(const engine::Coord<n>& x, const Offset& u, engine::Coord<n>& y) const { return shift(x, u, 1, y); }
  // y = x + side · u (side ±1).
  bool shift(const engine::Coord<n>& x, const Offset& u, int side, engine::Coord<n>& y) const {
    bool wraps = false;
    for (int a = 0; a < n; ++a) {
      y[a] = x[a] + side * u[a];
      if (y[a] < 0 || y[a] >= layout_->shape()[a]) {
        if (!layout_->geometry().periodic(a)) return false;
        wraps = true;
      }
    }
    return !wraps || layout_->geometry().wrap(y);
  }

  // A new distinct metric (checked by MetricIds): decomposed, given the next id.
  std::uint32_t addMetric(const engine::SymMatrix<n>& m) {
    const engine::SymMatrix<n> dual = indexDual<n>(m, layout_->geometry().spacing());
    table_.push_back(decomposeDual<n>(dual));
    fallback_.push_back(smallestEigenvalue(dual));
    std::int32_t reach = 1;
    for (int k = 0; k < table_.back().count; ++k) {
      for (int a = 0; a < n; ++a) reach = std::max(reach, std::abs(table_.back().offset[static_cast<std::size_t>(k)][a]));
    }
    stencilReach_.push_back(reach);
    return static_cast<std::uint32_t>(table_.size() - 1);
  }

  static constexpr std::uint32_t fallbackBit = 1u << 31;  // in a cell's id: it takes the fallback

  // Marks the cells within margin_ (|·|∞) of a source and those whose stencil
  // reads an obstacle. Marking every source's box costs sources·(2·margin+1)^n
  // cells; past a few passes over the grid, every cell is marked instead.
  void markFallbacks(const GridT& speed, IdGrid& ids, std::span<const engine::Index> sources) {
    const auto mark = [&](engine::Index i) { ids.set(i, ids.get(i) | fallbackBit); };
    const double box = std::pow(2.0 * static_cast<double>(margin_) + 1.0, n);
    const bool all = static_cast<double>(sources.size()) * box > 4.0 * static_cast<double>(layout_->geometry().cellCount());
    layout_->forEachIndex([&](engine::Index i) {
      if (!(static_cast<double>(speed.get(i)) > 0.0)) return;
      if (all) return mark(i);
      const engine::Coord<n> x = layout_->cellOf(i);
      const Decomposition& d = at(i);
      for (int k = 0; k < d.count; ++k) {
        for (const int side : {1, -1}) {
          engine::Coord<n> y;
          const Offset& e = d.offset[static_cast<std::size_t>(k)];
          if (shift(x, e, side, y) && !(static_cast<double>(speed.get(layout_->indexOf(y))) > 0.0)) {
            return mark(i);
          }
        }
      }
    });
    if (all) return;
    for (const engine::Index s : sources) {
      const engine::Coord<n> c = layout_->cellOf(s);
      Offset d;
      d.fill(static_cast<std::int32_t>(-margin_));
      while (true) {  // every offset of the box [-margin, margin]^n, last axis fastest
        engine::Coord<n> y;
        if (shift(c, d, y) && static_cast<double>(speed.get(layout_->indexOf(y))) > 0.0) mark(layout_->indexOf(y));
        int a = n - 1;
        for (; a >= 0 && d[a] == margin_; --a) d[a] = static_cast<std::int32_t>(-margin_);
        if (a < 0) break;
        ++d[a];
      }
    }
  }

  void collectReach() {
    std::set<Offset> all;
    for (int a = 0; a < n; ++a) {  // the fallback's face steps
      Offset e{};
      e[a] = 1;
      all.insert(e);
      all.insert(negate(e));
    }
    for (const Decomposition& d : table_) {
      for (int k = 0; k < d.count; ++k) {
        all.insert(d.offset[static_cast<std::size_t>(k)]);
        all.insert(negate(d.offset[static_cast<std::size_t>(k)]));
      }
    }
    reach_.assign(all.begin(), all.end());
    margin_ = 1;
    for (const Offset& u : reach_) {
      for (int a = 0; a < n; ++a) margin_ = std::max<std::int64_t>(margin_, std::abs(u[a]));
    }
  }

  // Each reach_ offset as an index step (dense grids; tiled: none).
  void stepReach() {
    reachStep_.clear();
    if constexpr (requires { layout_->strides(); }) {
      for (const Offset& u : reach_) {
        engine::Index step = 0;
        for (int a = 0; a < n; ++a) step += u[a] * layout_->strides()[a];
        reachStep_.push_back(step);
      }
    }
  }

  // Lists every cell's dependents (see the file comment): for each cell y and
  // each vector u its update reads (±e_k, and the face steps where it takes
  // the fallback), y is a dependent of x = y - u. The lists hold exactly the
  // cells forEachDependent's test would find, in the same order.
  void listAllDependents() {
    if constexpr (requires { layout_->strides(); }) {
      if (table_.empty() || reachStep_.empty() || reach_.size() > std::numeric_limits<std::uint16_t>::max()) return;
      const auto cells = static_cast<std::size_t>(layout_->indexSpace());
      dependentsStart_.assign(cells + 1, 0);
      const auto rung = [&](const Offset& u) {
        return static_cast<std::size_t>(std::lower_bound(reach_.begin(), reach_.end(), u) - reach_.begin());
      };
      // Each distinct stencil's ±e_k as distinct reach() indices, found once; and the face steps'.
      std::vector<std::array<std::uint16_t, 2 * maxStencilTerms<n>>> stencilRungs(table_.size());
      std::vector<std::uint8_t> stencilCounts(table_.size(), 0);
      for (std::size_t t = 0; t < table_.size(); ++t) {
        auto& rungs = stencilRungs[t];
        std::uint8_t& count = stencilCounts[t];
        for (int k = 0; k < table_[t].count; ++k) {
          for (const Offset& u : {table_[t].offset[static_cast<std::size_t>(k)], negate(table_[t].offset[static_cast<std::size_t>(k)])}) {
            const auto r = static_cast<std::uint16_t>(rung(u));
            if (std::find(rungs.begin(), rungs.begin() + count, r) == rungs.begin() + count) rungs[count++] = r;
          }
        }
      }
      std::array<std::uint16_t, 2 * n> faceRungs{};
      for (int a = 0; a < n; ++a) {
        Offset e{};
        e[a] = 1;
        faceRungs[static_cast<std::size_t>(2 * a)] = static_cast<std::uint16_t>(rung(e));
        faceRungs[static_cast<std::size_t>(2 * a + 1)] = static_cast<std::uint16_t>(rung(negate(e)));
      }
      // Calls fn(x, r) for each cell x that has y among its dependents, u = reach_[r].
      auto forEachRead = [&](engine::Index j, auto&& fn) {
        const engine::Coord<n> y = layout_->cellOf(j);
        const std::size_t t = idGrid_->get(j) & ~fallbackBit;
        std::array<std::uint16_t, 2 * maxStencilTerms<n> + 2 * n> used;
        int count = stencilCounts[t];
        std::copy_n(stencilRungs[t].begin(), count, used.begin());
        if (takesFallback(j, y)) {
          const int stencil = count;
          for (const std::uint16_t r : faceRungs) {
            if (std::find(used.begin(), used.begin() + stencil, r) == used.begin() + stencil) {
              used[static_cast<std::size_t>(count++)] = r;
            }
          }
        }
        const bool deep = inside(y, margin_);
        for (int k = 0; k < count; ++k) {
          const std::size_t r = used[static_cast<std::size_t>(k)];
          engine::Coord<n> x;
          if (deep) {
            fn(j - reachStep_[r], r);
          } else if (shift(y, reach_[r], -1, x)) {
            fn(layout_->indexOf(x), r);
          }
        }
      };
      // Counts, then each list filled from its end (dependentsStart_[x + 1]
      // counts down to x's first entry), then the starts moved back one place.
      layout_->forEachIndex([&](engine::Index j) {
        forEachRead(j, [&](engine::Index x, std::size_t) { ++dependentsStart_[static_cast<std::size_t>(x) + 1]; });
      });
      for (std::size_t c = 0; c < cells; ++c) dependentsStart_[c + 1] += dependentsStart_[c];
      const std::uint64_t total = dependentsStart_[cells];
      dependents_.resize(total);
      // Cells in descending order: each list, filled from its end, comes out in
      // ascending y, nearly the ascending reach() order the sort below makes exact.
      for (auto j = static_cast<engine::Index>(cells) - 1; j >= 0; --j) {
        forEachRead(j, [&](engine::Index x, std::size_t r) {
          dependents_[--dependentsStart_[static_cast<std::size_t>(x) + 1]] = static_cast<std::uint16_t>(r);
        });
      }
      for (std::size_t c = 0; c < cells; ++c) dependentsStart_[c] = dependentsStart_[c + 1];
      dependentsStart_[cells] = total;
      for (std::size_t c = 0; c < cells; ++c) {  // reach() order, as the test finds them: a few entries, insertion sort
        std::uint16_t* first = dependents_.data() + dependentsStart_[c];
        std::uint16_t* last = dependents_.data() + dependentsStart_[c + 1];
        for (std::uint16_t* p = first + 1; p < last; ++p) {
          const std::uint16_t v = *p;
          std::uint16_t* q = p;
          for (; q > first && *(q - 1) > v; --q) *q = *(q - 1);
          *q = v;
        }
      }
    }
  }

  const typename GridT::LayoutType* layout_ = nullptr;
  std::vector<std::uint64_t> dependentsStart_;  // dense grids: where each cell's dependents start in dependents_
  std::vector<std::uint16_t> dependents_;       // indices into reach_
  std::vector<engine::Index> reachStep_;        // each reach_ offset as an index step (dense)
  std::vector<std::uint8_t> uniformRungs_;      // one stencil, dense: whether it reads reach_[r] (else empty)
  std::vector<Decomposition> table_;
  std::vector<double> fallback_;
  std::vector<Offset> reach_;
  std::int64_t margin_ = 1;  // the longest stencil step, |e|∞
  std::vector<std::int32_t> stencilReach_;  // each table_ entry's longest step, |e|∞ (at least 1)
  MetricIds<GridT> ids_;
  const IdGrid* idGrid_ = nullptr;
};

}  // namespace eikon::solvers
