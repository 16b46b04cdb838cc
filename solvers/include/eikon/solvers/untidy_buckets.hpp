#pragma once
/// @file
/// @brief The bucket array of the untidy priority queue (Yatziv, Bartesaghi,
/// Sapiro 2006), shared by `ufmm` and `pufmm`: its width, its length and the
/// `width` parameter. The contract and its derivation are in ufmm_solver.hpp.

#include "eikon/solvers/param_set.hpp"
#include "eikon/solvers/problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace eikon::solvers {

/// @brief Width, count and origin of the buckets for one problem.
struct UntidyBuckets {
  double delta = 1.0;       ///< bucket width δ
  std::int64_t count = 1;   ///< buckets in the circular array
  double origin = 0.0;      ///< the smallest source value: bucket 0 starts there

  /// A cap on the array: beyond it, values wait in an overflow heap.
  static constexpr std::int64_t maxBuckets = std::int64_t{1} << 20;

  /// The `width` parameter of ufmm and pufmm.
  static ParamSpec widthSpec() {
    return {.name = "width", .type = ParamType::Real, .defaultValue = 0.5, .min = 1e-3, .max = 100.0,
            .description = "bucket width as a multiple of 1/(F_max sqrt(sum 1/h^2)); smaller is more accurate"};
  }
  /// @throw eikon::InvalidArgument if `width` is not in [1e-3, 100].
  static double widthOf(const ParamSet& params) { return params.get(widthSpec()); }

  /// Absolute bucket numbers stay below this, so that no bucket arithmetic overflows.
  static constexpr double maxAbsoluteBucket = 4611686018427387904.0;  // 2^62

  /// δ = width / (F_max sqrt(Σ 1/h²)); enough buckets for h_max / F_min.
  /// @throw eikon::InvalidArgument unless fits(): the queue cannot number its
  ///        buckets, while fmm has no such limit.
  template <class GridT>
  static UntidyBuckets of(const Problem<GridT>& problem, const ProblemStats& stats, double width) {
    const Scale scale = scaleOf(problem, stats, width);
    UntidyBuckets b;
    b.delta = scale.delta;
    // In double first: span / δ can exceed what an int64 holds.
    const double needed = std::ceil(scale.span / b.delta) + 2;
    b.count = needed < static_cast<double>(maxBuckets) ? static_cast<std::int64_t>(needed) : maxBuckets;
    b.origin = std::numeric_limits<double>::infinity();
    for (const Source& s : problem.sources()) b.origin = std::min(b.origin, s.value);
    if (!fits(problem, stats, width)) {
      throw InvalidArgument("the untidy queue (ufmm, pufmm) cannot number the buckets this problem needs (about " +
                            engine::exactString(reachInBuckets(problem, stats, width)) +
                            " for a speed contrast F_max/F_min = " +
                            engine::exactString(stats.maxSpeed / stats.minSpeed) + " over " +
                            std::to_string(stats.passable) + " cells; at most 2^62): use fmm");
    }
    return b;
  }

  /// @brief The largest arrival the queue may meet, counted in buckets from
  /// the smallest source value: (source range + passable cells × h_max/F_min) / δ,
  /// about cells × the speed contrast F_max/F_min. 0 without sources.
  template <class GridT>
  static double reachInBuckets(const Problem<GridT>& problem, const ProblemStats& stats, double width) {
    if (problem.sources().empty()) return 0.0;
    const Scale scale = scaleOf(problem, stats, width);
    double lowest = std::numeric_limits<double>::infinity();
    double highest = -std::numeric_limits<double>::infinity();
    for (const Source& s : problem.sources()) {
      lowest = std::min(lowest, s.value);
      highest = std::max(highest, s.value);
    }
    return ((highest - lowest) + static_cast<double>(stats.passable) * scale.span) / scale.delta;
  }

  /// Whether the queue can number the buckets @p problem needs (reachInBuckets below 2^62).
  template <class GridT>
  static bool fits(const Problem<GridT>& problem, const ProblemStats& stats, double width) {
    return reachInBuckets(problem, stats, width) < maxAbsoluteBucket;
  }

  /// The absolute bucket of value @p t, never before @p current.
  std::int64_t bucketOf(double t, std::int64_t current) const {
    return std::max(current, static_cast<std::int64_t>(std::floor((t - origin) / delta)));
  }

 private:
  struct Scale {
    double delta;  // bucket width
    double span;   // h_max / F_min: the most one step adds
  };

  template <class GridT>
  static Scale scaleOf(const Problem<GridT>& problem, const ProblemStats& stats, double width) {
    const auto& h = problem.speed().layout().geometry().spacing();
    double sumInvH2 = 0.0;
    for (const double ha : h) sumInvH2 += 1.0 / (ha * ha);
    const double hMax = *std::max_element(h.begin(), h.end());
    return {width / (stats.maxSpeed * std::sqrt(sumInvH2)), hMax / stats.minSpeed};
  }
};

}  // namespace eikon::solvers
