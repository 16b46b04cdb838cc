#pragma once
/// @file
/// @brief Extension velocities: a quantity given at the sources carried off
/// them along the characteristics of the arrival field T.
///
/// Adalsteinsson & Sethian, "The fast construction of extension velocities
/// in level set methods", J. Comput. Phys. 148, 1999: the extension E solves
/// ∇E · ∇T = 0 with E given at the sources, discretised with the upwind
/// terms of T's own update (local_update.hpp). Where T's quadratic at a cell
/// x is Σ_a c_a (t - v_a)² = 1/F² over the axes with v_a < t, E's equation
/// is Σ_a c_a (t - v_a)(E - E_a) = 0, so
///
///     E(x) = Σ_a w_a E_a / Σ_a w_a,   w_a = c_a (t - v_a) > 0,
///
/// with E_a the extension at the upwind neighbour along a (first order,
/// c_a = 1/h_a²), or (4 E₁ - E₂)/3 where T's update is second order on that
/// axis (c_a = 9/(4h_a²), v_a = (4T₁ - T₂)/3): the same terms, the same
/// neighbours, the same orders the update used.
///
/// Computed after the solve, from the final T: E(x) depends only on cells
/// of smaller T, so the cells are taken in an order where those come first
/// (a depth-first walk over that dependency graph; no sort). For an exact
/// marching solver (fmm, fmm-binary) the terms are exactly those of each
/// cell's last update, the neighbours frozen before it; for the others they
/// are the terms of the scheme at their converged (sweeps, fim) or untidy
/// (ufmm, pufmm) field. One pass, O(N) reads of T and E a cell, whatever the
/// solver; bitwise the same for any thread count, since T is.
///
/// Periodic axes wrap (engine::axisStep). Isotropic problems only: a
/// Riemannian problem's characteristics are not the gradient's.

#include "eikon/engine/grid_concept.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/error.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/problem.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace eikon::solvers {

/// Supported extension values at the sources: within ±maxExtensionValue.
/// Extended values are weighted means of these, at second order of
/// extrapolations (4E₁ - E₂)/3, whose recurrence is stable (roots 1 and
/// 1/3): they stay within a small multiple of the range given.
inline constexpr double maxExtensionValue = 1e100;

/// Scratch bytes a cell the extension needs at most beyond its own grid: one
/// byte of walk per cell on the longest dependency chain, in a vector that
/// grows by doubling (the old and the new buffer at once: three).
inline constexpr double extensionScratchBytesPerCell = 3.0;

/// What one extension did.
struct ExtensionReport {
  std::int64_t extendedCells = 0;  ///< cells given a value, the sources included
  double seconds = 0.0;            ///< wall time of the extension
};

/// @brief The extension of one solve (see the file comment). Built on the
/// arrival field and the extension grid; run() does the work.
template <engine::FieldGrid GridT>
class CharacteristicExtension {
 public:
  static constexpr int n = GridT::dims;
  using Index = engine::Index;
  using Cell = engine::Coord<n>;

  /// @param arrival the solved field (+inf: no value).
  /// @param extension holds the values at the source cells; every other cell
  ///        is overwritten.
  /// @param order 1 or 2, the order of the solve.
  CharacteristicExtension(const GridT& arrival, GridT& extension, int order)
      : arrival_(arrival), extension_(extension), layout_(arrival.layout()), order_(order),
        invH2_(inverseSquaredSpacing(arrival.layout())) {}

  /// Gives every cell of finite arrival its extension (NaN elsewhere); the
  /// source cells keep theirs. @return the cells given a value.
  /// @throw eikon::InvalidArgument if a cell of finite arrival other than a
  ///        source has no neighbour before it in (arrival, index) order.
  std::int64_t run(std::span<const Source> sources) {
    std::vector<std::pair<Index, double>> seeds;
    seeds.reserve(sources.size());
    for (const Source& s : sources) seeds.emplace_back(s.index, value(extension_, s.index));
    extension_.fill(nan);
    for (const auto& [index, v] : seeds) extension_.set(index, static_cast<Value>(v));
    std::int64_t extended = 0;
    layout_.forEachIndex([&](Index i) {
      if (!(value(arrival_, i) < inf)) return;
      ++extended;
      if (std::isnan(value(extension_, i))) walkFrom(i, layout_.cellOf(i));
    });
    return extended;
  }

 private:
  using Value = typename GridT::value_type;
  static constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();

  template <class G>
  static double value(const G& grid, Index i) {
    return static_cast<double>(grid.get(i));
  }

  // One upwind term of a cell: its neighbour one step (and, second order,
  // two steps) away on the upwind side of an axis, and its weight.
  struct Term {
    Index near;
    Index far;
    int axis;
    int side;
    bool second;
    double weight;
  };
  // A step of the walk: (axis, side, steps) in a byte.
  static std::uint8_t moveCode(int axis, int side, int steps) {
    return static_cast<std::uint8_t>(axis * 4 + (side > 0 ? 2 : 0) + (steps - 1));
  }

  // The terms of T's update at cell i (see upwindGather: per axis the smaller
  // neighbour, the lower side on ties, second order where the next cell on
  // that side is not larger; a term counts where its value is below t).
  int gather(Index i, const Cell& c, double t, std::array<Term, n>& terms) const {
    int count = 0;
    for (int a = 0; a < n; ++a) {
      Index lo = 0;
      Index hi = 0;
      const double vlo = engine::axisStep(layout_, i, c, a, -1, 1, lo) ? value(arrival_, lo) : inf;
      const double vhi = engine::axisStep(layout_, i, c, a, +1, 1, hi) ? value(arrival_, hi) : inf;
      const int side = vhi < vlo ? +1 : -1;
      const double t1 = side > 0 ? vhi : vlo;
      if (!(t1 < t)) continue;
      Term term{side > 0 ? hi : lo, 0, a, side, false, invH2_[a] * (t - t1)};
      Index far = 0;
      if (order_ >= 2 && engine::axisStep(layout_, i, c, a, side, 2, far)) {
        const double t2 = value(arrival_, far);
        if (t2 <= t1) {
          const double v = (4.0 * t1 - t2) / 3.0;
          if (!(v < t)) continue;  // the quadratic drops this axis
          term = {term.near, far, a, side, true, 2.25 * invH2_[a] * (t - v)};
        }
      }
      terms[static_cast<std::size_t>(count++)] = term;
    }
    return count;
  }

  // The neighbour of i that precedes it in (T, index) order, the smallest
  // such: the one dependency of a cell whose terms all vanished in round-off
  // (t equal to its neighbours' values). -1 if there is none.
  int tieMove(Index i, const Cell& c, double t, Index& out) const {
    int move = -1;
    double best = t;
    Index bestIndex = i;
    for (int a = 0; a < n; ++a) {
      for (const int side : {-1, +1}) {
        Index j = 0;
        if (!engine::axisStep(layout_, i, c, a, side, 1, j)) continue;
        const double v = value(arrival_, j);
        if (v < best || (v == best && j < bestIndex)) {
          best = v;
          bestIndex = j;
          out = j;
          move = moveCode(a, side, 1);
        }
      }
    }
    return move;
  }

  // Extends cell i if its dependencies have values, and returns -1; else
  // returns the move to a dependency without one.
  int settle(Index i, const Cell& c) {
    const double t = value(arrival_, i);
    std::array<Term, n> terms;
    const int count = gather(i, c, t, terms);
    double num = 0.0;
    double den = 0.0;
    for (int k = 0; k < count; ++k) {
      const Term& term = terms[static_cast<std::size_t>(k)];
      const double e1 = value(extension_, term.near);
      if (std::isnan(e1)) return moveCode(term.axis, term.side, 1);
      double e = e1;
      if (term.second) {
        const double e2 = value(extension_, term.far);
        if (std::isnan(e2)) return moveCode(term.axis, term.side, 2);
        e = (4.0 * e1 - e2) / 3.0;
      }
      num += term.weight * e;
      den += term.weight;
    }
    if (den > 0.0) {
      const auto e = static_cast<Value>(num / den);
      // NaN marks a cell not yet settled: storing one would make the walk
      // come back to it for ever. Only a value type narrower than the
      // supported range (a float grid near its limit) can overflow so.
      if (std::isnan(static_cast<double>(e))) {
        throw InvalidArgument("the extension at cell " + engine::toString<n>(c) +
                              " overflows the grid's value type; give smaller values at the sources");
      }
      extension_.set(i, e);
      return -1;
    }
    Index j = 0;
    const int move = tieMove(i, c, t, j);
    if (move < 0) {
      // Nothing precedes i, so nothing reached it: not a solve's field.
      throw InvalidArgument("the arrival at cell " + engine::toString<n>(c) + " is " + engine::exactString(t) +
                            ", below its neighbours', and the cell is no source: the arrival grid is not a "
                            "solution of the problem");
    }
    const double e = value(extension_, j);
    if (std::isnan(e)) return move;
    extension_.set(i, static_cast<Value>(e));
    return -1;
  }

  // Depth first from cell i: moves to a dependency without a value until
  // one can be settled, then back. The walk keeps only its moves (a byte
  // each), undone on the way back; each cell is settled once.
  void walkFrom(Index i, Cell c) {
    walk_.clear();
    while (true) {
      const int move = settle(i, c);
      if (move >= 0) {
        walk_.push_back(static_cast<std::uint8_t>(move));
        step(i, c, move, +1);
        continue;
      }
      if (walk_.empty()) return;
      const int back = walk_.back();
      walk_.pop_back();
      step(i, c, back, -1);
    }
  }

  // Applies move (direction +1) or undoes it (-1).
  void step(Index& i, Cell& c, int move, int direction) const {
    const int axis = move / 4;
    const int side = ((move & 2) != 0 ? +1 : -1) * direction;
    const int steps = (move & 1) + 1;
    Index next = 0;
    engine::axisStep(layout_, i, c, axis, side, steps, next);
    i = next;
    c = engine::axisStepCell<n>(c, layout_.shape(), axis, side, steps);
  }

  const GridT& arrival_;
  GridT& extension_;
  const typename GridT::LayoutType& layout_;
  int order_;
  std::array<double, n> invH2_;
  std::vector<std::uint8_t> walk_;
};

/// @brief Writes the value of each source into @p extension, for sources
/// given as a list: @p values[k] is the value of problem.sources()[k]. A cell
/// given twice takes the value of the source whose arrival holds there (the
/// smaller initial value; the first given on a tie). Other cells are left.
/// @throw eikon::InvalidArgument if the counts differ.
template <engine::FieldGrid GridT>
void seedExtension(const Problem<GridT>& problem, std::span<const double> values, GridT& extension) {
  const auto sources = problem.sources();
  if (values.size() != sources.size()) {
    throw InvalidArgument(std::to_string(values.size()) + " extension values for " + std::to_string(sources.size()) +
                          " sources");
  }
  std::vector<std::size_t> order(sources.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sources[a].index < sources[b].index ||
           (sources[a].index == sources[b].index && sources[a].value < sources[b].value);
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && sources[order[k]].index == sources[order[k - 1]].index) continue;
    extension.set(sources[order[k]].index, static_cast<typename GridT::value_type>(values[order[k]]));
  }
}

/// @brief Extends the values @p extension holds at the source cells of
/// @p problem along the characteristics of @p arrival, its solution (see the
/// file comment).
/// @param arrival the field a solve of @p problem wrote.
/// @param extension in: the values at the source cells (a cell given twice
///        has one value; every other cell is ignored); out: the extension at
///        every cell of finite arrival, the sources keeping theirs, NaN at
///        the others (obstacles, unreached, beyond a stop).
/// @param order the order the solve used, 1 or 2.
/// @throw eikon::InvalidArgument for a Riemannian problem, an order other
///        than 1 or 2, grids that do not match the speed grid or that alias
///        each other, or a value at a source that is not within
///        ±maxExtensionValue (naming the cell and the value).
/// @brief The checks of an extension's input, before any work: made by
/// extendFromSources, and by solveExtended before it solves.
/// @throw eikon::InvalidArgument for a Riemannian problem, an extension grid
///        that does not match the speed grid or is that grid, or a value at a
///        source that is not within ±maxExtensionValue (naming the cell and the value).
template <engine::FieldGrid GridT>
void checkExtensionInput(const Problem<GridT>& problem, const GridT& extension) {
  constexpr int n = GridT::dims;
  if (problem.metric() != nullptr) {
    throw InvalidArgument("extension velocities are computed for isotropic problems; this one has a metric");
  }
  const GridT& speed = problem.speed();
  if (!(extension.layout() == speed.layout())) {
    throw InvalidArgument("extension grid " + engine::geometryString<n>(extension.geometry()) +
                          " does not match the speed grid " + engine::geometryString<n>(speed.geometry()));
  }
  if (&extension == &speed) {
    throw InvalidArgument("the extension grid is the speed grid: the extension would overwrite its own input");
  }
  for (const Source& s : problem.sources()) {
    const double v = static_cast<double>(extension.get(s.index));
    if (!(std::abs(v) <= maxExtensionValue)) {
      engine::requireInRange(v, -maxExtensionValue, maxExtensionValue,
                             "the extension value at source " + engine::toString<n>(speed.layout().cellOf(s.index)));
    }
  }
}

/// @brief Extends the values @p extension holds at the source cells of
/// @p problem along the characteristics of @p arrival, its solution (see the
/// file comment).
/// @param arrival the field a solve of @p problem wrote.
/// @param extension in: the values at the source cells (a cell given twice
///        has one value; every other cell is ignored); out: the extension at
///        every cell of finite arrival, the sources keeping theirs, NaN at
///        the others (obstacles, unreached, beyond a stop).
/// @param order the order the solve used, 1 or 2.
/// When it throws after the checks (an arrival that is not a solution),
/// @p extension's values are unspecified: the seeds are not kept.
/// @throw eikon::InvalidArgument as checkExtensionInput; for an order other
///        than 1 or 2, an arrival grid that does not match the speed grid or
///        is the extension grid, or an arrival that is not a solution (a cell
///        other than a source below all its neighbours).
/// Complexity: O(N) reads a cell of finite arrival; scratch at most
/// extensionScratchBytesPerCell a cell.
template <engine::FieldGrid GridT>
ExtensionReport extendFromSources(const Problem<GridT>& problem, const GridT& arrival, GridT& extension,
                                  int order = 1) {
  constexpr int n = GridT::dims;
  const auto start = std::chrono::steady_clock::now();
  checkExtensionInput(problem, extension);
  engine::requireInRange(order, 1, 2, "extension order");
  if (!(arrival.layout() == problem.speed().layout())) {
    throw InvalidArgument("arrival grid " + engine::geometryString<n>(arrival.geometry()) +
                          " does not match the speed grid " + engine::geometryString<n>(problem.speed().geometry()));
  }
  if (&extension == &arrival) {
    throw InvalidArgument("the extension grid is the arrival grid: the extension would overwrite its own input");
  }
  CharacteristicExtension<GridT> walk(arrival, extension, order);
  ExtensionReport report;
  report.extendedCells = walk.run(problem.sources());
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace eikon::solvers
