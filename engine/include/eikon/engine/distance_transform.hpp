#pragma once
/// @file
/// @brief Exact Euclidean distance transform of an N-D dense grid.
///
/// Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions",
/// Theory of Computing 8, 2012: the squared Euclidean distance transform is
/// separable, and its 1-D form is the lower envelope of parabolas, computed in
/// linear time. Applied axis by axis it is exact (not an approximation such as
/// a chamfer or fast-marching distance) and costs O(N · cells) whatever the
/// distances involved, so dilating by a ball of radius r costs the same for
/// every r.

#include "eikon/engine/covering_box.hpp"
#include "eikon/engine/dense_grid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace eikon::engine {

namespace detail {

/// One line: out[q] = min_p (w²(q−p)² + in[p]) over the finite in[p].
/// v, z are scratch of at least n and n+1 entries.
inline void parabolaEnvelope(const double* in, double* out, Index n, double w2, Index* v, double* z) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Index k = -1;
  for (Index q = 0; q < n; ++q) {
    if (!(in[q] < inf)) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    double s = 0.0;
    for (;;) {
      const Index p = v[k];
      s = ((in[q] + w2 * static_cast<double>(q) * static_cast<double>(q)) -
           (in[p] + w2 * static_cast<double>(p) * static_cast<double>(p))) /
          (2.0 * w2 * static_cast<double>(q - p));
      if (s > z[k]) break;  // z[0] = -inf ends the loop at k = 0 at the latest
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (k < 0) {
    for (Index q = 0; q < n; ++q) out[q] = inf;
    return;
  }
  Index j = 0;
  for (Index q = 0; q < n; ++q) {
    while (z[j + 1] < static_cast<double>(q)) ++j;
    const double d = static_cast<double>(q - v[j]);
    out[q] = w2 * d * d + in[v[j]];
  }
}

/// One line whose values are all 0 or +inf (the first axis of a mask's
/// transform): out[q] = w²·d² with d the distance to the nearest 0, +inf if
/// none. Two scans, no division: the same values as parabolaEnvelope.
inline void nearestZeroSquared(const double* in, double* out, Index n, double w2) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Index last = -1;
  for (Index q = 0; q < n; ++q) {
    if (in[q] == 0.0) last = q;
    out[q] = last < 0 ? inf : static_cast<double>(q - last);
  }
  Index next = -1;
  for (Index q = n - 1; q >= 0; --q) {
    if (in[q] == 0.0) next = q;
    const double d = next < 0 ? out[q] : std::min(out[q], static_cast<double>(next - q));
    out[q] = d < inf ? w2 * d * d : inf;
  }
}

}  // namespace detail

/// @brief Replaces f by its squared Euclidean distance transform, in world units:
/// f(x) := min over cells p of (|x − p|² + f(p)), distances between cell
/// centres with the geometry's per-axis spacing.
///
/// With f = 0 on a set S and +inf elsewhere the result is the squared distance
/// from every cell centre to the nearest centre in S (+inf everywhere if S is
/// empty). Values must be non-negative or +inf. Lines are independent, so the
/// result is the same for any thread count.
///
/// Along a periodic axis of f's geometry distances wrap: a line is
/// transformed as three copies end to end and the middle one kept, which is
/// exact (the nearest image of any cell lies within half a period, so inside
/// the three copies) and costs three times that axis' pass.
///
/// @param reach where only values up to reach² matter (a dilation by a
///        radius): a periodic line is extended by ceil(reach / h) + 1 cells
///        on each side instead of a whole copy, values above reach² become
///        +inf after each pass, and lines of +inf alone are skipped. Values
///        at most reach² are exact all the same (their nearest point lies
///        within reach along every axis, so each pass sees it, and every
///        partial sum on the way is at most reach²), the others are above
///        reach² or +inf (restricting the candidates only raises a minimum).
///        +inf: exact everywhere.
/// @param threads how many threads share the lines (the caller's thread
///        option, checked by it: solvers::checkThreads); 0 or less: OpenMP's
///        default (OMP_NUM_THREADS). Grids of up to 16384 cells run on one.
template <int N>
void squaredDistanceTransform(DenseGrid<double, N>& f, double reach = std::numeric_limits<double>::infinity(),
                              int threads = 0) {
  const auto& layout = f.layout();
  const auto& shape = layout.shape();
  const auto& strides = layout.strides();
  const Index total = layout.indexSpace();
  constexpr double inf = std::numeric_limits<double>::infinity();
  double* data = f.data();
  const int team = threads > 0 ? threads : omp_get_max_threads();
  for (int a = 0; a < N; ++a) {
    const Index n = shape[a];
    if (n == 1) continue;
    const Index stride = strides[a];
    const Index block = stride * n;  // index distance between consecutive lines' blocks
    const Index lines = total / n;
    const double w = f.geometry().spacing()[a];
    const double w2 = w * w;
    // Lines are independent, so threads share them out and the result does not
    // depend on how many there are. Small grids stay serial (thread start-up).
#pragma omp parallel if (total > (Index{1} << 14)) num_threads(team)
    {
      // A periodic line gets `margin` cells of its other end on each side.
      const double cellsOfReach = std::ceil(reach / w) + 1.0;
      const Index margin = !f.geometry().periodic(a) ? 0
                           : cellsOfReach < static_cast<double>(n) ? static_cast<Index>(cellsOfReach)
                                                                   : n;
      const Index length = n + 2 * margin;
      const double reach2 = reach * reach;  // +inf for an exact transform: nothing is cut
      std::vector<double> in(static_cast<std::size_t>(length)), out(in.size()), z(in.size() + 1);
      std::vector<Index> v(in.size());
#pragma omp for schedule(static)
      for (Index l = 0; l < lines; ++l) {
        double* line = data + (l / stride) * block + l % stride;
        // No division per cell: a line is read once and its ends copied for the wrap.
        bool binary = true;   // only 0 and +inf: the scans do
        bool finite = false;  // a line of +inf alone stays so: not written back
        for (Index q = 0; q < n; ++q) {
          const double value = line[q * stride];
          binary = binary && (value == 0.0 || value == inf);
          finite = finite || value < inf;
          in[static_cast<std::size_t>(margin + q)] = value;
        }
        if (!finite) continue;
        std::copy_n(in.begin() + n, margin, in.begin());                    // the line's last cells, before it
        std::copy_n(in.begin() + margin, margin, in.begin() + margin + n);  // its first cells, after it
        if (binary) {
          detail::nearestZeroSquared(in.data(), out.data(), length, w2);
        } else {
          detail::parabolaEnvelope(in.data(), out.data(), length, w2, v.data(), z.data());
        }
        // Beyond reach² a value only has to stay beyond it: +inf, so that later
        // passes find more lines of +inf alone to skip.
        for (Index q = 0; q < n; ++q) {
          const double d2 = out[static_cast<std::size_t>(margin + q)];
          line[q * stride] = d2 <= reach2 ? d2 : inf;
        }
      }
    }
  }
}

/// @brief Euclidean distance (world units) from every cell centre to the
/// nearest cell where @p mask is non-zero; +inf everywhere if there is none.
/// @p threads as in squaredDistanceTransform.
template <class MaskT, int N>
DenseGrid<double, N> distanceToMask(const DenseGrid<MaskT, N>& mask, int threads = 0) {
  DenseGrid<double, N> d(mask.layout(), std::numeric_limits<double>::infinity());
  const Index n = mask.size();
  for (Index i = 0; i < n; ++i) {
    if (mask[i] != MaskT{}) d[i] = 0.0;
  }
  squaredDistanceTransform(d, std::numeric_limits<double>::infinity(), threads);
  for (Index i = 0; i < n; ++i) d[i] = std::sqrt(d[i]);
  return d;
}

/// @brief Exact distances inside a box of any grid's cells: calls fn(index,
/// distance) for every cell c of @p layout with lo ≤ c ≤ hi whose distance
/// (world units) to the nearest cell of the box where marked(index) holds is
/// at most @p radius. Along a periodic axis, hi < lo is the arc from lo past
/// the last cell to hi (CoveringBox); a box that spans a periodic axis whole
/// wraps, and only then do distances in it wrap. The transform runs on a
/// dense copy of the box only, so a tiled grid pays for the box, not for the
/// whole grid. @p threads as in squaredDistanceTransform (fn is called from
/// the calling thread only).
template <class LayoutT, class MarkedT, class FnT>
void forEachDistanceInBox(const LayoutT& layout, const Coord<LayoutT::dims>& lo, const Coord<LayoutT::dims>& hi,
                          MarkedT&& marked, double radius, FnT&& fn, int threads = 0) {
  constexpr int n = LayoutT::dims;
  for (int a = 0; a < n; ++a) {
    if (hi[a] < lo[a] && !layout.geometry().periodic(a)) return;  // an empty box
  }
  // The box as a grid: a periodic axis it covers whole wraps in it too.
  const BoxFrame<n> frame(layout.geometry(), lo, hi);
  DenseGrid<double, n> d(frame.geometry(), std::numeric_limits<double>::infinity());
  const DenseLayout<n>& box = d.layout();
  const Index count = box.indexSpace();
  // Walk the box cell by cell: c is the grid cell of box index k.
  auto walk = [&](auto&& visit) {
    Coord<n> c = lo;
    for (Index k = 0; k < count; ++k) {
      visit(k, c);
      for (int a = n - 1; a >= 0; --a) {
        if (c[a] != hi[a]) {
          if (++c[a] == layout.shape()[a]) c[a] = 0;  // an arc past the axis' last cell
          break;
        }
        c[a] = lo[a];
      }
    }
  };
  walk([&](Index k, const Coord<n>& c) {
    if (marked(layout.indexOf(c))) d[k] = 0.0;
  });
  squaredDistanceTransform(d, radius, threads);
  const double r2 = radius * radius;
  walk([&](Index k, const Coord<n>& c) {
    if (d[k] <= r2) fn(layout.indexOf(c), std::sqrt(d[k]));
  });
}

/// @brief Calls fn(index, distance) for every cell of @p layout within
/// @p radius (world units) of a cell where marked(index) holds, with the exact
/// Euclidean distance, the short way round periodic axes; nothing if no
/// cell is marked. Costs a pass over the grid's cells plus a distance
/// transform of the marked cells' bounding box grown by the radius (along a
/// periodic axis the shortest arc holding them grown, CoveringBox). @p threads
/// as in squaredDistanceTransform.
template <class LayoutT, class MarkedT, class FnT>
void forEachCellNear(const LayoutT& layout, MarkedT&& marked, double radius, FnT&& fn, int threads = 0) {
  constexpr int n = LayoutT::dims;
  CoveringBox<n> cover(layout.geometry());
  layout.forEachIndex([&](Index i) {
    if (marked(i)) cover.add(layout.cellOf(i));
  });
  if (cover.empty()) return;
  Coord<n> grow;
  for (int a = 0; a < n; ++a) {
    const double cells = std::ceil(radius / layout.geometry().spacing()[a]);
    grow[a] = cells < 1e15 ? static_cast<Index>(cells) : layout.shape()[a];
  }
  Coord<n> lo, hi;
  cover.grown(grow, lo, hi);
  forEachDistanceInBox(layout, lo, hi, marked, radius, fn, threads);
}

}  // namespace eikon::engine
