#pragma once
/// @file
/// @brief Index and coordinate types shared by every grid.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>

namespace eikon::engine {

/// Linear cell index. 64-bit so that 4-D grids beyond 2^31 cells are addressable.
using Index = std::int64_t;

/// Integer cell coordinates, axis 0 first.
template <int N>
using Coord = std::array<std::int64_t, N>;

/// A point in world coordinates. Unaligned, so that the layout of types holding
/// one does not depend on the SIMD flags a translation unit is compiled with.
template <int N>
using WorldPoint = Eigen::Matrix<double, N, 1, Eigen::DontAlign>;

/// "(i, j, k)" for messages.
template <int N>
std::string toString(const Coord<N>& cell) {
  std::string out = "(";
  for (int a = 0; a < N; ++a) {
    if (a > 0) out += ", ";
    out += std::to_string(cell[a]);
  }
  return out + ")";
}

/// "IxJxK" for messages and reports.
template <int N>
std::string shapeString(const Coord<N>& shape) {
  std::string out;
  for (int a = 0; a < N; ++a) {
    if (a > 0) out += "x";
    out += std::to_string(shape[a]);
  }
  return out;
}

}  // namespace eikon::engine
