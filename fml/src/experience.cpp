#include "eikon/fml/experience.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <cmath>
#include <string>

namespace eikon::fml {

namespace {

// Recorded velocities: none, or one per point, each component within the coordinate range.
template <int N>
void checkVelocities(const Demonstration<N>& demo, const std::string& name) {
  if (demo.velocities.empty()) return;
  if (demo.velocities.size() != demo.points.size()) {
    throw InvalidArgument(name + " has " + std::to_string(demo.points.size()) + " points but " +
                          std::to_string(demo.velocities.size()) + " velocities");
  }
  for (std::size_t k = 0; k < demo.velocities.size(); ++k) {
    for (int a = 0; a < N; ++a) {
      if (engine::isCoordinate(demo.velocities[k][a])) continue;  // the message is built only for a bad value
      engine::requireCoordinate(demo.velocities[k][a],
                                name + ", velocity " + std::to_string(k) + ", component " + std::to_string(a));
    }
  }
}

}  // namespace

template <int N>
Experience<N>::Experience(std::vector<Demonstration<N>> demonstrations)
    : demonstrations_(std::move(demonstrations)) {
  if (demonstrations_.empty()) throw InvalidArgument("no demonstrations given");
  for (std::size_t d = 0; d < demonstrations_.size(); ++d) {
    const Demonstration<N>& demo = demonstrations_[d];
    const std::string name = "demonstration " + std::to_string(d);
    if (demo.points.empty()) throw InvalidArgument(name + " has no points");
    for (std::size_t k = 0; k < demo.points.size(); ++k) {
      for (int a = 0; a < N; ++a) {
        if (!engine::isCoordinate(demo.points[k][a])) {
          engine::requireCoordinate(demo.points[k][a], name + ", point " + std::to_string(k) + ", coordinate " +
                                                           std::to_string(a));
        }
      }
    }
    checkVelocities(demo, name);
    if (demo.times.empty()) continue;
    if (demo.times.size() != demo.points.size()) {
      throw InvalidArgument(name + " has " + std::to_string(demo.points.size()) + " points but " +
                            std::to_string(demo.times.size()) + " time stamps");
    }
    for (std::size_t k = 0; k < demo.times.size(); ++k) {
      if (!std::isfinite(demo.times[k])) {
        throw InvalidArgument(name + ", time stamp " + std::to_string(k) + " is not finite");
      }
      if (k > 0 && demo.times[k] < demo.times[k - 1]) {
        throw InvalidArgument(name + ", time stamp " + std::to_string(k) + " goes back in time");
      }
    }
  }
}

template <int N>
bool Experience<N>::timed() const {
  for (const Demonstration<N>& demo : demonstrations_) {
    if (demo.times.size() < 2) return false;
  }
  return true;
}

template <int N>
bool Experience<N>::hasVelocities() const {
  for (const Demonstration<N>& demo : demonstrations_) {
    if (demo.velocities.empty()) return false;
  }
  return true;
}

template <int N>
engine::WorldPoint<N> Experience<N>::goal() const {
  engine::WorldPoint<N> sum = engine::WorldPoint<N>::Zero();
  for (const Demonstration<N>& demo : demonstrations_) sum += demo.points.back();
  return sum / static_cast<double>(demonstrations_.size());
}

template <int N>
engine::WorldPoint<N> Experience<N>::goal(const engine::GridGeometry<N>& on) const {
  if (!on.anyPeriodic()) return goal();
  const engine::WorldPoint<N> first = demonstrations_.front().points.back();
  engine::WorldPoint<N> sum = engine::WorldPoint<N>::Zero();
  for (const Demonstration<N>& demo : demonstrations_) sum += on.worldDelta(first, demo.points.back());
  return on.wrapWorld(first + sum / static_cast<double>(demonstrations_.size()));
}

template <int N>
std::pair<engine::WorldPoint<N>, engine::WorldPoint<N>> Experience<N>::bounds() const {
  engine::WorldPoint<N> lo = demonstrations_.front().points.front();
  engine::WorldPoint<N> hi = lo;
  for (const Demonstration<N>& demo : demonstrations_) {
    for (const engine::WorldPoint<N>& p : demo.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return {lo, hi};
}

template class Experience<2>;
template class Experience<3>;
template class Experience<4>;

}  // namespace eikon::fml
