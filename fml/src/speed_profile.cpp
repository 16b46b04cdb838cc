#include "eikon/fml/speed_profile.hpp"

#include "eikon/engine/ranges.hpp"
#include "eikon/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace eikon::fml {

template <int N>
SpeedProfile<N> SpeedProfile<N>::fromExperience(const Experience<N>& experience,
                                                const engine::GridGeometry<N>& geometry) {
  engine::DenseGrid<double, N> sum(geometry, 0.0);
  engine::DenseGrid<double, N> count(geometry, 0.0);
  const auto& layout = sum.layout();
  for (std::size_t d = 0; d < experience.size(); ++d) {
    const Demonstration<N>& demo = experience.demonstrations()[d];
    if (demo.times.empty()) {
      throw InvalidArgument("demonstration " + std::to_string(d) + " has no time stamps: its speed cannot be learned");
    }
    bool any = false;
    for (std::size_t k = 0; k + 1 < demo.points.size(); ++k) {
      const double dt = demo.times[k + 1] - demo.times[k];
      if (!(dt > 0)) continue;
      const engine::Coord<N> c = geometry.nearestCellOf(demo.points[k]);
      if (!geometry.contains(c)) continue;
      const engine::Index i = layout.indexOf(c);
      sum[i] += geometry.worldDelta(demo.points[k], demo.points[k + 1]).norm() / dt;  // the short way round
      count[i] += 1.0;
      any = true;
    }
    if (!any) {
      throw InvalidArgument("demonstration " + std::to_string(d) + " has no two samples with increasing time");
    }
  }
  for (engine::Index i = 0; i < sum.size(); ++i) {
    sum[i] = count[i] > 0 ? sum[i] / count[i] : std::numeric_limits<double>::quiet_NaN();
  }
  return SpeedProfile(std::move(sum));
}

template <int N>
SpeedProfile<N>::SpeedProfile(engine::DenseGrid<double, N> cellSpeeds) : cellSpeeds_(std::move(cellSpeeds)) {
  const auto& layout = cellSpeeds_.layout();
  std::vector<double> speeds;
  for (engine::Index i = 0; i < cellSpeeds_.size(); ++i) {
    const double v = cellSpeeds_[i];
    if (std::isnan(v)) continue;
    if (!(v >= 0 && std::isfinite(v))) throw InvalidArgument("a learned speed is " + engine::exactString(v) + "; it must be finite and >= 0");
    sampled_.emplace_back(cellSpeeds_.geometry().worldOf(layout.cellOf(i)), v);
    if (v > 0) speeds.push_back(v);
  }
  if (speeds.empty()) throw InvalidArgument("no cell has a positive demonstrated speed");
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
  floor_ = 0.05 * speeds[speeds.size() / 2];
}

template <int N>
double SpeedProfile<N>::speedAt(const engine::WorldPoint<N>& p) const {
  double best = std::numeric_limits<double>::infinity(), speed = floor_;
  for (const auto& [centre, v] : sampled_) {
    const double d = cellSpeeds_.geometry().worldDelta(centre, p).squaredNorm();
    if (d < best) {
      best = d;
      speed = v;
    }
  }
  return std::max(speed, floor_);
}

template <int N>
std::vector<std::pair<double, engine::WorldPoint<N>>> SpeedProfile<N>::timeParametrise(
    const std::vector<engine::WorldPoint<N>>& path, double dt, std::int64_t firstSamples) const {
  if (!(std::isfinite(dt) && dt > 0)) throw InvalidArgument("dt must be finite and positive, got " + engine::exactString(dt));
  if (path.empty()) throw InvalidArgument("cannot time-parametrise an empty path");
  engine::requireInRange(firstSamples, 0, maxSamples, "samples to keep of a time-parametrised path");
  // Arrival time at each path point: trapezoidal ∫ ds / v.
  std::vector<double> t(path.size(), 0.0);
  double vPrev = speedAt(path[0]);
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double v = speedAt(path[k]);
    t[k] = t[k - 1] + (path[k] - path[k - 1]).norm() * 0.5 * (1.0 / vPrev + 1.0 / v);
    vPrev = v;
  }
  // Counted before anything is allocated; time = i dt, so that a dt below
  // the duration's rounding step cannot stall the loop.
  const double samples = std::ceil(t.back() / dt);
  // With firstSamples only a prefix: t = i dt for i < firstSamples, the path's end if it comes first.
  const bool prefix = firstSamples > 0;
  if (!prefix && !(samples <= static_cast<double>(maxSamples))) {
    throw InvalidArgument("dt " + engine::exactString(dt) + " gives " + engine::exactString(samples) +
                          " samples along a path of duration " + engine::exactString(t.back()) + "; at most " +
                          std::to_string(maxSamples) + ": use a larger dt");
  }
  const std::int64_t limit = prefix ? firstSamples : maxSamples + 1;
  std::vector<std::pair<double, engine::WorldPoint<N>>> out;
  out.reserve(static_cast<std::size_t>(prefix ? std::min(static_cast<double>(firstSamples), samples + 1) : samples + 1));
  std::size_t k = 0;
  for (std::int64_t i = 0; i < limit && static_cast<double>(i) * dt < t.back(); ++i) {
    const double time = static_cast<double>(i) * dt;
    while (k + 1 < path.size() && t[k + 1] < time) ++k;
    const double span = t[k + 1] - t[k];
    const double w = span > 0 ? (time - t[k]) / span : 0.0;
    out.emplace_back(time, path[k] + w * (path[k + 1] - path[k]));
  }
  if (static_cast<std::int64_t>(out.size()) < limit) out.emplace_back(t.back(), path.back());
  return out;
}

template class SpeedProfile<2>;
template class SpeedProfile<3>;
template class SpeedProfile<4>;

}  // namespace eikon::fml
