#pragma once
/// @file
/// @brief The upwind local update shared by every solver.
///
/// Discretisation (Sethian 1996, "A fast marching level set method for
/// monotonically advancing fronts", PNAS 93; Sethian 1999, "Level Set Methods
/// and Fast Marching Methods", §8 for the second-order variant): for a cell x
/// with speed F, the Godunov upwind scheme
///
///     Σ_a max(D_a⁻T, -D_a⁺T, 0)² = 1 / F²
///
/// reduces, per axis a, to one term c_a (t - v_a)² with v_a the smaller known
/// neighbour value along a. First order: v = T₁, c = 1/h². Second order where
/// the second neighbour on the same side is known and T₂ ≤ T₁:
/// v = (4T₁ - T₂)/3, c = 9/(4h²). Terms with v_a ≥ t drop out (the max(…, 0)),
/// which is why the terms are taken in increasing v and the solution grown one
/// dimension at a time.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/metric_stencil.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

namespace eikon::solvers {

/// @brief @p t rounded to the field's value type @p ValueT (no change for
/// double). Solvers compute in double and compare a new value with the stored
/// one after this rounding: on a float field an update that rounds back to the
/// stored value is no change, where in double it would count as a decrease
/// that wakes the neighbours again and again without ever being stored.
template <class ValueT>
[[gnu::always_inline]] inline double roundToField(double t) {
  return static_cast<double>(static_cast<ValueT>(t));
}

/// One upwind axis of the local quadratic: coef · (t - value)².
struct UpwindTerm {
  double value;
  double coef;
};

/// @brief Solves Σ coef_k (t - value_k)² = rhs over the terms with value_k < t.
///
/// Sorts the terms by value and adds them while the current solution exceeds
/// the next value. At each step the previous solution t_{k-1} > v_k, so the new
/// quadratic is ≤ rhs at t = v_k and has a real root ≥ v_k: the discriminant is
/// non-negative in exact arithmetic and is clamped at 0 against round-off.
/// The quadratic is solved in s = t - v_0, which keeps precision when the
/// values are large and close together.
///
/// @param terms @p count terms, reordered in place.
/// @param count number of terms (at most the grid dimension).
/// @param rhs 1/F², > 0.
/// @return the solution, or +inf if @p count is 0.
[[gnu::always_inline]] inline double solveUpwind(UpwindTerm* terms, int count, double rhs) {
  if (count == 0) return std::numeric_limits<double>::infinity();
  for (int k = 1; k < count; ++k) {
    const UpwindTerm key = terms[k];
    int j = k - 1;
    while (j >= 0 && terms[j].value > key.value) {
      terms[j + 1] = terms[j];
      --j;
    }
    terms[j + 1] = key;
  }
  const double v0 = terms[0].value;
  double a = terms[0].coef;
  // Whether a term joins is decided on numerators (s = num / a <= d iff
  // num <= a d, a > 0), so the only division on the way is the last one: a
  // cell solved from one axis pays one division and one square root, a cell
  // solved from k axes k square roots and one division.
  if (count == 1) return v0 + std::sqrt(rhs / a);
  {
    const double d1 = terms[1].value - v0;
    if (rhs <= a * d1 * d1) return v0 + std::sqrt(rhs / a);
  }
  double b = 0.0;    // Σ c·d with d = v - v0
  double c = 0.0;    // Σ c·d²
  double num = 0.0;  // a · s
  for (int k = 1; k < count; ++k) {
    const double d = terms[k].value - v0;
    if (k > 1 && num <= a * d) break;
    a += terms[k].coef;
    b += terms[k].coef * d;
    c += terms[k].coef * d * d;
    // a s² - 2 b s + (c - rhs) = 0, larger root.
    const double disc = b * b - a * (c - rhs);
    num = b + std::sqrt(disc > 0.0 ? disc : 0.0);
  }
  // The reciprocal depends on the coefficients only, so it is computed while
  // the square root is: the multiplication that uses it is the one step left
  // after the root (a division there would wait for the root, and a sweep's
  // next cell waits for this one).
  return v0 + num * (1.0 / a);
}

/// @brief What the upwind gather reads around one cell: the one interface
/// every marching and sweeping path (dense and tiled, padded or not) offers,
/// so that the terms, their order and so the bits are the same everywhere.
///
/// - `rhs()`: 1/F² at the cell (> 0);
/// - `invH2(a)`: 1/h_a²;
/// - `known(a, side, steps)`: whether the cell @p steps (1 or 2) cells away
///   on axis @p a at @p side (-1 or +1) is inside the grid and may be used
///   (frozen, for a march; any cell, for a sweep);
/// - `value(a, side, steps)`: that cell's arrival, read only where known.
/// Known is asked before the value, so that a march branches on the state
/// it has already loaded instead of waiting for both values of an axis.
template <class T>
concept UpwindAccess = requires(const T& access, int axis, int side, int steps) {
  { T::dims } -> std::convertible_to<int>;
  { access.rhs() } -> std::convertible_to<double>;
  { access.invH2(axis) } -> std::convertible_to<double>;
  { access.known(axis, side, steps) } -> std::convertible_to<bool>;
  { access.value(axis, side, steps) } -> std::convertible_to<double>;
};

/// @brief The upwind update of one cell: per axis the smaller usable
/// neighbour (the lower side on ties), second order where the next cell on
/// that side is usable and not larger, then solveUpwind. The one gather of
/// upwind terms: a solver that reaches cells its own way supplies an
/// UpwindAccess, never its own loop.
/// @param order 1 or 2.
/// @return the tentative arrival; +inf if no neighbour is usable.
template <UpwindAccess AccessT>
[[gnu::always_inline]] inline double upwindGather(const AccessT& access, int order) {
  constexpr int n = AccessT::dims;
  std::array<UpwindTerm, n> terms;
  int count = 0;
  for (int a = 0; a < n; ++a) {
    double best = std::numeric_limits<double>::infinity();
    int side = 0;
    if (access.known(a, -1, 1)) {
      best = access.value(a, -1, 1);
      side = -1;
    }
    if (access.known(a, +1, 1)) {
      const double v = access.value(a, +1, 1);
      if (v < best) {
        best = v;
        side = +1;
      }
    }
    // Nothing usable on this axis (a known +inf, as in a sweep, is nothing too).
    if (!(best < std::numeric_limits<double>::infinity())) continue;
    double termValue = best;
    double coef = access.invH2(a);
    if (order >= 2 && access.known(a, side, 2)) {
      const double t2 = access.value(a, side, 2);
      if (t2 <= best) {
        termValue = (4.0 * best - t2) / 3.0;
        coef = 2.25 * access.invH2(a);
      }
    }
    terms[count++] = {termValue, coef};
  }
  return solveUpwind(terms.data(), count, access.rhs());
}

/// @brief The Riemannian counterpart of upwindGather (Mirebeau 2019, see
/// metric_stencil.hpp): one term per stencil vector e_k, coefficient ρ_k, value
/// the smaller usable neighbour at x ∓ e_k, then the same solveUpwind. For a
/// diagonal dual metric the terms are the first-order isotropic ones.
/// @param valueAt valueAt(k, side): the arrival at x + side · e_k, +inf where
///        that cell is outside the grid or may not be used.
/// @return the tentative arrival; +inf if no neighbour is usable.
template <int N, class ValueAtT>
[[gnu::always_inline]] inline double metricGather(const StencilDecomposition<N>& d, double rhs,
                                                  const ValueAtT& valueAt) {
  std::array<UpwindTerm, maxStencilTerms<N>> terms;
  int count = 0;
  for (int k = 0; k < d.count; ++k) {
    const double v = std::min(valueAt(k, -1), valueAt(k, +1));
    if (v < std::numeric_limits<double>::infinity()) terms[static_cast<std::size_t>(count++)] = {v, d.rho[static_cast<std::size_t>(k)]};
  }
  return solveUpwind(terms.data(), count, rhs);
}

/// @brief UpwindAccess through a grid layout: cell coordinates for the border
/// tests, layout.step for the neighbours, value(j) and known(j) for the rest.
template <class LayoutT, class ValueFnT, class KnownFnT>
class LayoutUpwindAccess {
 public:
  static constexpr int dims = LayoutT::dims;

  LayoutUpwindAccess(const LayoutT& layout, engine::Index index, const engine::Coord<dims>& cell, double rhs,
                     const std::array<double, dims>& invH2, const ValueFnT& value, const KnownFnT& known)
      : layout_(layout), index_(index), cell_(cell), rhs_(rhs), invH2_(invH2), value_(value), known_(known) {}

  double rhs() const { return rhs_; }
  double invH2(int a) const { return invH2_[a]; }
  // upwindGather asks known(a, side, steps) right before value(a, side,
  // steps): known finds the neighbour (a bounds test, a wrap on a periodic
  // border), value reads it.
  [[gnu::always_inline]] bool known(int a, int side, int steps) const {
    return engine::axisStep(layout_, index_, cell_, a, side, steps, next_) && known_(next_);
  }
  [[gnu::always_inline]] double value(int /*a*/, int /*side*/, int /*steps*/) const {
    return static_cast<double>(value_(next_));
  }

 private:
  mutable engine::Index next_ = 0;  // the neighbour the last known() found
  const LayoutT& layout_;
  engine::Index index_;
  const engine::Coord<dims>& cell_;
  double rhs_;
  const std::array<double, dims>& invH2_;
  const ValueFnT& value_;
  const KnownFnT& known_;
};

/// @brief The upwind update of one cell from its known neighbours, through
/// its grid layout (LayoutUpwindAccess + upwindGather).
///
/// @param layout grid layout (for neighbour indices and borders).
/// @param index, cell the cell to update, given both ways.
/// @param speed F at the cell, > 0.
/// @param invH2 1/h² per axis.
/// @param order 1 or 2 (second order where two known neighbours allow it).
/// @param value value(j): the current arrival at index j.
/// @param known known(j): whether j's value may be used (frozen in FMM).
/// @return the tentative arrival; +inf if no neighbour is known.
template <class LayoutT, class ValueFnT, class KnownFnT>
inline double upwindUpdate(const LayoutT& layout, engine::Index index,
                           const engine::Coord<LayoutT::dims>& cell, double speed,
                           const std::array<double, LayoutT::dims>& invH2, int order,
                           const ValueFnT& value, const KnownFnT& known) {
  const LayoutUpwindAccess<LayoutT, ValueFnT, KnownFnT> access(layout, index, cell, 1.0 / (speed * speed), invH2,
                                                               value, known);
  return upwindGather(access, order);
}

/// 1/h² per axis of @p layout's spacing: the coefficients of the upwind terms.
template <class LayoutT>
std::array<double, LayoutT::dims> inverseSquaredSpacing(const LayoutT& layout) {
  std::array<double, LayoutT::dims> out{};
  for (int a = 0; a < LayoutT::dims; ++a) {
    const double h = layout.geometry().spacing()[a];
    out[a] = 1.0 / (h * h);
  }
  return out;
}

}  // namespace eikon::solvers
