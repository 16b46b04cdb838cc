#pragma once
/// @file
/// @brief Demonstrations: the experience Fast Marching Learning learns from.
///
/// Gómez, Álvarez, Garrido, Moreno, "Fast Marching-based globally stable
/// motion learning", Soft Computing 21(10), 2017, §3 (Algorithm 1, step 1):
/// K demonstrations, each a sequence of N-D points; the goal of the learned
/// motion is the centroid of the demonstrations' final points.

#include "eikon/engine/coord.hpp"
#include "eikon/engine/grid_geometry.hpp"

#include <utility>
#include <vector>

namespace eikon::fml {

/// One demonstration: points in world coordinates with optional time stamps
/// and optional recorded velocities (LASA's `vel`: world units per second).
template <int N>
struct Demonstration {
  std::vector<engine::WorldPoint<N>> points;
  std::vector<double> times;  ///< empty, or one non-decreasing time stamp per point
  /// Empty, or one per point, as recorded; nothing is learned from them, the
  /// ds-opt protocol scores a learned motion's velocity against them.
  std::vector<engine::WorldPoint<N>> velocities;
};

/// @brief A validated set of demonstrations.
/// @tparam N workspace dimension, 2 to 4.
template <int N>
class Experience {
  static_assert(N >= 2 && N <= 4, "demonstrations are 2-, 3- or 4-dimensional");

 public:
  /// @throw eikon::InvalidArgument naming the demonstration (0-based) and point
  ///        if there are no demonstrations, a demonstration has no point, a
  ///        coordinate or time is not finite, the times (or velocities) do not
  ///        match the points in number, the times decrease, or a velocity
  ///        component lies outside ±engine::maxCoordinate (NaN included).
  explicit Experience(std::vector<Demonstration<N>> demonstrations);

  const std::vector<Demonstration<N>>& demonstrations() const { return demonstrations_; }
  std::size_t size() const { return demonstrations_.size(); }

  /// Whether every demonstration has time stamps, at least two: what a
  /// learned speed (SpeedProfile::fromExperience) needs.
  bool timed() const;
  /// Whether every demonstration has recorded velocities.
  bool hasVelocities() const;

  /// Centroid of the demonstrations' final points (the paper's goal).
  engine::WorldPoint<N> goal() const;
  /// The goal on the workspace @p on: along a periodic axis the mean of the
  /// final points' offsets from the first one, each the short way round,
  /// brought into the axis' range (the centroid of points near the seam,
  /// not the arithmetic mean across it); elsewhere the centroid.
  engine::WorldPoint<N> goal(const engine::GridGeometry<N>& on) const;

  /// Component-wise minimum and maximum over every point.
  std::pair<engine::WorldPoint<N>, engine::WorldPoint<N>> bounds() const;

 private:
  std::vector<Demonstration<N>> demonstrations_;
};

extern template class Experience<2>;
extern template class Experience<3>;
extern template class Experience<4>;

}  // namespace eikon::fml
