#include "eikon/fml/synthetic.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/split_mix.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace eikon::fml {


template <int N>
Experience<N> syntheticDemonstrations(int count, int samples, std::uint64_t seed) {
  if (count < 1) throw InvalidArgument("synthetic demonstrations: count must be at least 1, got " + std::to_string(count));
  if (samples < 2) {
    throw InvalidArgument("synthetic demonstrations: samples must be at least 2, got " + std::to_string(samples));
  }
  SplitMix64 rnd(seed);
  std::vector<Demonstration<N>> demos;
  for (int d = 0; d < count; ++d) {
    engine::WorldPoint<N> start;
    start[0] = -40.0 + 3.0 * rnd.symmetric();
    start[1] = 30.0 + 3.0 * rnd.symmetric();
    for (int a = 2; a < N; ++a) start[a] = 20.0 + 3.0 * rnd.symmetric();
    const double bend = 12.0 + 2.0 * rnd.symmetric();
    const double phase = 0.2 * rnd.symmetric();
    // Smooth, demonstration-specific wobble (a hand is not jittery): a few
    // low harmonics per axis, vanishing at both ends.
    std::array<std::array<double, 3>, N> wobble;
    for (auto& axis : wobble) {
      for (double& amplitude : axis) amplitude = 0.8 * rnd.symmetric();
    }
    Demonstration<N> demo;
    for (int k = 0; k < samples; ++k) {
      const double s = static_cast<double>(k) / (samples - 1);  // 0 → 1
      // Eased progress: the motion starts and ends slowly, like a hand.
      const double e = 0.5 - 0.5 * std::cos(std::numbers::pi * s);
      engine::WorldPoint<N> p = (1.0 - e) * start;
      // An S-shaped detour across the straight line, zero at both ends.
      const double wave = bend * std::sin(2.0 * std::numbers::pi * (e + phase * (1.0 - e) * e)) * (1.0 - e);
      p[0] += 0.6 * wave;
      p[1] -= wave;
      for (int a = 2; a < N; ++a) p[a] += 0.5 * wave * (a % 2 ? 1.0 : -1.0);
      for (int a = 0; a < N; ++a) {
        for (int h = 0; h < 3; ++h) p[a] += wobble[a][h] * std::sin(std::numbers::pi * (h + 1) * s) * std::sin(std::numbers::pi * s);
      }
      demo.points.push_back(p);
      demo.times.push_back(0.01 * k);
    }
    demo.points.back().setZero();
    demos.push_back(std::move(demo));
  }
  return Experience<N>(std::move(demos));
}

template Experience<2> syntheticDemonstrations<2>(int, int, std::uint64_t);
template Experience<3> syntheticDemonstrations<3>(int, int, std::uint64_t);
template Experience<4> syntheticDemonstrations<4>(int, int, std::uint64_t);

}  // namespace eikon::fml
