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
/// square root); the eight endpoints are the candidates where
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
/// isotropic one (v < T(j)). The tangent at i's end bounds the segment from
/// below too: it gives less than T(j) only if v + ‖a‖ < T(j) or
/// T(k) + ⟨a, b⟩ / ‖a‖ < T(j). Unlock holds both bounds for each direction,
/// taken over every cell's metric and speed. An update that a neighbour's
/// change could not lower is still made where both bounds pass: exact tests
/// (the segment's own minimum) cost more than the visits they save.
///
/// Complexity: building is one pass over the cells and one table entry per
/// distinct metric (MetricIds; a grid of 4-byte ids only if the metric is
/// not constant); an update is O(1): eight ends and at most eight segments.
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

/// What lsm tests before it unlocks cell j = i + ring[r] after i's value
/// dropped to v (see ring_scheme.hpp's file comment); each bound holds for
/// every cell of the grid.
struct RingUnlock {
  double exceed = 0.0;              ///< j needs v < T(j) + exceed
  double alone = 0.0;               ///< and v + alone < T(j) (i's own end of the segments) or
  std::array<double, 2> via{};      ///< T(b) + via[side] < T(j), b a segment's other end (viaNeighbour)
};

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
    double sqrtDet;              // √det M'
    double inv00, inv11;         // 1/m00, 1/m11
    std::array<double, 4> norm;  // ‖ring[k]‖ (= ‖ring[k + 4]‖)
    std::array<double, 4> invNorm;  // 1 / norm
  };

  /// @brief Numbers the metrics of the passable cells and tabulates their
  /// constants; the unlock bounds for speeds in [@p minSpeed, @p maxSpeed].
  /// A grid of ids (4 B a cell) only if the metric is not constant.
  /// @throw eikon::InvalidArgument naming the first cell whose metric is not supported (MetricIds).
  void build(const GridT& speed, const MetricGrid& metric, double minSpeed, double maxSpeed) {
    table_.clear();
    constexpr double inf = std::numeric_limits<double>::infinity();
    // Per direction r: the largest c, the smallest ‖a‖ and ⟨a, b⟩ / ‖a‖ (b either ring neighbour of a).
    std::array<double, 8> largest, alone;
    std::array<std::array<double, 2>, 8> via;
    largest.fill(-inf);
    alone.fill(inf);
    for (auto& v : via) v.fill(inf);
    const auto spacing = speed.geometry().spacing();
    ids_ = ids_storage_.number(
        speed, metric,
        [&](const engine::SymMatrix<n>& m) {
          table_.push_back(constantsOf(m, spacing));
          const Constants& c = table_.back();
          for (int r = 0; r < 8; ++r) {
            const auto ur = static_cast<std::size_t>(r);
            largest[ur] = std::max(largest[ur], unlockConstant(c, r));
            const int k = (r + 4) & 7;
            const auto& a = ring[static_cast<std::size_t>(k)];
            alone[ur] = std::min(alone[ur], c.norm[static_cast<std::size_t>(k & 3)]);
            for (int side = 0; side < 2; ++side) {
              const auto& b = ring[static_cast<std::size_t>((k + (side == 0 ? 7 : 1)) & 7)];
              const double tangent = bilinear(c, a[0], a[1], b[0], b[1]) / c.norm[static_cast<std::size_t>(k & 3)];
              via[ur][static_cast<std::size_t>(side)] = std::min(via[ur][static_cast<std::size_t>(side)], tangent);
            }
          }
          return static_cast<std::uint32_t>(table_.size() - 1);
        },
        false);
    // x / F over speeds in [minSpeed, maxSpeed]: largest and smallest.
    const auto most = [&](double x) { return x > 0.0 ? x / minSpeed : x / maxSpeed; };
    const auto least = [&](double x) { return x > 0.0 ? x / maxSpeed : x / minSpeed; };
    for (int r = 0; r < 8; ++r) {
      const auto ur = static_cast<std::size_t>(r);
      unlock_[ur] = {most(largest[ur]), least(alone[ur]), {least(via[ur][0]), least(via[ur][1])}};
    }
  }

  using Unlock = RingUnlock;
  const Unlock& unlock(int r) const { return unlock_[static_cast<std::size_t>(r)]; }

  /// The other end b of j's two segments through i (j = i + ring[r]), as a
  /// ring index of i: ring[r] + ring[(r + 4 ± 1) % 8] (side 0: −1, side 1: +1).
  static constexpr int viaNeighbour(int r, int side) { return viaTable[static_cast<std::size_t>(r)][static_cast<std::size_t>(side)]; }

  /// The constants of cell @p i's metric (a constant metric has no id grid).
  const Constants& at(engine::Index i) const { return ids_ == nullptr ? table_[0] : table_[ids_->get(i)]; }
  std::size_t distinctMetrics() const { return table_.size(); }
  std::size_t bytes() const { return ids_storage_.bytes() + table_.capacity() * sizeof(Constants); }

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
    // Every end: an unchanged one gives at least current, so trying it changes
    // nothing, and the loop has no branch to mispredict.
    forEachK([&]<int K>() { best = std::min(best, t[K] + w * c.norm[K & 3]); });
    // Segment k joins neighbours k and k + 1.
    const unsigned segments = (changed | (changed >> 1) | (changed << 7)) & 0xFFu;
    // Unrolled: each segment's direction (an axis) and the coefficients of its B are constants.
    forEachK([&]<int K>() {
      if (((segments >> K) & 1u) == 0) return;
      // q(s) = A s² + 2 B s + C along the segment a + s e (e = ring[k+1] − ring[k],
      // an axis step; AC − B² = det, as |a × e| = 1), and F T(s) = F T_I(s) + √q(s)
      // is convex. Its minimum is interior where it falls at s = 0 and rises at
      // s = 1: with d = F (u2 − u1), d + B / ‖a‖ < 0 < d + (A + B) / ‖a + e‖
      // (an infinite or NaN d fails). There √q = √(det / D), D = A − d², and
      // s = −(B + d √q) / A, so the value is u1 + (√det √D − B d) / (A F): one
      // square root, no division, and only for the segments that have one.
      constexpr bool alongAxis1 = segmentAxis[K] == 1;
      const double u1 = t[K];
      const double d = (t[(K + 1) & 7] - u1) * f;
      const double a = alongAxis1 ? c.m11 : c.m00;
      const double b = segmentB<K>(c);
      if (!(d < -b * c.invNorm[K & 3] && d > -(a + b) * c.invNorm[(K + 1) & 3])) return;
      const double root = std::sqrt(std::max(a - d * d, 0.0));  // D > 0 but for rounding
      const double v = u1 + (c.sqrtDet * root - b * d) * (w * (alongAxis1 ? c.inv11 : c.inv00));
      best = std::min(best, v);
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
    c.sqrtDet = std::sqrt(c.m00 * c.m11 - c.m01 * c.m01);
    c.inv00 = 1.0 / c.m00;
    c.inv11 = 1.0 / c.m11;
    for (int k = 0; k < 4; ++k) {
      const auto& r = ring[static_cast<std::size_t>(k)];
      c.norm[static_cast<std::size_t>(k)] = std::sqrt(bilinear(c, r[0], r[1], r[0], r[1]));
      c.invNorm[static_cast<std::size_t>(k)] = 1.0 / c.norm[static_cast<std::size_t>(k)];
    }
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
  std::array<Unlock, 8> unlock_{};

  static constexpr std::array<std::array<int, 2>, 8> viaTable = [] {
    std::array<std::array<int, 2>, 8> out{};
    for (int r = 0; r < 8; ++r) {
      for (int side = 0; side < 2; ++side) {
        const auto& b = ring[static_cast<std::size_t>((r + 4 + (side == 0 ? 7 : 1)) & 7)];
        const int x = ring[static_cast<std::size_t>(r)][0] + b[0], y = ring[static_cast<std::size_t>(r)][1] + b[1];
        for (int m = 0; m < 8; ++m) {
          if (ring[static_cast<std::size_t>(m)][0] == x && ring[static_cast<std::size_t>(m)][1] == y) {
            out[static_cast<std::size_t>(r)][static_cast<std::size_t>(side)] = m;
          }
        }
      }
    }
    return out;
  }();
};

}  // namespace eikon::solvers
