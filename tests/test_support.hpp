#pragma once
// Helpers shared by the tests: exact solutions, grid walks, scratch folders.

#include "eikon/engine/dense_grid.hpp"
#include "eikon/solvers/problem.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <limits>
#include <vector>

namespace eikon::test {

constexpr double inf = std::numeric_limits<double>::infinity();

/// A scratch folder of this process, temp/eikon-TAG-PID, made if missing
/// (ctest runs test processes in parallel: the PID keeps them apart).
inline std::filesystem::path scratchDir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() / ("eikon-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// Visits every cell of @p g with its index and coordinates.
template <int N, class FnT>
void forEachCell(const engine::GridGeometry<N>& g, FnT&& fn) {
  const engine::DenseLayout<N> layout(g);
  for (engine::Index i = 0; i < g.cellCount(); ++i) fn(i, layout.cellOf(i));
}

/// A grid of extent @p n on every axis.
template <int N>
engine::Coord<N> cube(std::int64_t n) {
  engine::Coord<N> c;
  c.fill(n);
  return c;
}

/// Euclidean world distance between two cells' centres.
template <int N>
double distance(const engine::GridGeometry<N>& g, const engine::Coord<N>& a, const engine::Coord<N>& b) {
  return (g.worldOf(a) - g.worldOf(b)).norm();
}

}  // namespace eikon::test
