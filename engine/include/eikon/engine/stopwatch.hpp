#pragma once
/// @file
/// @brief Elapsed wall time on the steady clock, for the timings reports carry.

#include <chrono>

namespace eikon::engine {

/// @brief A running stopwatch: started on construction, read in seconds.
///
/// Uses std::chrono::steady_clock (monotonic: never jumps with the system
/// clock), so a reading is never negative. Reading does not stop it.
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}

  /// Seconds since construction or the last restart().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// Starts again from zero.
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

}  // namespace eikon::engine
