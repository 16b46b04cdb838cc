#pragma once
/// @file
/// @brief The Riemannian scheme of the sweeping solvers in 2-D: Hopf–Lax on
/// the ring of a cell's eight neighbours.
///
/// Tsai, Cheng, Osher, Zhao, "Fast sweeping algorithms for a class of
/// Hamilton–Jacobi equations", SIAM J. Numer. Anal. 41(2), 2003; Kao, Osher,
/// Qian, J. Comput. Phys. 196, 2004. The value at x is the cheapest way to
/// reach the ring y of x's eight neighbours and step to x:
///
///     T(x) = min over y on the ring of  T_I(y) + √((x−y)ᵀ M (x−y)) / F(x),
///
/// T_I linear along each of the ring's eight segments (between a face and a
/// diagonal neighbour). The minimum on a segment has a closed form (one
/// square root, one division); the eight endpoints are the candidates where
/// it is not interior. The scheme is monotone and consistent for every
/// symmetric positive definite M, so Gauss–Seidel sweeps converge to its
/// solution (Barles–Souganidis), but it is not causal once the ring's
/// triangles are obtuse in M: T(x) may lie below a neighbour it uses. Fast
/// marching cannot order it; sweeps can, and since a segment lies in one
/// quadrant of x, information moves along straight characteristics in
/// 2^N sweeps as in the isotropic case (a constant metric at ratio 10 or 100
/// converges in 5 sweeps). The adaptive stencils of fmm and fim (Selling's,
/// metric_scheme.hpp) depend on cells in several quadrants at once and need
/// O(n) sweeps instead (benchmarks/results/NOTES.md, "Riemannian solvers").
///
/// Accuracy: first order; the error grows with the anisotropy (the
/// interpolation across a segment sees the metric's fast direction). On
/// 1024², one source, the largest error is 0.42 % of the largest distance at
/// ratio 10 and 0.92 % at ratio 100 (30°); Selling's stencils are more
/// accurate (0.096 % at ratio 10). Isotropic metrics give the eight-neighbour
/// scheme, not the four-neighbour one of the isotropic solvers.
///
/// Unlocking (lsm): when T at a cell i drops to v, a neighbour j whose
/// segment through i could now give less than T(j) needs an update. With the
/// segment's other end k and j at its fixed point (T(j) ≤ T(k) + ‖k−j‖), a
/// segment value below T(j) needs v < T(j) + c, c = −⟨a, b⟩_M / ‖b‖_M with a = i − j,
/// b = k − j (the derivative of the distance along the segment, convexity);
/// c ≤ 0 where the angle at j is not obtuse in M, and then the rule is the
/// isotropic one (v < T(j)). unlockBound(r) is the largest c over the grid
/// for neighbours at ring offset r, divided by the speed.
///
/// A diagonal step passes between two cells: an obstacle of one cell's
/// thickness along a diagonal can be crossed there, as by any eight-neighbour
/// scheme.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/sym_matrix.hpp"
#include "eikon/solvers/metric_ids.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace eikon::solvers {

/// @brief The ring scheme over a 2-D grid of type @p GridT.
template <class GridT>
class RingScheme {
 public:
  static constexpr int n = GridT::dims;
  static_assert(n == 2, "the ring scheme is two-dimensional");
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<n>>;

  /// The ring's offsets, counter-clockwise from axis 0: face and diagonal
  /// neighbours alternate; segment k joins offsets k and k+1 (mod 8).
  static constexpr std::array<std::array<int, 2>, 8> ring{
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

  /// One distinct metric at unit speed in index coordinates (M' = H M H,
  /// H = diag(spacing)): what the update needs of it.
  struct Constants {
    double m00, m01, m11;
    double det;                  // of M'
    double inv00, inv11;         // 1/m00, 1/m11
    std::array<double, 4> norm;  // ‖ring[k]‖ (= ‖ring[k + 4]‖)
    double lowest;               // √λmin(M'): every ring point y has |y|₂ ≥ 1, so ‖y‖ ≥ this
  };

  /// @brief Numbers the metrics of the passable cells and tabulates their
  /// constants; the unlock bounds for speeds in [@p minSpeed, @p maxSpeed].
  /// A grid of ids (4 B a cell) only if the metric is not constant.
  /// @throw eikon::InvalidArgument naming the first cell whose metric is not supported (MetricIds).
  void build(const GridT& speed, const MetricGrid& metric, double minSpeed, double maxSpeed) {
    table_.clear();
    std::array<double, 8> largest;
    largest.fill(-std::numeric_limits<double>::infinity());
    const auto spacing = speed.geometry().spacing();
    ids_ = ids_storage_.number(
        speed, metric,
        [&](const engine::SymMatrix<n>& m) {
          table_.push_back(constantsOf(m, spacing));
          for (int r = 0; r < 8; ++r) {
            auto& l = largest[static_cast<std::size_t>(r)];
            l = std::max(l, unlockConstant(table_.back(), r));
          }
          return static_cast<std::uint32_t>(table_.size() - 1);
        },
        false);
    for (int r = 0; r < 8; ++r) {
      const double c = largest[static_cast<std::size_t>(r)];
      // c / F is largest at the slowest speed where c > 0, at the fastest where c ≤ 0.
      unlockBound_[static_cast<std::size_t>(r)] = c > 0.0 ? c / minSpeed : c / maxSpeed;
    }
  }

  /// The constants of cell @p i's metric (a constant metric has no id grid).
  const Constants& at(engine::Index i) const { return ids_ == nullptr ? table_[0] : table_[ids_->get(i)]; }
  std::size_t distinctMetrics() const { return table_.size(); }
  std::size_t bytes() const { return ids_storage_.bytes() + table_.capacity() * sizeof(Constants); }

  /// The most a cell j's value may exceed v, a new value of its neighbour at
  /// ring offset ring[(r + 4) % 8] from j (so j = i + ring[r]), for j to need
  /// an update (see the file comment).
  double unlockBound(int r) const { return unlockBound_[static_cast<std::size_t>(r)]; }

  /// @brief The scheme's value at a cell with constants @p c and speed @p f,
  /// from its ring's values @p t (+inf where a neighbour is unusable), if
  /// below @p current; else @p current.
  /// @param changed bit k: ring neighbour k changed since @p current was
  ///        computed from the ring. Only its endpoint and the two segments
  ///        through it are tried: the others gave at least @p current then
  ///        and give the same now, so the result is the full update's (0xFF).
  static double update(const Constants& c, double f, const std::array<double, 8>& t, double current,
                       unsigned changed = 0xFF) {
    const double w = 1.0 / f;
    double best = current;
    forEachK([&]<int K>() {
      if ((changed >> K) & 1u) best = std::min(best, t[K] + w * c.norm[K & 3]);
    });
    // Segment k joins neighbours k and k + 1.
    const unsigned segments = (changed | (changed >> 1) | (changed << 7)) & 0xFFu;
    const double bound = w * c.lowest;
    // Unrolled: each segment's direction (an axis) and the coefficients of its B are constants.
    forEachK([&]<int K>() {
      if (((segments >> K) & 1u) == 0) return;
      const double u1 = t[K];
      const double u2 = t[(K + 1) & 7];
      if (!(std::min(u1, u2) + bound < best)) return;  // also an unusable end
      // q(s) = A s² + 2 B s + C along the segment a + s e (e = ring[k+1] − ring[k],
      // an axis step); at the optimum √q = √(det / (A − d²)) with d the value
      // difference at unit speed, and s = −(B + d √q) / A.
      constexpr bool alongAxis1 = segmentAxis[K] == 1;
      const double a = alongAxis1 ? c.m11 : c.m00;
      const double d = (u2 - u1) * f;
      const double den = a - d * d;
      if (!(den > 0.0)) return;  // the value difference outruns the segment: an end is best
      const double root = std::sqrt(c.det / den);
      const double s = -(segmentB<K>(c) + d * root) * (alongAxis1 ? c.inv11 : c.inv00);
      if (s > 0.0 && s < 1.0) best = std::min(best, u1 + s * (u2 - u1) + w * root);
    });
    return best;
  }

 private:
  // The axis of segment k's direction ring[k+1] − ring[k].
  static constexpr std::array<int, 8> segmentAxis = [] {
    std::array<int, 8> out{};
    for (int k = 0; k < 8; ++k) out[static_cast<std::size_t>(k)] = ring[static_cast<std::size_t>((k + 1) & 7)][0] == ring[static_cast<std::size_t>(k)][0] ? 1 : 0;
    return out;
  }();

  // fn.template operator()<K>() for K = 0..7.
  template <class FnT>
  [[gnu::always_inline]] static void forEachK(FnT&& fn) {
    [&]<int... K>(std::integer_sequence<int, K...>) { (fn.template operator()<K>(), ...); }(std::make_integer_sequence<int, 8>{});
  }

  // B = ⟨a, e⟩_M' for segment K: a = ring[K], e = ring[K+1] − ring[K]; its
  // coefficients of m00, m01, m11 are constants.
  template <int K>
  static double segmentB(const Constants& c) {
    constexpr auto a = ring[K];
    constexpr auto b = ring[(K + 1) & 7];
    constexpr int e0 = b[0] - a[0], e1 = b[1] - a[1];
    constexpr double c00 = a[0] * e0, c01 = a[0] * e1 + a[1] * e0, c11 = a[1] * e1;
    return c00 * c.m00 + c01 * c.m01 + c11 * c.m11;
  }

  static double bilinear(const Constants& c, double x0, double x1, double y0, double y1) {
    return c.m00 * x0 * y0 + c.m01 * (x0 * y1 + x1 * y0) + c.m11 * x1 * y1;
  }

  static Constants constantsOf(const engine::SymMatrix<n>& m, const std::array<double, n>& h) {
    Constants c{};
    c.m00 = m(0, 0) * h[0] * h[0];
    c.m01 = m(0, 1) * h[0] * h[1];
    c.m11 = m(1, 1) * h[1] * h[1];
    c.det = c.m00 * c.m11 - c.m01 * c.m01;
    c.inv00 = 1.0 / c.m00;
    c.inv11 = 1.0 / c.m11;
    for (int k = 0; k < 4; ++k) {
      const auto& r = ring[static_cast<std::size_t>(k)];
      c.norm[static_cast<std::size_t>(k)] = std::sqrt(bilinear(c, r[0], r[1], r[0], r[1]));
    }
    const double half = 0.5 * (c.m00 + c.m11);
    const double spread = std::hypot(0.5 * (c.m00 - c.m11), c.m01);
    // λmin = det / λmax, without the cancellation of half − spread.
    c.lowest = std::sqrt(c.det / (half + spread));
    return c;
  }

  // c for a neighbour i at ring offset a = ring[(r + 4) % 8] from j: the
  // largest −⟨a, b⟩ / ‖b‖ over the ring points b next to a.
  static double unlockConstant(const Constants& c, int r) {
    const int k = (r + 4) & 7;
    const auto& a = ring[static_cast<std::size_t>(k)];
    double out = -std::numeric_limits<double>::infinity();
    for (const int other : {(k + 7) & 7, (k + 1) & 7}) {
      const auto& b = ring[static_cast<std::size_t>(other)];
      out = std::max(out, -bilinear(c, a[0], a[1], b[0], b[1]) / c.norm[static_cast<std::size_t>(other & 3)]);
    }
    return out;
  }

  std::vector<Constants> table_;
  MetricIds<GridT> ids_storage_;
  const typename MetricIds<GridT>::IdGrid* ids_ = nullptr;
  std::array<double, 8> unlockBound_{};
};

}  // namespace eikon::solvers
