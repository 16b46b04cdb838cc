#pragma once
/// @file
/// @brief Learned speed: how fast the demonstrations moved where they passed.
///
/// The FML paper (Gómez et al. 2017, §6) names as its main drawback that the
/// dynamics are not learned: the path comes from T, the speed along it is
/// left open. This profile estimates the demonstrated speed as a function of
/// position (the mean of |Δx|/Δt of the samples in each grid cell, extended to
/// the rest of the workspace by the nearest sampled cell) and uses it to
/// time-parametrise a reproduction: t(s) = ∫ ds / v(x(s)).

#include "eikon/engine/dense_grid.hpp"
#include "eikon/fml/experience.hpp"

#include <utility>
#include <vector>

namespace eikon::fml {

template <int N>
class SpeedProfile {
 public:
  /// @brief Per-cell mean speed of the demonstrations' samples.
  /// @throw eikon::InvalidArgument if a demonstration has no time stamps or no
  ///        two samples with increasing time.
  static SpeedProfile fromExperience(const Experience<N>& experience, const engine::GridGeometry<N>& geometry);

  /// @brief From stored per-cell speeds (NaN where no sample passed).
  /// @throw eikon::InvalidArgument if no cell has a finite speed > 0 or a speed is negative.
  explicit SpeedProfile(engine::DenseGrid<double, N> cellSpeeds);

  /// The speed of the nearest sampled cell, never below a floor of 5 % of the
  /// median sampled speed (the demonstrations stop at the goal; a zero speed
  /// would never arrive).
  double speedAt(const engine::WorldPoint<N>& p) const;

  /// The most samples one time-parametrised path may have.
  static constexpr std::int64_t maxSamples = 1000000;

  /// @brief (t, x) samples every @p dt along @p path, the last at the path's end.
  /// @param firstSamples 0: every sample; n > 0: only the first n of them (a
  ///        path cut short, as a simulation with a step bound is), however long
  ///        the whole would be.
  /// @throw eikon::InvalidArgument unless dt is finite and > 0, the path is not
  ///        empty, firstSamples lies in [0, maxSamples] and, with firstSamples
  ///        0, the path gives at most maxSamples samples (counted before allocating).
  std::vector<std::pair<double, engine::WorldPoint<N>>> timeParametrise(const std::vector<engine::WorldPoint<N>>& path,
                                                                        double dt, std::int64_t firstSamples = 0) const;

  /// Mean speed per cell, NaN where no sample passed.
  const engine::DenseGrid<double, N>& cellSpeeds() const { return cellSpeeds_; }

 private:
  engine::DenseGrid<double, N> cellSpeeds_;
  std::vector<std::pair<engine::WorldPoint<N>, double>> sampled_;  // centre, speed
  double floor_ = 0.0;
};

extern template class SpeedProfile<2>;
extern template class SpeedProfile<3>;
extern template class SpeedProfile<4>;

}  // namespace eikon::fml
