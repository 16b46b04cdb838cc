#pragma once
/// @file
/// @brief The grid a motion is learned on: the demonstrations' bounding box
/// plus a margin (Gómez et al. 2017, Algorithm 1: the workspace is discretised
/// into a grid, e.g. 250 × 185 cells for the LASA shapes).

#include "eikon/engine/grid_geometry.hpp"

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace eikon::fml {

/// One turn around a periodic axis (a joint angle): the world range
/// [lo, hi) it covers, hi - lo the period.
struct PeriodRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// How to lay a grid over a bounding box. Cells are square (cubic): one
/// spacing on every axis, so distances and the dilation ball are isotropic.
template <int N>
struct WorkspaceSpec {
  /// Per axis, whether it wraps around and the range one turn covers. The
  /// grid's cells tile that range exactly (cell 0 starts at lo), whatever
  /// the demonstrations' box; the margin does not apply there. The cell size
  /// is the period over the cells on that axis, and every axis has it: the
  /// periodic axes must agree, the others get their cells from it.
  std::array<std::optional<PeriodRange>, N> periodic{};
  /// Cells per axis. The spacing is the smallest that fits the box plus
  /// margin inside the grid on every axis; the box is centred on the grid.
  std::optional<engine::Coord<N>> cells;
  /// Or: the cell size in world units (cells per axis follow from the box).
  std::optional<double> cellSize;
  /// Margin added on every side, in world units; unset: 10 % of the box's
  /// largest extent (a box of zero extent gets a margin of 1).
  std::optional<double> margin;
};

/// Cells per axis when neither cells nor a cell size is asked for: 250 x 185
/// in 2-D (the paper's LASA grid, as `eikon learn --help` and `eikon.fml.learn`
/// state), 96 per axis in 3-D, 32 in 4-D.
template <int N>
constexpr engine::Coord<N> defaultWorkspaceCells() {
  engine::Coord<N> c{};
  c.fill(N == 2 ? 250 : (N == 3 ? 96 : 32));
  if constexpr (N == 2) c[1] = 185;
  return c;
}

/// How the options of a workspace are called where they are given, for
/// messages: "--grid" on the command line, "grid" in Python.
struct WorkspaceOptionNames {
  std::string_view cells = "grid";
  std::string_view cellSize = "cell size";
  std::string_view margin = "margin";
  std::string_view periodic = "periodic";
  std::string_view period = "period";
};

/// The turn a periodic axis covers unless told: an angle's, [-pi, pi).
inline constexpr PeriodRange defaultPeriod{-3.141592653589793, 3.141592653589793};

/// @brief The one reading of a workspace request, shared by the command line
/// and the Python package: cells per axis, or a cell size, or neither
/// (defaultWorkspaceCells; with periodic axes, the cell size that gives the
/// first of them its default count), a margin (unset: the 10 % default), and
/// the periodic axes with their turn (unset: defaultPeriod).
/// @param cells as given, before its axis count is known to be N.
/// @param periodic one flag per axis, or empty for none.
/// @throw eikon::InvalidArgument naming the option if both cells and cellSize
///        are given, cells or periodic has other than N axes, cellSize is not
///        a spacing (engine::requireSpacing), the margin fails checkMargin,
///        a period is given without a periodic axis or fails checkPeriodRange.
template <int N>
WorkspaceSpec<N> workspaceSpec(const std::optional<std::vector<std::int64_t>>& cells, std::optional<double> cellSize,
                               std::optional<double> margin, const WorkspaceOptionNames& names = {},
                               const std::vector<bool>& periodic = {}, std::optional<PeriodRange> period = std::nullopt);

/// @brief The one check of a workspace margin (world units): in [0, engine::maxCoordinate].
/// @throw eikon::InvalidArgument naming @p what and the exact value.
double checkMargin(double margin, std::string_view what = "workspace margin");

/// @brief The one check of a period range: lo < hi, both within ±engine::maxCoordinate.
/// @throw eikon::InvalidArgument naming @p what and the exact values.
PeriodRange checkPeriodRange(PeriodRange range, std::string_view what = "period");

/// @brief The grid geometry covering [lo, hi] plus the margin; along a
/// periodic axis of the spec, exactly its period range, the axis periodic.
/// @throw eikon::InvalidArgument if neither or both of cells and cellSize are
///        given, cells has an axis below 2 (a periodic axis: below 3),
///        cellSize or margin is not finite and positive (margin may be 0),
///        periodic axes give different cell sizes, given cells on another
///        axis do not fit the box at the periodic axes' cell size, or the
///        grid would be too large to index.
template <int N>
engine::GridGeometry<N> makeWorkspace(const std::pair<engine::WorldPoint<N>, engine::WorldPoint<N>>& bounds,
                                      const WorkspaceSpec<N>& spec);

extern template WorkspaceSpec<2> workspaceSpec<2>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                                  std::optional<double>, const WorkspaceOptionNames&,
                                                  const std::vector<bool>&, std::optional<PeriodRange>);
extern template WorkspaceSpec<3> workspaceSpec<3>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                                  std::optional<double>, const WorkspaceOptionNames&,
                                                  const std::vector<bool>&, std::optional<PeriodRange>);
extern template WorkspaceSpec<4> workspaceSpec<4>(const std::optional<std::vector<std::int64_t>>&, std::optional<double>,
                                                  std::optional<double>, const WorkspaceOptionNames&,
                                                  const std::vector<bool>&, std::optional<PeriodRange>);
extern template engine::GridGeometry<2> makeWorkspace<2>(
    const std::pair<engine::WorldPoint<2>, engine::WorldPoint<2>>&, const WorkspaceSpec<2>&);
extern template engine::GridGeometry<3> makeWorkspace<3>(
    const std::pair<engine::WorldPoint<3>, engine::WorldPoint<3>>&, const WorkspaceSpec<3>&);
extern template engine::GridGeometry<4> makeWorkspace<4>(
    const std::pair<engine::WorldPoint<4>, engine::WorldPoint<4>>&, const WorkspaceSpec<4>&);

}  // namespace eikon::fml
