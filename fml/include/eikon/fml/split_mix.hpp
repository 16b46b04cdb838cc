#pragma once
/// @file
/// @brief A small portable random sequence for generated demonstrations.
///
/// Steele, Lea, Flood, "Fast Splittable Pseudorandom Number Generators"
/// (OOPSLA 2014), the SplitMix64 finaliser: the same numbers on every
/// platform and standard library, unlike std:: distributions, so generated
/// data and the tests built on it are reproducible everywhere.

#include <cstdint>

namespace eikon::fml {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [-1, 1).
  double symmetric() { return 2.0 * unit() - 1.0; }

 private:
  std::uint64_t state_;
};

}  // namespace eikon::fml
