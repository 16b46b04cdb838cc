#include "eikon/fml/direction_field.hpp"

#include "eikon/engine/covering_box.hpp"
#include "eikon/engine/metric_fields.hpp"
#include "eikon/engine/tiled_grid.hpp"
#include "eikon/error.hpp"
#include "eikon/fml/detail/sym_eigen.hpp"
#include "eikon/fml/rasterise.hpp"
#include "eikon/solvers/extension.hpp"
#include "eikon/solvers/metric_stencil.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace eikon::fml {

namespace {

// Sum of unit tangents (one grid per axis) and their count, per cell the segments cross.
template <class GridT>
struct TangentSums {
  static constexpr int N = GridT::dims;
  explicit TangentSums(const typename GridT::LayoutType& layout) : count(layout, 0.0) {
    for (int a = 0; a < N; ++a) sum[static_cast<std::size_t>(a)] = std::make_unique<GridT>(layout, 0.0);
  }
  std::array<std::unique_ptr<GridT>, N> sum;
  GridT count;
};

// The unit tangents of the segments summed over the box's cells they cross (every such cell lies in the box).
template <class GridT>
TangentSums<GridT> tangentSums(const Experience<GridT::dims>& experience, const engine::GridGeometry<GridT::dims>& g,
                               const engine::BoxFrame<GridT::dims>& frame, const typename GridT::LayoutType& box) {
  constexpr int N = GridT::dims;
  TangentSums<GridT> t(box);
  for (const Demonstration<N>& demo : experience.demonstrations()) {
    for (std::size_t k = 1; k < demo.points.size(); ++k) {
      const engine::WorldPoint<N> d = g.worldDelta(demo.points[k - 1], demo.points[k]);
      const double length = d.norm();
      if (!(length > 0)) continue;
      const engine::WorldPoint<N> u = d / length;
      forEachCellOnSegment<N>(g, demo.points[k - 1], demo.points[k], [&](const engine::Coord<N>& c) {
        const engine::Index i = box.indexOf(frame.inBox(c));
        for (int a = 0; a < N; ++a) {
          GridT& s = *t.sum[static_cast<std::size_t>(a)];
          s.set(i, s.get(i) + u[a]);
        }
        t.count.set(i, t.count.get(i) + 1.0);
      });
    }
  }
  return t;
}

// The box that holds the tube (F_demo > sat) and every cell a demonstration crosses.
template <class GridT>
std::optional<engine::BoxFrame<GridT::dims>> tubeFrame(const Experience<GridT::dims>& experience,
                                                       const GridT& demoVelocity, double sat) {
  constexpr int N = GridT::dims;
  const auto& layout = demoVelocity.layout();
  const auto& g = layout.geometry();
  engine::CoveringBox<N> cover(g);
  layout.forEachIndex([&](engine::Index i) {
    if (demoVelocity.get(i) > sat) cover.add(layout.cellOf(i));
  });
  forEachDemonstrationCell<N>(g, experience, [&](const engine::Coord<N>& c) { cover.add(c); });
  if (cover.empty()) return std::nullopt;
  engine::Coord<N> lo, hi, none{};
  cover.grown(none, lo, hi);
  return engine::BoxFrame<N>(g, lo, hi);
}

// The anisotropy a mean resultant length earns: R at agreementFull and above, 1 at agreementNone and below.
double ratioFor(double agreement, double ratio) {
  const double w = std::clamp((agreement - agreementNone) / (agreementFull - agreementNone), 0.0, 1.0);
  return 1.0 + (ratio - 1.0) * w;
}

}  // namespace

MetricKind parseMetricKind(std::string_view name, std::string_view what) {
  if (name == "isotropic") return MetricKind::Isotropic;
  if (name == "anisotropic") return MetricKind::Anisotropic;
  throw InvalidArgument(std::string(what) + " must be 'isotropic' or 'anisotropic', got '" + std::string(name) + "'");
}

template <class GridT>
typename GridT::template Rebind<engine::SymMatrix<GridT::dims>> demonstrationMetric(
    const Experience<GridT::dims>& experience, const GridT& demoVelocity, double sat, const DirectionOptions& options) {
  constexpr int N = GridT::dims;
  using MetricGrid = typename GridT::template Rebind<engine::SymMatrix<N>>;
  engine::checkAnisotropyRatio(options.anisotropy, "anisotropy");
  const auto& layout = demoVelocity.layout();
  const auto& g = layout.geometry();
  MetricGrid metric(layout, engine::SymMatrix<N>::scaledIdentity(1.0));
  // Everything below runs on the box of the tube and the demonstrations'
  // cells, not the whole grid: outside the tube M = I and the wave has speed 0.
  const auto frame = tubeFrame(experience, demoVelocity, sat);
  if (!frame) return metric;
  GridT speed(frame->geometry(), 0.0);
  const auto& box = speed.layout();
  TangentSums<GridT> t = tangentSums<GridT>(experience, g, *frame, box);
  const auto gridIndex = [&](engine::Index b) { return layout.indexOf(frame->inGrid(box.cellOf(b))); };

  // A wave from the demonstration cells through the tube, and each axis' mean tangent carried along it.
  std::vector<engine::Index> sources;
  box.forEachIndex([&](engine::Index b) {
    if (t.count.get(b) > 0) {
      sources.push_back(b);
      speed.set(b, 1.0);
    } else if (demoVelocity.get(gridIndex(b)) > sat) {
      speed.set(b, 1.0);
    }
  });
  if (sources.empty()) return metric;
  solvers::Problem<GridT> problem(speed);
  for (engine::Index b : sources) problem.addSource(box.cellOf(b), 0.0);
  // First order, so that the extension below follows the same terms.
  solvers::ParamSet firstOrder;
  solvers::requestOrder(solvers::Registry::global().info(options.solver), firstOrder, 1);
  const auto wave = solvers::solve(problem, options.solver, firstOrder, options.solveOptions);
  std::array<std::unique_ptr<GridT>, N> mean;
  for (int a = 0; a < N; ++a) {
    auto& m = mean[static_cast<std::size_t>(a)];
    m = std::make_unique<GridT>(box, 0.0);
    for (engine::Index b : sources) m->set(b, t.sum[static_cast<std::size_t>(a)]->get(b) / t.count.get(b));
    solvers::extendFromSources(problem, wave.arrival, *m, 1);
  }
  box.forEachIndex([&](engine::Index b) {
    if (!(speed.get(b) > 0)) return;
    std::array<double, N> w;
    double length2 = 0;
    for (int a = 0; a < N; ++a) {
      w[static_cast<std::size_t>(a)] = mean[static_cast<std::size_t>(a)]->get(b);
      length2 += w[static_cast<std::size_t>(a)] * w[static_cast<std::size_t>(a)];
    }
    const double ratio = ratioFor(std::sqrt(length2), options.anisotropy);
    if (!(ratio > 1.0)) return;  // isotropic, NaN (unreached) included
    metric.set(gridIndex(b), engine::alongDirection<N>(w, ratio));
  });
  return metric;
}

template <class GridT>
typename GridT::template Rebind<engine::SymMatrix<GridT::dims>> metricAvoidingObstacles(
    const typename GridT::template Rebind<engine::SymMatrix<GridT::dims>>& metric,
    const typename GridT::template Rebind<std::uint8_t>& obstacles) {
  constexpr int N = GridT::dims;
  if (!(metric.layout() == obstacles.layout())) throw InvalidArgument("the obstacle grid does not match the metric's");
  const auto& g = metric.geometry();
  const auto& layout = metric.layout();
  const engine::SymMatrix<N> identity = engine::SymMatrix<N>::scaledIdentity(1.0);
  auto out = metric;
  layout.forEachIndex([&](engine::Index i) {
    const engine::SymMatrix<N> m = metric.get(i);
    if (m == identity) return;
    const engine::Coord<N> c = layout.cellOf(i);
    const auto stencil = solvers::decomposeDual<N>(solvers::indexDual<N>(m, g.spacing()));
    bool crosses = false;
    for (int k = 0; k < stencil.count && !crosses; ++k) {
      for (int sign : {-1, 1}) {
        engine::Coord<N> nb = c;
        for (int a = 0; a < N; ++a) nb[a] += sign * stencil.offset[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
        if (!g.wrap(nb)) continue;  // off the grid: the scheme does not read it
        forEachCellOnSegment<N>(g, g.worldOf(c), g.worldOf(nb), [&](const engine::Coord<N>& on) {
          crosses = crosses || obstacles.get(layout.indexOf(on)) != 0;
        });
      }
    }
    if (crosses) out.set(i, identity);
  });
  return out;
}

template <int N>
std::string learnedMetricDefect(const engine::SymMatrix<N>& m, double anisotropy) {
  const auto ev = detail::eigenvalues<N>(m);
  const double hi = anisotropy * anisotropy;
  if (ev[0] >= 1.0 - 1e-9 && ev[N - 1] <= hi * (1.0 + 1e-9)) return "";
  return "has eigenvalues from " + engine::exactString(ev[0]) + " to " + engine::exactString(ev[N - 1]) +
         "; a metric learned with anisotropy " + engine::exactString(anisotropy) + " has them in " +
         engine::rangeString(1.0, hi);
}

template std::string learnedMetricDefect<2>(const engine::SymMatrix<2>&, double);
template std::string learnedMetricDefect<3>(const engine::SymMatrix<3>&, double);
template std::string learnedMetricDefect<4>(const engine::SymMatrix<4>&, double);

#define EIKON_DIRECTION_FIELD(GRID)                                                                           \
  template GRID::Rebind<engine::SymMatrix<GRID::dims>> demonstrationMetric<GRID>(                             \
      const Experience<GRID::dims>&, const GRID&, double, const DirectionOptions&);                           \
  template GRID::Rebind<engine::SymMatrix<GRID::dims>> metricAvoidingObstacles<GRID>(                         \
      const GRID::Rebind<engine::SymMatrix<GRID::dims>>&, const GRID::Rebind<std::uint8_t>&);
EIKON_DIRECTION_FIELD(engine::DenseGrid2d)
EIKON_DIRECTION_FIELD(engine::DenseGrid3d)
EIKON_DIRECTION_FIELD(engine::DenseGrid4d)
EIKON_DIRECTION_FIELD(engine::TiledGrid2d)
EIKON_DIRECTION_FIELD(engine::TiledGrid3d)
EIKON_DIRECTION_FIELD(engine::TiledGrid4d)
#undef EIKON_DIRECTION_FIELD

}  // namespace eikon::fml
