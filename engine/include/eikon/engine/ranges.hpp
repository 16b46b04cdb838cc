#pragma once
/// @file
/// @brief The supported numeric ranges, and the one check each quantity gets.
///
/// Every quantity a user can give (a spacing, a speed, a world coordinate, a
/// count) is checked in one place, against one range, by the library; the
/// command line and the file loaders call the same checks with the name of
/// the option or the file and field, so a value is accepted or rejected the
/// same way whichever door it came in by. Messages print the offending value
/// exactly (the shortest decimal that reads back as the same double), so that
/// 1.0000000000000002 is never shown as "1.000000".
///
/// Why these ranges. The upwind update squares cell crossing times h/F and
/// multiplies 1/h² by 1/F² (local_update.hpp). With h and F each within
/// [1e-50, 1e50] every such product stays within [1e-200, 1e200], far from
/// underflow (1e-308) and overflow (1e308), so the scheme computes in full
/// precision over the whole range; outside it 1/F² underflows to 0 (F = 1e200
/// made every cell arrive at time 0) or overflows to +inf (cells reported
/// unreachable on a grid with no obstacle).

#include "eikon/error.hpp"

#include <charconv>
#include <concepts>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace eikon::engine {

/// Smallest and largest supported grid spacing (cell size), per axis.
inline constexpr double minSpacing = 1e-50;
inline constexpr double maxSpacing = 1e50;
/// Largest supported magnitude of a world coordinate (grid origins, points,
/// demonstrations, goals).
inline constexpr double maxCoordinate = 1e100;

/// The shortest decimal text that reads back as exactly @p v ("0.1",
/// "1.0000000000000002", "1e-300", "nan", "inf", "-inf").
inline std::string exactString(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc{}) return std::to_string(v);
  return std::string(buffer, end);
}

/// "[lo, hi]" with both ends exact.
/// (Built with append: GCC 12 warns falsely, -Wrestrict bug 105329, on some
/// literal + std::string chains.)
inline std::string rangeString(double lo, double hi) {
  std::string out = "[";
  out.append(exactString(lo)).append(", ").append(exactString(hi)).append("]");
  return out;
}

/// @brief @p v if it lies in [@p lo, @p hi]; NaN never does.
/// @param what names the quantity and where it came from ("--spacing",
///        "model.json field 'sat'", "grid spacing along axis 1").
/// @throw eikon::InvalidArgument "WHAT is V; it must lie in [LO, HI]".
inline double requireInRange(double v, double lo, double hi, std::string_view what) {
  if (!(v >= lo && v <= hi)) {
    std::string message(what);
    message.append(" is ").append(exactString(v)).append("; it must lie in ").append(rangeString(lo, hi));
    throw InvalidArgument(message);
  }
  return v;
}

/// @brief The integer counterpart of requireInRange.
/// @throw eikon::InvalidArgument "WHAT is V; it must lie in [LO, HI]".
template <std::integral IntT>
IntT requireInRange(IntT v, std::int64_t lo, std::int64_t hi, std::string_view what) {
  if (static_cast<std::int64_t>(v) < lo || static_cast<std::int64_t>(v) > hi) {
    std::string message(what);
    message.append(" is ").append(std::to_string(v)).append("; it must lie in [").append(std::to_string(lo));
    message.append(", ").append(std::to_string(hi)).append("]");
    throw InvalidArgument(message);
  }
  return v;
}

/// Whether @p h is a supported spacing / @p x a supported coordinate (for hot
/// paths that build the message only on failure).
inline bool isSpacing(double h) { return h >= minSpacing && h <= maxSpacing; }
inline bool isCoordinate(double x) { return x >= -maxCoordinate && x <= maxCoordinate; }

/// @brief A grid spacing: within [minSpacing, maxSpacing].
/// @throw eikon::InvalidArgument naming @p what and the value.
inline double requireSpacing(double h, std::string_view what) { return requireInRange(h, minSpacing, maxSpacing, what); }

/// @brief A world coordinate: finite, |x| <= maxCoordinate.
/// @throw eikon::InvalidArgument naming @p what and the value.
inline double requireCoordinate(double x, std::string_view what) {
  return requireInRange(x, -maxCoordinate, maxCoordinate, what);
}

}  // namespace eikon::engine
