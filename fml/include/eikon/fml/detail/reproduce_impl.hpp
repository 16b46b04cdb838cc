#pragma once
// Implementation of reproduce.hpp: templates over the grid kind.

#include "eikon/error.hpp"
#include "eikon/fml/rasterise.hpp"

#include "eikon/solvers/metric_stencil.hpp"

#include "eikon/fml/detail/sym_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace eikon::fml {


namespace detail {

inline constexpr double inf = std::numeric_limits<double>::infinity();
// Sufficient decrease: a gradient step of length L must lower T by armijo·L·|∇T|.
inline constexpr double armijo = 0.1;

template <class GridT>
class Descent {
 public:
  static constexpr int N = GridT::dims;
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<N>>;
  Descent(const GridT& arrival, const GridT& speed, const MetricGrid* metric = nullptr)
      : t_(arrival), f_(speed), metric_(metric), g_(arrival.geometry()), layout_(arrival.layout()) {}

  struct Sample {
    double value = inf;
    bool valueOk = false;  // every corner with positive weight is reached
    bool gradOk = false;   // every corner is reached
    engine::WorldPoint<N> grad = engine::WorldPoint<N>::Zero();
    engine::Coord<N> lowest{};  // the reached corner cell with the smallest T
    double lowestValue = inf;
  };

  // Multilinear interpolation over the 2^N cell centres around p.
  Sample sample(const engine::WorldPoint<N>& p) const {
    Sample s;
    const engine::WorldPoint<N> u = g_.continuousCellOf(p);
    engine::Coord<N> base;
    std::array<double, N> frac;
    for (int a = 0; a < N; ++a) {
      const double n = static_cast<double>(g_.extent(a));
      if (g_.periodic(a)) {
        // Around the torus: the corners are base and base + 1, wrapped.
        double ua = std::fmod(u[a], n);
        if (ua < 0) ua += n;
        base[a] = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor(ua)), g_.extent(a) - 1);
        frac[a] = std::clamp(ua - static_cast<double>(base[a]), 0.0, 1.0);
        continue;
      }
      const double ua = std::clamp(u[a], 0.0, n - 1.0);
      base[a] = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor(ua)), g_.extent(a) - 2);
      frac[a] = ua - static_cast<double>(base[a]);
    }
    double value = 0.0;
    std::array<double, N> dvalue{};
    s.valueOk = true;
    s.gradOk = true;
    for (int corner = 0; corner < (1 << N); ++corner) {
      engine::Coord<N> c = base;
      double w = 1.0;
      std::array<double, N> dw;
      dw.fill(1.0);
      for (int a = 0; a < N; ++a) {
        const bool up = (corner >> a) & 1;
        c[a] += up ? 1 : 0;
        if (c[a] == g_.extent(a)) c[a] = 0;  // only on a periodic axis
        const double wa = up ? frac[a] : 1.0 - frac[a];
        w *= wa;
        for (int b = 0; b < N; ++b) dw[b] *= (b == a) ? (up ? 1.0 : -1.0) : wa;
      }
      const double tc = t_.get(layout_.indexOf(c));
      if (!(tc < inf)) {
        s.gradOk = false;
        if (w > 0) s.valueOk = false;
        continue;
      }
      if (tc < s.lowestValue) {
        s.lowestValue = tc;
        s.lowest = c;
      }
      value += w * tc;
      for (int a = 0; a < N; ++a) dvalue[a] += dw[a] * tc;
    }
    if (s.valueOk) s.value = value;
    if (s.gradOk) {
      for (int a = 0; a < N; ++a) s.grad[a] = dvalue[a] / g_.spacing()[a];
    }
    return s;
  }

  bool free(const engine::Coord<N>& c) const { return f_.get(layout_.indexOf(c)) > 0; }

  // True when the straight segment crosses no obstacle cell.
  bool clear(const engine::WorldPoint<N>& a, const engine::WorldPoint<N>& b) const {
    bool ok = true;
    forEachCellOnSegment<N>(g_, a, b, [&](const engine::Coord<N>& c) { ok = ok && free(c); });
    return ok;
  }

  // The reached, free cell of c's 3^N stencil with the smallest T below
  // `below`, reachable from c in a straight line; false if there is none.
  // With a metric the cells c ± e_k of c's own scheme stencil (Mirebeau's
  // decomposition, metric_stencil.hpp) are candidates too: the Riemannian
  // scheme's value at c exceeds one of theirs or a face neighbour's (it is
  // causal), so an upwind solution has a lower cell among them.
  bool lowerNeighbour(const engine::Coord<N>& c, double below, bool withCentre, engine::Coord<N>& best) const {
    double bestValue = below;
    int count = 1;
    for (int a = 0; a < N; ++a) count *= 3;
    bool found = false;
    auto consider = [&](engine::Coord<N> nb) {
      if (!g_.wrap(nb)) return;
      const double tn = t_.get(layout_.indexOf(nb));
      if (!(tn < bestValue) || !free(nb)) return;
      if (!clear(g_.worldOf(c), g_.worldOf(nb))) return;
      bestValue = tn;
      best = nb;
      found = true;
    };
    if (metric_) {
      const auto stencil = solvers::decomposeDual<N>(
          solvers::indexDual<N>(metric_->get(layout_.indexOf(c)), g_.spacing()));
      for (int k = 0; k < stencil.count; ++k) {
        for (int sign : {-1, 1}) {
          engine::Coord<N> nb = c;
          for (int a = 0; a < N; ++a) nb[a] += sign * stencil.offset[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
          consider(nb);
        }
      }
    }
    for (int code = 0; code < count; ++code) {
      engine::Coord<N> nb = c;
      int rest = code;
      bool centre = true;
      for (int a = 0; a < N; ++a) {
        const int d = rest % 3 - 1;
        rest /= 3;
        nb[a] += d;
        centre = centre && d == 0;
      }
      if (centre && !withCentre) continue;
      consider(nb);
    }
    return found;
  }

  // Keeps p within the box of cell centres, where the interpolant is
  // defined (everywhere along a periodic axis).
  void clampToCentres(engine::WorldPoint<N>& p) const {
    for (int a = 0; a < N; ++a) {
      if (g_.periodic(a)) continue;
      const double hi = g_.origin()[a] + static_cast<double>(g_.extent(a) - 1) * g_.spacing()[a];
      p[a] = std::clamp(p[a], g_.origin()[a], hi);
    }
  }

  const GridT& t_;
  const GridT& f_;
  const MetricGrid* metric_;
  const engine::GridGeometry<N>& g_;
  const typename GridT::LayoutType& layout_;
};

// −∇T, or −M⁻¹∇T with M the metric of the cell nearest p, as a unit vector (0 if ∇T is 0).
template <int N, class MetricT>
engine::WorldPoint<N> descentDirection(const engine::WorldPoint<N>& grad, const MetricT* metric,
                                       const engine::GridGeometry<N>& g, const engine::WorldPoint<N>& p) {
  engine::WorldPoint<N> d = -grad;
  if (metric) {
    engine::Coord<N> c = g.nearestCellOf(p);
    for (int a = 0; a < N; ++a) c[a] = std::clamp<std::int64_t>(c[a], 0, g.extent(a) - 1);
    d = toEigen<N>(metric->get(metric->layout().indexOf(c))).ldlt().solve(-grad);
  }
  const double n = d.norm();
  return n > 0 && std::isfinite(n) ? engine::WorldPoint<N>(d / n) : engine::WorldPoint<N>::Zero();
}

// The largest condition number λmax/λmin of the metric's cells (1 without one).
template <class MetricT>
double largestCondition(const MetricT* metric) {
  if (!metric) return 1.0;
  constexpr int N = MetricT::dims;
  double worst = 1.0;
  metric->layout().forEachIndex([&](engine::Index i) {
    const auto ev = eigenvalues<N>(metric->get(i));
    if (ev[0] > 0) worst = std::max(worst, ev[N - 1] / ev[0]);
  });
  return std::min(worst, 1e12);
}

}  // namespace detail

template <engine::FieldGrid GridT>
Reproduction<GridT::dims> descend(const GridT& arrival, const GridT& speed, const engine::WorldPoint<GridT::dims>& goal,
                                  const engine::WorldPoint<GridT::dims>& start, const DescentOptions& options,
                                  const DescentMetric<GridT>* metric) {
  constexpr int N = GridT::dims;
  using detail::armijo;
  using detail::inf;
  const engine::GridGeometry<N>& g = arrival.geometry();
  if (!(g == speed.geometry())) throw InvalidArgument("arrival and speed grids have different geometries");
  if (metric && !(g == metric->geometry())) throw InvalidArgument("arrival and metric grids have different geometries");
  for (int a = 0; a < N; ++a) {
    if (g.extent(a) < 2) throw InvalidArgument("descent needs at least 2 cells on every axis");
  }
  if (!goal.allFinite()) throw InvalidArgument("goal has a non-finite coordinate");
  if (!start.allFinite()) throw InvalidArgument("start has a non-finite coordinate");
  if (!(options.stepFraction > 0 && options.stepFraction <= 0.5)) {
    throw InvalidArgument("descent step must lie in (0, 0.5] cells, got " + std::to_string(options.stepFraction));
  }
  if (!(std::isfinite(options.goalTolerance) && options.goalTolerance >= 0)) {
    throw InvalidArgument("goal tolerance must be finite and non-negative");
  }
  if (options.maxSteps < 0) throw InvalidArgument("maximum step count must not be negative");
  if (!(options.metricCondition >= 0 && std::isfinite(options.metricCondition))) {
    throw InvalidArgument("a metric's condition number must be finite and non-negative");
  }

  detail::Descent<GridT> d(arrival, speed, metric);
  const auto& layout = arrival.layout();
  double hMin = g.spacing()[0], hMax = g.spacing()[0];
  for (int a = 1; a < N; ++a) {
    hMin = std::min(hMin, g.spacing()[a]);
    hMax = std::max(hMax, g.spacing()[a]);
  }
  const double tolerance = options.goalTolerance > 0 ? options.goalTolerance : hMax;
  const engine::Coord<N> goalCell = g.nearestCellOf(goal);

  Reproduction<N> r;
  r.path.push_back(start);
  const engine::Coord<N> startCell = g.nearestCellOf(start);
  if (!g.contains(startCell)) {
    r.status = ReproductionStatus::OutsideWorkspace;
    return r;
  }
  if (!d.free(startCell)) {
    r.status = ReproductionStatus::InObstacle;
    return r;
  }
  typename detail::Descent<GridT>::Sample s = d.sample(start);
  if (!(s.lowestValue < inf)) {
    r.status = ReproductionStatus::Unreachable;
    return r;
  }
  double potential = s.valueOk ? s.value : s.lowestValue;

  std::int64_t maxSteps = options.maxSteps;
  if (maxSteps == 0) {
    double fMax = options.maxSpeed;
    if (!(fMax > 0)) {
      speed.layout().forEachIndex([&](engine::Index i) { fMax = std::max(fMax, static_cast<double>(speed.get(i))); });
    }
    std::int64_t perimeter = 0;
    for (int a = 0; a < N; ++a) perimeter += g.extent(a);
    // Gradient steps lower T by at least armijo·step·|∇T| ≥ armijo·step/F_max.
    // Accepted steps are at least an eighth of the largest; the bound is generous.
    // With a metric the rate along −M⁻¹∇T is at least |∇T| · 2√κ/(1 + κ) (Kantorovich's
    // inequality for the angle between g and M⁻¹g; κ: M's condition number).
    const double kappa = metric ? (options.metricCondition > 0 ? options.metricCondition : detail::largestCondition(metric))
                                : 1.0;
    const double slowdown = (1.0 + kappa) / (2.0 * std::sqrt(kappa));
    const double gradientSteps = potential * fMax * slowdown / (armijo * options.stepFraction * hMin / 8.0);
    maxSteps = static_cast<std::int64_t>(std::min(1e12, std::ceil(gradientSteps))) + 10 * perimeter + 100;
  }

  const double step = options.stepFraction * hMin;
  engine::WorldPoint<N> p = start;
  // The image of world point q nearest p: on a periodic workspace the path
  // stays continuous (unwrapped), each point the nearest image of the next.
  // Only periodic coordinates move: p + (q - p) is not q in floating point,
  // and elsewhere a path ends exactly at the goal.
  auto near = [&](engine::WorldPoint<N> q) -> engine::WorldPoint<N> {
    for (int a = 0; a < N; ++a) {
      if (g.periodic(a)) q[a] = p[a] + std::remainder(q[a] - p[a], g.period(a));
    }
    return q;
  };
  auto finish = [&](bool reached) {
    r.status = reached ? ReproductionStatus::Reached : ReproductionStatus::StepLimit;
    if (reached) {
      r.finalDistance = g.worldDelta(p, goal).norm();
      if (r.finalDistance > 0) r.path.push_back(near(goal));
    }
    for (std::size_t k = 1; k < r.path.size(); ++k) r.length += (r.path[k] - r.path[k - 1]).norm();
    return r;
  };

  for (; r.steps < maxSteps; ++r.steps) {
    if (g.worldDelta(p, goal).norm() <= tolerance || g.nearestCellOf(p) == goalCell) return finish(true);
    bool moved = false;
    if (s.gradOk) {
      // The unit direction u and T's rate of decrease along it, −∇T·u > 0.
      // Isotropic: −∇T/|∇T| here, without the metric's solve (the hot path of every reproduction).
      const double gn = s.grad.norm();
      const engine::WorldPoint<N> u = metric ? detail::descentDirection<N>(s.grad, metric, g, p)
                                             : (gn > 0 && std::isfinite(gn) ? engine::WorldPoint<N>(-s.grad / gn)
                                                                           : engine::WorldPoint<N>::Zero());
      const double rate = -s.grad.dot(u);
      if (rate > 0 && std::isfinite(rate)) {
        for (double len = step; len >= step * 0.25 && !moved; len *= 0.5) {
          engine::WorldPoint<N> q = p + len * u;
          d.clampToCentres(q);
          const double moveLen = (q - p).norm();
          if (moveLen < 0.5 * len) break;  // pushed against the border: let the fallback decide
          const typename detail::Descent<GridT>::Sample sq = d.sample(q);
          if (sq.valueOk && sq.value <= potential - armijo * moveLen * rate) {
            p = q;
            s = sq;
            potential = sq.value;
            moved = true;
          }
        }
      }
    }
    if (!moved) {
      // Prefer a short move: the lowest cell near p below the potential.
      // Otherwise the lowest reached corner, whose T is at most the
      // interpolated value, has a lower neighbour (T is an upwind solution).
      engine::Coord<N> nb{};
      const engine::Coord<N> nearest = g.nearestCellOf(p);
      if (d.lowerNeighbour(nearest, potential, true, nb) && d.clear(p, g.worldOf(nb))) {
        p = near(g.worldOf(nb));
      } else {
        const engine::Coord<N> c = s.lowest;
        if (c == goalCell) {
          p = near(g.worldOf(c));
          r.path.push_back(p);
          return finish(true);
        }
        if (!d.lowerNeighbour(c, arrival.get(layout.indexOf(c)), false, nb)) return finish(false);
        p = near(g.worldOf(c));
        r.path.push_back(p);
        p = near(g.worldOf(nb));
      }
      s = d.sample(p);
      potential = arrival.get(layout.indexOf(nb));
      ++r.fallbacks;
    }
    r.path.push_back(p);
  }
  return finish(false);
}


}  // namespace eikon::fml
