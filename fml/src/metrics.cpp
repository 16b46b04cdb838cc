#include "eikon/fml/metrics.hpp"

#include "eikon/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace eikon::fml {

namespace {

template <int N>
void requireNonEmpty(const Path<N>& path, const char* function, const char* name) {
  if (path.empty()) throw InvalidArgument(std::string(function) + ": path " + name + " is empty");
}

}  // namespace

template <int N>
double pathLength(const Path<N>& path) {
  static_assert(N >= 2 && N <= 4, "paths are 2-, 3- or 4-dimensional");
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

template <int N>
Path<N> resampleByArcLength(const Path<N>& path, std::size_t count) {
  if (path.empty()) throw InvalidArgument("resampleByArcLength: path is empty");
  if (count < 2) {
    throw InvalidArgument("resampleByArcLength: count must be at least 2, got " + std::to_string(count));
  }
  // cumulative[k] is the arc length from the first point to point k.
  std::vector<double> cumulative(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) {
    cumulative[k] = cumulative[k - 1] + (path[k] - path[k - 1]).norm();
  }
  const double total = cumulative.back();
  if (total == 0.0) return Path<N>(count, path.front());

  Path<N> out;
  out.reserve(count);
  out.push_back(path.front());
  const std::size_t lastSegment = path.size() - 2;
  std::size_t segment = 0;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const double s = total * static_cast<double>(k) / static_cast<double>(count - 1);
    // Targets increase, so the segment only moves forward. Stopping at the first
    // segment whose end reaches s gives cumulative[segment] < s <= its end (s > 0),
    // hence a segment of positive length even when the path repeats points.
    while (segment < lastSegment && cumulative[segment + 1] < s) ++segment;
    const double start = cumulative[segment];
    const double span = cumulative[segment + 1] - start;
    // The guard only matters if rounding pushed s past the total onto a trailing
    // repeated point; the clamp absorbs rounding at segment ends.
    const double t = span > 0.0 ? std::clamp((s - start) / span, 0.0, 1.0) : 1.0;
    out.push_back(path[segment] + t * (path[segment + 1] - path[segment]));
  }
  // Copied rather than interpolated, so that rounding in the cumulative sum
  // cannot move the endpoint.
  out.push_back(path.back());
  return out;
}

template <int N>
double discreteFrechet(const Path<N>& a, const Path<N>& b) {
  requireNonEmpty<N>(a, "discreteFrechet", "a");
  requireNonEmpty<N>(b, "discreteFrechet", "b");
  // The distance is symmetric, so the rows run along the shorter path.
  const Path<N>& outer = a.size() >= b.size() ? a : b;
  const Path<N>& inner = a.size() >= b.size() ? b : a;
  const std::size_t m = inner.size();
  std::vector<double> previous(m), current(m);
  // Eiter & Mannila's c(i, j) = max(d(i, j), min(c(i-1, j), c(i-1, j-1), c(i, j-1))).
  for (std::size_t i = 0; i < outer.size(); ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const double d = (outer[i] - inner[j]).norm();
      double reach;
      if (i == 0 && j == 0) {
        reach = d;
      } else if (i == 0) {
        reach = current[j - 1];
      } else if (j == 0) {
        reach = previous[0];
      } else {
        reach = std::min({previous[j], previous[j - 1], current[j - 1]});
      }
      current[j] = std::max(d, reach);
    }
    std::swap(previous, current);
  }
  return previous[m - 1];
}

template <int N>
DtwDistance dtwDistance(const Path<N>& reference, const Path<N>& query) {
  requireNonEmpty<N>(reference, "dtwDistance", "reference");
  requireNonEmpty<N>(query, "dtwDistance", "query");
  const std::size_t m = query.size();
  std::vector<double> previous(m), current(m);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const double d = (reference[i] - query[j]).norm();
      double best;
      if (i == 0 && j == 0) {
        best = 0.0;
      } else if (i == 0) {
        best = current[j - 1];
      } else if (j == 0) {
        best = previous[0];
      } else {
        best = std::min({previous[j], previous[j - 1], current[j - 1]});
      }
      current[j] = d + best;
    }
    std::swap(previous, current);
  }
  const double sum = previous[m - 1];
  return {sum, sum / static_cast<double>(reference.size())};
}

double sweptErrorArea(const Path<2>& a, const Path<2>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw InvalidArgument("sweptErrorArea: paths must have the same, non-zero number of points, got " +
                          std::to_string(a.size()) + " and " + std::to_string(b.size()));
  }
  double area = 0.0;
  for (std::size_t t = 0; t + 1 < a.size(); ++t) {
    const engine::WorldPoint<2> corner[4] = {a[t], a[t + 1], b[t + 1], b[t]};
    double twiceSigned = 0.0;
    for (int k = 0; k < 4; ++k) {
      const engine::WorldPoint<2>& p = corner[k];
      const engine::WorldPoint<2>& q = corner[(k + 1) % 4];
      twiceSigned += p[0] * q[1] - q[0] * p[1];
    }
    area += std::abs(twiceSigned) / 2.0;
  }
  return area;
}

namespace {

// max over p in from of the distance from p to its nearest point in to. Uses the
// same norm() as discreteFrechet so that Fréchet >= Hausdorff holds bit for bit.
template <int N>
double directedHausdorff(const Path<N>& from, const Path<N>& to) {
  double worst = 0.0;
  for (const engine::WorldPoint<N>& p : from) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const engine::WorldPoint<N>& q : to) nearest = std::min(nearest, (p - q).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace

template <int N>
double hausdorffDistance(const Path<N>& a, const Path<N>& b) {
  requireNonEmpty<N>(a, "hausdorffDistance", "a");
  requireNonEmpty<N>(b, "hausdorffDistance", "b");
  return std::max(directedHausdorff<N>(a, b), directedHausdorff<N>(b, a));
}

template double pathLength<2>(const Path<2>&);
template double pathLength<3>(const Path<3>&);
template double pathLength<4>(const Path<4>&);
template Path<2> resampleByArcLength<2>(const Path<2>&, std::size_t);
template Path<3> resampleByArcLength<3>(const Path<3>&, std::size_t);
template Path<4> resampleByArcLength<4>(const Path<4>&, std::size_t);
template double discreteFrechet<2>(const Path<2>&, const Path<2>&);
template double discreteFrechet<3>(const Path<3>&, const Path<3>&);
template double discreteFrechet<4>(const Path<4>&, const Path<4>&);
template DtwDistance dtwDistance<2>(const Path<2>&, const Path<2>&);
template DtwDistance dtwDistance<3>(const Path<3>&, const Path<3>&);
template DtwDistance dtwDistance<4>(const Path<4>&, const Path<4>&);
template double hausdorffDistance<2>(const Path<2>&, const Path<2>&);
template double hausdorffDistance<3>(const Path<3>&, const Path<3>&);
template double hausdorffDistance<4>(const Path<4>&, const Path<4>&);

}  // namespace eikon::fml
