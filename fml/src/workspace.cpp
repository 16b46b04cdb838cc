#include "eikon/fml/workspace.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <cmath>
#include <string>

namespace eikon::fml {

double checkMargin(double margin, std::string_view what) {
  return engine::requireInRange(margin, 0.0, engine::maxCoordinate, what);
}

template <int N>
WorkspaceSpec<N> workspaceSpec(const std::optional<std::vector<std::int64_t>>& cells, std::optional<double> cellSize,
                               std::optional<double> margin, const WorkspaceOptionNames& names) {
  WorkspaceSpec<N> spec;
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
  } else {
    spec.cells = defaultWorkspaceCells<N>();
  }
  if (margin) spec.margin = checkMargin(*margin, names.margin);
  return spec;
}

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
  const double largest = extent.maxCoeff();
  double margin = largest > 0 ? 0.1 * largest : 1.0;
  if (spec.margin) {
    margin = checkMargin(*spec.margin);
  }
  engine::WorldPoint<N> span = extent.array() + 2.0 * margin;
  if (span.maxCoeff() <= 0) span.setConstant(1.0);  // one point and no margin: a unit box

  engine::Coord<N> shape;
  double h = 0;
  if (spec.cells) {
    for (int a = 0; a < N; ++a) {
      if ((*spec.cells)[a] < 2) {
        throw InvalidArgument("workspace grid needs at least 2 cells per axis, axis " + std::to_string(a) +
                              " has " + std::to_string((*spec.cells)[a]));
      }
      h = std::max(h, span[a] / static_cast<double>((*spec.cells)[a] - 1));
    }
    shape = *spec.cells;
  } else {
    h = engine::requireSpacing(*spec.cellSize, "workspace cell size");
    for (int a = 0; a < N; ++a) {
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
    const double covered = h * static_cast<double>(shape[a] - 1);
    origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * covered;
  }
  return engine::GridGeometry<N>(shape, spacing, origin);
}

template WorkspaceSpec<2> workspaceSpec<2>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&);
template WorkspaceSpec<3> workspaceSpec<3>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&);
template WorkspaceSpec<4> workspaceSpec<4>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                           std::optional<double>, const WorkspaceOptionNames&);
template engine::GridGeometry<2> makeWorkspace<2>(const std::pair<engine::WorldPoint<2>, engine::WorldPoint<2>>&,
                                                  const WorkspaceSpec<2>&);
template engine::GridGeometry<3> makeWorkspace<3>(const std::pair<engine::WorldPoint<3>, engine::WorldPoint<3>>&,
                                                  const WorkspaceSpec<3>&);
template engine::GridGeometry<4> makeWorkspace<4>(const std::pair<engine::WorldPoint<4>, engine::WorldPoint<4>>&,
                                                  const WorkspaceSpec<4>&);

}  // namespace eikon::fml
