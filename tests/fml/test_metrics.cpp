#include "eikon/fml/metrics.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <random>

using namespace eikon;
using Catch::Matchers::Contains;
using P2 = engine::WorldPoint<2>;
using P3 = engine::WorldPoint<3>;
using P4 = engine::WorldPoint<4>;

namespace {

// Every expected value below is a closed form evaluated from the same inputs;
// the implementation differs from it only by rounding in a few hundred
// additions and square roots of O(1) values, i.e. ~1e-14 relative at worst.
constexpr double kTol = 1e-12;

template <int N>
fml::Path<N> translated(const fml::Path<N>& path, const engine::WorldPoint<N>& v) {
  fml::Path<N> out;
  for (const auto& p : path) out.push_back(p + v);
  return out;
}

// A wiggly curve whose points are not evenly spaced.
fml::Path<2> wiggle(std::size_t n) {
  fml::Path<2> out;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(n - 1);
    out.emplace_back(2.0 * s * s, std::sin(5.0 * s));
  }
  return out;
}

template <int N>
fml::Path<N> randomPath(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  fml::Path<N> out(n);
  for (auto& p : out) {
    for (int a = 0; a < N; ++a) p[a] = coordinate(rng);
  }
  return out;
}

// A circular arc in the first two coordinates, all others zero.
template <int N>
fml::Path<N> planarArc(std::size_t n) {
  fml::Path<N> out;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 2.0 * static_cast<double>(k) / static_cast<double>(n - 1);
    engine::WorldPoint<N> p = engine::WorldPoint<N>::Zero();
    p[0] = std::cos(angle);
    p[1] = std::sin(angle);
    out.push_back(p);
  }
  return out;
}

}  // namespace

TEST_CASE("metrics: pathLength sums segment lengths", "[fml][metrics]") {
  CHECK(fml::pathLength<2>({}) == 0.0);
  CHECK(fml::pathLength<2>({P2(3, 7)}) == 0.0);
  // Closed 3-4-5 triangle: perimeter 12, every segment length exact in binary.
  CHECK(fml::pathLength<2>({P2(0, 0), P2(3, 0), P2(3, 4), P2(0, 0)}) == 12.0);
  // A repeated point adds nothing.
  CHECK(fml::pathLength<2>({P2(0, 0), P2(3, 0), P2(3, 0), P2(3, 4)}) == 7.0);
  CHECK(fml::pathLength<3>({P3(0, 0, 0), P3(1, 2, 2), P3(1, 2, 5)}) == 6.0);
  CHECK(fml::pathLength<4>({P4(0, 0, 0, 0), P4(1, 1, 1, 1)}) == 2.0);
}

TEST_CASE("metrics: resampleByArcLength spaces points equally along a line with repeats", "[fml][metrics]") {
  // Uneven spacing and repeated (zero-length) segments, including at both ends.
  const fml::Path<2> line = {P2(0, 0),   P2(0, 0),   P2(0.1, 0), P2(0.1, 0),
                             P2(0.7, 0), P2(0.7, 0), P2(0.7, 0), P2(3, 0), P2(3, 0)};
  for (std::size_t count : {std::size_t{2}, std::size_t{7}, std::size_t{100}}) {
    const fml::Path<2> out = fml::resampleByArcLength(line, count);
    REQUIRE(out.size() == count);
    CHECK(out.front() == line.front());
    CHECK(out.back() == line.back());
    const double step = 3.0 / static_cast<double>(count - 1);
    for (std::size_t k = 1; k < count; ++k) {
      CHECK((out[k] - out[k - 1]).norm() == Approx(step).epsilon(kTol));
      CHECK(out[k][1] == 0.0);
    }
    CHECK(fml::pathLength(out) == Approx(3.0).epsilon(kTol));
  }
}

TEST_CASE("metrics: resampleByArcLength preserves a slanted 3-D line and lands on corners", "[fml][metrics]") {
  const P3 from(1, -2, 0.5), to(4, 2, 12.5);  // length sqrt(9 + 16 + 144) = 13
  const fml::Path<3> line = {from, from + 0.05 * (to - from), from + 0.8 * (to - from), to};
  const fml::Path<3> out = fml::resampleByArcLength(line, 27);
  REQUIRE(out.size() == 27);
  CHECK(out.front() == from);
  CHECK(out.back() == to);
  CHECK(fml::pathLength(out) == Approx(13.0).epsilon(kTol));
  for (std::size_t k = 1; k < out.size(); ++k) {
    CHECK((out[k] - out[k - 1]).norm() == Approx(13.0 / 26.0).epsilon(kTol));
  }

  // On an L of total length 2 with 5 points the step is 0.5, so the corner is a
  // sample and consecutive (chord) distances equal the arc-length step.
  const fml::Path<2> ell = {P2(0, 0), P2(1, 0), P2(1, 1)};
  const fml::Path<2> l5 = fml::resampleByArcLength(ell, 5);
  const fml::Path<2> expected = {P2(0, 0), P2(0.5, 0), P2(1, 0), P2(1, 0.5), P2(1, 1)};
  REQUIRE(l5.size() == 5);
  for (std::size_t k = 0; k < 5; ++k) CHECK((l5[k] - expected[k]).norm() <= kTol);
}

TEST_CASE("metrics: resampleByArcLength of a zero-length path repeats its point", "[fml][metrics]") {
  const fml::Path<4> single = {P4(1, 2, 3, 4)};
  const fml::Path<4> out = fml::resampleByArcLength(single, 5);
  REQUIRE(out.size() == 5);
  for (const auto& p : out) CHECK(p == single.front());

  const fml::Path<2> stuck = {P2(-1, 1), P2(-1, 1), P2(-1, 1)};
  const fml::Path<2> out2 = fml::resampleByArcLength(stuck, 3);
  REQUIRE(out2.size() == 3);
  for (const auto& p : out2) CHECK(p == P2(-1, 1));
}

TEST_CASE("metrics: discreteFrechet known values in 2-D", "[fml][metrics]") {
  const fml::Path<2> curve = wiggle(40);
  CHECK(fml::discreteFrechet(curve, curve) == 0.0);

  // Any coupling contains the pair of first points, at distance |v|; the
  // index-to-index coupling attains |v|. So the distance is exactly |v|.
  const P2 v(0.3, -0.4);
  CHECK(fml::discreteFrechet(curve, translated(curve, v)) == Approx(0.5).epsilon(kTol));

  // Hand-computed: (1,0) must pair with (0,1) or (2,1), both sqrt(2) away.
  const fml::Path<2> a = {P2(0, 0), P2(1, 0), P2(2, 0)};
  const fml::Path<2> b = {P2(0, 1), P2(2, 1)};
  CHECK(fml::discreteFrechet(a, b) == Approx(std::sqrt(2.0)).epsilon(kTol));
  CHECK(fml::discreteFrechet(b, a) == Approx(std::sqrt(2.0)).epsilon(kTol));

  // A single point against a path: every path point pairs with it.
  CHECK(fml::discreteFrechet<2>({P2(0, 0)}, a) == Approx(2.0).epsilon(kTol));
}

TEST_CASE("metrics: discreteFrechet of parallel segments sampled at different densities", "[fml][metrics]") {
  // Segments y=0 and y=h over x in [0,1], at x = k/6 and x = k/3. The continuous
  // Fréchet distance is h; the discrete one is larger because a point at
  // x = 1/6 (or 5/6) has no partner closer than 1/6 along x, and pairing every
  // dense point with its nearest sparse point is a valid monotone coupling:
  // exactly sqrt(h^2 + (1/6)^2).
  const double h = 0.5;
  fml::Path<2> dense, sparse;
  for (int k = 0; k <= 6; ++k) dense.emplace_back(k / 6.0, 0.0);
  for (int k = 0; k <= 3; ++k) sparse.emplace_back(k / 3.0, h);
  const double expected = std::sqrt(h * h + 1.0 / 36.0);
  CHECK(fml::discreteFrechet(dense, sparse) == Approx(expected).epsilon(kTol));
  CHECK(fml::discreteFrechet(sparse, dense) == Approx(expected).epsilon(kTol));

  // When the sparse x's are a subset of the dense ones and the offset is zero
  // the gap alone remains.
  fml::Path<2> sparseOnLine;
  for (int k = 0; k <= 3; ++k) sparseOnLine.emplace_back(k / 3.0, 0.0);
  CHECK(fml::discreteFrechet(dense, sparseOnLine) == Approx(1.0 / 6.0).epsilon(kTol));

  // With both sampled identically the discrete distance is the offset.
  CHECK(fml::discreteFrechet(sparseOnLine, sparse) == Approx(h).epsilon(kTol));
}

TEST_CASE("metrics: discreteFrechet and dtwDistance in 3-D and 4-D", "[fml][metrics]") {
  // Translating a curve lying in the first two coordinates along an orthogonal
  // axis by d: every pair is at least d apart and index-aligned pairs exactly d,
  // so Fréchet = d and the DTW optimum is the diagonal, n * d.
  const double d = 0.75;
  {
    const fml::Path<3> arc = planarArc<3>(50);
    const fml::Path<3> lifted = translated(arc, P3(0, 0, d));
    CHECK(fml::discreteFrechet(arc, arc) == 0.0);
    CHECK(fml::discreteFrechet(arc, lifted) == Approx(d).epsilon(kTol));
    const fml::DtwDistance dtw = fml::dtwDistance(arc, lifted);
    CHECK(dtw.sum == Approx(50 * d).epsilon(kTol));
    CHECK(dtw.perPoint == Approx(d).epsilon(kTol));
    CHECK(fml::dtwDistance(arc, arc).sum == 0.0);
  }
  {
    const fml::Path<4> arc = planarArc<4>(33);
    const fml::Path<4> lifted = translated(arc, P4(0, 0, 0, d));
    CHECK(fml::discreteFrechet(arc, arc) == 0.0);
    CHECK(fml::discreteFrechet(arc, lifted) == Approx(d).epsilon(kTol));
    const fml::DtwDistance dtw = fml::dtwDistance(arc, lifted);
    CHECK(dtw.sum == Approx(33 * d).epsilon(kTol));
    CHECK(dtw.perPoint == Approx(d).epsilon(kTol));
    CHECK(fml::dtwDistance(arc, arc).sum == 0.0);
    // A general translate in 4-D: Fréchet is exactly |v| (first pair argument).
    CHECK(fml::discreteFrechet(arc, translated(arc, P4(0.1, -0.2, 0.2, 0.4))) == Approx(0.5).epsilon(kTol));
  }
}

TEST_CASE("metrics: Fréchet bounds Hausdorff, DTW is bounded by the diagonal alignment", "[fml][metrics]") {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 5 + static_cast<std::size_t>(trial) * 3;
    const std::size_t m = 3 + static_cast<std::size_t>(trial) * 5;
    {
      const fml::Path<2> a = randomPath<2>(rng, n), b = randomPath<2>(rng, m);
      // Every point takes part in the Fréchet coupling, so each lies within the
      // Fréchet distance of some point of the other path. The two are computed
      // from the same rounded point distances, so the bound holds exactly.
      CHECK(fml::discreteFrechet(a, b) >= fml::hausdorffDistance(a, b));
      CHECK(fml::discreteFrechet(a, b) == fml::discreteFrechet(b, a));
      CHECK(fml::hausdorffDistance(a, b) == fml::hausdorffDistance(b, a));
      CHECK(fml::dtwDistance(a, b).sum == Approx(fml::dtwDistance(b, a).sum).epsilon(kTol));
    }
    {
      const fml::Path<3> a = randomPath<3>(rng, n), b = randomPath<3>(rng, m);
      CHECK(fml::discreteFrechet(a, b) >= fml::hausdorffDistance(a, b));
    }
    {
      const fml::Path<4> a = randomPath<4>(rng, n), b = randomPath<4>(rng, n);
      CHECK(fml::discreteFrechet(a, b) >= fml::hausdorffDistance(a, b));
      // Index-to-index is one admissible warping path, so the optimum is no larger;
      // the slack covers summation order only.
      double diagonal = 0.0;
      for (std::size_t k = 0; k < n; ++k) diagonal += (a[k] - b[k]).norm();
      CHECK(fml::dtwDistance(a, b).sum <= diagonal * (1.0 + kTol));
      // Fréchet is the minimax over the same couplings, so it is at most the
      // largest index-aligned distance.
      double worst = 0.0;
      for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, (a[k] - b[k]).norm());
      CHECK(fml::discreteFrechet(a, b) <= worst);
    }
  }
}

TEST_CASE("metrics: hausdorffDistance known values", "[fml][metrics]") {
  const fml::Path<2> a = {P2(0, 0), P2(1, 0), P2(2, 0)};
  const fml::Path<2> b = {P2(0, 1), P2(2, 1)};
  // (1,0) is sqrt(2) from its nearest point of b; every point of b is 1 from a.
  CHECK(fml::hausdorffDistance(a, b) == Approx(std::sqrt(2.0)).epsilon(kTol));
  CHECK(fml::hausdorffDistance(a, a) == 0.0);
  // Order is ignored: a reversed path is at Hausdorff distance 0 but Fréchet 2.
  const fml::Path<2> reversed = {P2(2, 0), P2(1, 0), P2(0, 0)};
  CHECK(fml::hausdorffDistance(a, reversed) == 0.0);
  CHECK(fml::discreteFrechet(a, reversed) == Approx(2.0).epsilon(kTol));
}

TEST_CASE("metrics: dtwDistance known values and normalisations", "[fml][metrics]") {
  const fml::Path<2> curve = wiggle(30);
  const fml::DtwDistance same = fml::dtwDistance(curve, curve);
  CHECK(same.sum == 0.0);
  CHECK(same.perPoint == 0.0);

  // A line along x (uneven samples) translated by (0, d): every cell costs at
  // least d, diagonal cells exactly d, and a warping path visits at least n cells.
  const double d = 0.25;
  const fml::Path<2> line = {P2(0, 0), P2(0.1, 0), P2(0.5, 0), P2(0.6, 0), P2(2, 0)};
  const fml::DtwDistance shifted = fml::dtwDistance(line, translated(line, P2(0, d)));
  CHECK(shifted.sum == Approx(5 * d).epsilon(kTol));
  CHECK(shifted.perPoint == Approx(shifted.sum / 5.0).epsilon(kTol));

  // Hand-computed 3x2 table: D(1,1)=1, D(2,1)=1+sqrt2, D(2,2)=sqrt2+1,
  // D(3,1)=sqrt5+1+sqrt2, D(3,2)=1+min(1+sqrt2, D(3,1), 1+sqrt2) = 2+sqrt2.
  const fml::Path<2> a = {P2(0, 0), P2(1, 0), P2(2, 0)};
  const fml::Path<2> b = {P2(0, 1), P2(2, 1)};
  const fml::DtwDistance ab = fml::dtwDistance(a, b);
  CHECK(ab.sum == Approx(2.0 + std::sqrt(2.0)).epsilon(kTol));
  CHECK(ab.perPoint == Approx((2.0 + std::sqrt(2.0)) / 3.0).epsilon(kTol));
  // The sum is symmetric; perPoint divides by the reference's size.
  const fml::DtwDistance ba = fml::dtwDistance(b, a);
  CHECK(ba.sum == Approx(ab.sum).epsilon(kTol));
  CHECK(ba.perPoint == Approx(ab.sum / 2.0).epsilon(kTol));

  // One reference point: every query point is matched to it.
  const fml::DtwDistance one = fml::dtwDistance<2>({P2(0, 0)}, a);
  CHECK(one.sum == Approx(3.0).epsilon(kTol));
  CHECK(one.perPoint == Approx(3.0).epsilon(kTol));
}

TEST_CASE("metrics: sweptErrorArea known values", "[fml][metrics]") {
  // A straight x-segment of length L (uneven samples) and its translate by
  // (0, d): the quadrilaterals are rectangles tiling an L-by-d strip.
  const double L = 3.0, d = 0.5;
  const fml::Path<2> line = {P2(0, 0), P2(0.2, 0), P2(1.7, 0), P2(2.0, 0), P2(L, 0)};
  const fml::Path<2> above = translated(line, P2(0, d));
  CHECK(fml::sweptErrorArea(line, above) == Approx(L * d).epsilon(kTol));
  CHECK(fml::sweptErrorArea(above, line) == Approx(L * d).epsilon(kTol));
  CHECK(fml::sweptErrorArea(line, line) == 0.0);
  CHECK(fml::sweptErrorArea({P2(0, 0)}, {P2(5, 5)}) == 0.0);

  // A trapezoid (parallel sides 1 and 2, width 2: area 3) then a 1x2 rectangle.
  const fml::Path<2> a = {P2(0, 0), P2(2, 0), P2(3, 0)};
  const fml::Path<2> b = {P2(0, 1), P2(2, 2), P2(3, 2)};
  CHECK(fml::sweptErrorArea(a, b) == Approx(5.0).epsilon(kTol));

  // polyarea convention: when b crosses a within a step, the shoelace sum
  // subtracts the two lobes. Here both lobes are 1/4, so the step contributes 0.
  CHECK(fml::sweptErrorArea({P2(0, 0), P2(1, 0)}, {P2(0, 1), P2(1, -1)}) == 0.0);
}

TEST_CASE("metrics: invalid input throws InvalidArgument naming the problem", "[fml][metrics][errors]") {
  const fml::Path<2> empty;
  const fml::Path<2> some = {P2(0, 0), P2(1, 0)};

  REQUIRE_THROWS_AS(fml::resampleByArcLength(empty, 5), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::resampleByArcLength(empty, 5), Contains("resampleByArcLength: path is empty"));
  REQUIRE_THROWS_AS(fml::resampleByArcLength(some, 1), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::resampleByArcLength(some, 1), Contains("count must be at least 2, got 1"));
  REQUIRE_THROWS_WITH(fml::resampleByArcLength(some, 0), Contains("count must be at least 2, got 0"));

  REQUIRE_THROWS_AS(fml::discreteFrechet(empty, some), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::discreteFrechet(empty, some), Contains("discreteFrechet: path a is empty"));
  REQUIRE_THROWS_AS(fml::discreteFrechet(some, empty), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::discreteFrechet(some, empty), Contains("discreteFrechet: path b is empty"));

  REQUIRE_THROWS_AS(fml::dtwDistance(empty, some), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::dtwDistance(empty, some), Contains("dtwDistance: path reference is empty"));
  REQUIRE_THROWS_AS(fml::dtwDistance(some, empty), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::dtwDistance(some, empty), Contains("dtwDistance: path query is empty"));

  REQUIRE_THROWS_AS(fml::hausdorffDistance(empty, some), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::hausdorffDistance(empty, some), Contains("hausdorffDistance: path a is empty"));
  REQUIRE_THROWS_AS(fml::hausdorffDistance(some, empty), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::hausdorffDistance(some, empty), Contains("hausdorffDistance: path b is empty"));

  const fml::Path<2> three = {P2(0, 0), P2(1, 0), P2(2, 0)};
  REQUIRE_THROWS_AS(fml::sweptErrorArea(some, three), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::sweptErrorArea(some, three), Contains("sweptErrorArea") && Contains("got 2 and 3"));
  REQUIRE_THROWS_AS(fml::sweptErrorArea(empty, empty), InvalidArgument);
  REQUIRE_THROWS_WITH(fml::sweptErrorArea(empty, empty), Contains("non-zero number of points, got 0 and 0"));

  // The 3-D and 4-D instantiations validate the same way.
  REQUIRE_THROWS_AS(fml::discreteFrechet<3>({}, {P3(0, 0, 0)}), InvalidArgument);
  REQUIRE_THROWS_AS(fml::dtwDistance<4>({P4(0, 0, 0, 0)}, {}), InvalidArgument);
  REQUIRE_THROWS_AS(fml::resampleByArcLength<4>({}, 3), InvalidArgument);
}
