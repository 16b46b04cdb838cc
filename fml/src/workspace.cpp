#include "eikon/fml/workspace.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace eikon::fml {

double checkMargin(double margin, std::string_view what) {
  return engine::requireInRange(margin, 0.0, engine::maxCoordinate, what);
}

template <int N>
WorkspaceSpec<N> workspaceSpec(const std::optional<std::vector<std::int64_t>>& cells, std::optional<double> cellSize,
                               std::optional<double> margin, const WorkspaceOptionNames& names,
                               const std::vector<bool>& periodic, std::optional<PeriodRange> period) {
  WorkspaceSpec<N> spec;
  if (!periodic.empty() && periodic.size() != static_cast<std::size_t>(N)) {
    throw InvalidArgument(std::string(names.periodic) + " has " + std::to_string(periodic.size()) +
                          " flags; the demonstrations are " + std::to_string(N) + "-D");
  }
  const bool anyPeriodic = std::find(periodic.begin(), periodic.end(), true) != periodic.end();
  if (period && !anyPeriodic) {
    throw InvalidArgument(std::string(names.period) + " needs " + std::string(names.periodic) + " axes");
  }
  const PeriodRange turn = period ? checkPeriodRange(*period, names.period) : defaultPeriod;
  for (std::size_t a = 0; a < periodic.size(); ++a) {
    if (periodic[a]) spec.periodic[a] = turn;
  }
  if (cells && cellSize) {
    throw InvalidArgument("give " + std::string(names.cells) + " or " + std::string(names.cellSize) + ", not both");
  }
  if (cells) {
    if (cells->size() != static_cast<std::size_t>(N)) {
      std::string text;
      for (const std::int64_t c : *cells) {
        if (!text.empty()) text.push_back('x');
        text.append(std::to_string(c));
      }
      throw InvalidArgument(std::string(names.cells) + " " + text + " has " + std::to_string(cells->size()) +
                            " axes; the demonstrations are " + std::to_string(N) + "-D");
    }
    engine::Coord<N> c;
    for (int a = 0; a < N; ++a) c[a] = (*cells)[static_cast<std::size_t>(a)];
    spec.cells = c;
  } else if (cellSize) {
    spec.cellSize = engine::requireSpacing(*cellSize, names.cellSize);
  } else if (anyPeriodic) {
    // The first periodic axis takes its default count; the cell size that
    // gives decides the others' (which may not fit a default count).
    const int a = static_cast<int>(std::find(periodic.begin(), periodic.end(), true) - periodic.begin());
    spec.cellSize = (turn.hi - turn.lo) / static_cast<double>(defaultWorkspaceCells<N>()[a]);
  } else {
    spec.cells = defaultWorkspaceCells<N>();
  }
  if (margin) spec.margin = checkMargin(*margin, names.margin);
  return spec;
}

PeriodRange checkPeriodRange(PeriodRange range, std::string_view what) {
  engine::requireCoordinate(range.lo, std::string(what) + " start");
  engine::requireCoordinate(range.hi, std::string(what) + " end");
  if (!(range.lo < range.hi) || !std::isfinite(range.hi - range.lo)) {
    throw InvalidArgument(std::string(what) + " [" + engine::exactString(range.lo) + ", " +
                          engine::exactString(range.hi) + ") is empty or too long: it needs start < end");
  }
  return range;
}

namespace {

// The cell size the periodic axes of spec fix (0 if none): the period over the cells.
template <int N>
double periodicCellSize(const WorkspaceSpec<N>& spec, engine::Coord<N>& shape) {
  double h = 0.0;
  int first = -1;
  for (int a = 0; a < N; ++a) {
    if (!spec.periodic[a]) continue;
    const PeriodRange range = checkPeriodRange(*spec.periodic[a], "period of axis " + std::to_string(a));
    const double period = range.hi - range.lo;
    if (spec.cells) {
      shape[a] = (*spec.cells)[a];
    } else {
      const double cells = std::round(period / engine::requireSpacing(*spec.cellSize, "workspace cell size"));
      if (!(cells < 9.0e15)) {
        throw InvalidArgument("workspace cell size " + engine::exactString(*spec.cellSize) + " is too small: " +
                              engine::exactString(cells) + " cells along axis " + std::to_string(a));
      }
      shape[a] = std::max<std::int64_t>(engine::GridGeometry<N>::minPeriodicExtent, static_cast<std::int64_t>(cells));
    }
    if (shape[a] < engine::GridGeometry<N>::minPeriodicExtent) {
      throw InvalidArgument("workspace grid needs at least 3 cells on periodic axis " + std::to_string(a) + ", it has " +
                            std::to_string(shape[a]));
    }
    const double ha = period / static_cast<double>(shape[a]);
    if (first >= 0 && std::abs(ha - h) > 1e-12 * h) {
      throw InvalidArgument("periodic axes " + std::to_string(first) + " and " + std::to_string(a) +
                            " give cells of " + engine::exactString(h) + " and " + engine::exactString(ha) +
                            ": cells are square; give cells per axis in proportion to the periods");
    }
    if (first < 0) {
      first = a;
      h = ha;
    }
  }
  return h;
}

}  // namespace

template <int N>
engine::GridGeometry<N> makeWorkspace(const std::pair<engine::WorldPoint<N>, engine::WorldPoint<N>>& bounds,
                                      const WorkspaceSpec<N>& spec) {
  const auto& [lo, hi] = bounds;
  if (!lo.allFinite() || !hi.allFinite()) throw InvalidArgument("workspace bounds are not finite");
  if (spec.cells.has_value() == spec.cellSize.has_value()) {
    throw InvalidArgument("give the workspace grid either as cells per axis or as a cell size, not " +
                          std::string(spec.cells ? "both" : "neither"));
  }
  const engine::WorldPoint<N> extent = hi - lo;
  for (int a = 0; a < N; ++a) {
    if (extent[a] < 0) throw InvalidArgument("workspace bounds have lo > hi on axis " + std::to_string(a));
  }
  double largest = 0.0;
  for (int a = 0; a < N; ++a) {
    if (!spec.periodic[a]) largest = std::max(largest, extent[a]);
  }
  double margin = largest > 0 ? 0.1 * largest : 1.0;
  if (spec.margin) {
    margin = checkMargin(*spec.margin);
  }
  engine::WorldPoint<N> span = extent.array() + 2.0 * margin;
  if (span.maxCoeff() <= 0) span.setConstant(1.0);  // one point and no margin: a unit box

  engine::Coord<N> shape{};
  engine::Periodicity<N> periodic{};
  for (int a = 0; a < N; ++a) periodic[a] = spec.periodic[a].has_value();
  const double hPeriodic = periodicCellSize<N>(spec, shape);
  double h = hPeriodic;
  if (spec.cells) {
    for (int a = 0; a < N; ++a) {
      if ((*spec.cells)[a] < 2) {
        throw InvalidArgument("workspace grid needs at least 2 cells per axis, axis " + std::to_string(a) +
                              " has " + std::to_string((*spec.cells)[a]));
      }
      if (periodic[a]) continue;
      const double needed = span[a] / static_cast<double>((*spec.cells)[a] - 1);
      if (hPeriodic > 0 && needed > hPeriodic * (1 + 1e-12)) {
        throw InvalidArgument("workspace axis " + std::to_string(a) + " needs cells of " + engine::exactString(needed) +
                              " for its " + std::to_string((*spec.cells)[a]) + " cells, more than the periodic axes' " +
                              engine::exactString(hPeriodic) + ": give it more cells");
      }
      if (hPeriodic == 0) h = std::max(h, needed);
      shape[a] = (*spec.cells)[a];
    }
  } else {
    if (hPeriodic == 0) h = engine::requireSpacing(*spec.cellSize, "workspace cell size");
    for (int a = 0; a < N; ++a) {
      if (periodic[a]) continue;
      const double cells = std::ceil(span[a] / h - 1e-9) + 1.0;
      if (!(cells < 9.0e15)) {
        throw InvalidArgument("workspace cell size " + engine::exactString(h) + " is too small: " +
                              engine::exactString(cells) + " cells along axis " + std::to_string(a));
      }
      shape[a] = std::max<std::int64_t>(2, static_cast<std::int64_t>(cells));
    }
  }
  if (!(h > 0)) h = 1.0;
  std::array<double, N> spacing;
  spacing.fill(h);
  engine::WorldPoint<N> origin;
  for (int a = 0; a < N; ++a) {
    if (periodic[a]) {
      origin[a] = spec.periodic[a]->lo + 0.5 * h;  // cell 0 covers [lo, lo + h)
      continue;
    }
    const double covered = h * static_cast<double>(shape[a] - 1);
    origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * covered;
  }
  return engine::GridGeometry<N>(shape, spacing, origin, periodic);
}

template WorkspaceSpec<2> workspaceSpec<2>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&, const std::vector<bool>&,
                                           std::optional<PeriodRange>);
template WorkspaceSpec<3> workspaceSpec<3>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&, const std::vector<bool>&,
                                           std::optional<PeriodRange>);
template WorkspaceSpec<4> workspaceSpec<4>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&, const std::vector<bool>&,
                                           std::optional<PeriodRange>);
template engine::GridGeometry<2> makeWorkspace<2>(const std::pair<engine::WorldPoint<2>, engine::WorldPoint<2>>&,
                                                  const WorkspaceSpec<2>&);
template engine::GridGeometry<3> makeWorkspace<3>(const std::pair<engine::WorldPoint<3>, engine::WorldPoint<3>>&,
                                                  const WorkspaceSpec<3>&);
template engine::GridGeometry<4> makeWorkspace<4>(const std::pair<engine::WorldPoint<4>, engine::WorldPoint<4>>&,
                                                  const WorkspaceSpec<4>&);

}  // namespace eikon::fml
