#include "eikon/engine/distance_transform.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>
#include <random>

using namespace eikon;
using eikon::test::forEachCell;

namespace {

// Brute force: distance from every cell centre to the nearest marked centre.
template <int N>
double bruteForce(const engine::DenseGrid<std::uint8_t, N>& mask, const engine::Coord<N>& cell) {
  double best = test::inf;
  const auto& g = mask.geometry();
  forEachCell<N>(g, [&](engine::Index j, const engine::Coord<N>& c) {
    if (mask[j]) best = std::min(best, (g.worldOf(c) - g.worldOf(cell)).norm());
  });
  return best;
}

template <int N>
void checkAgainstBruteForce(const engine::GridGeometry<N>& g, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution marked(density);
  engine::DenseGrid<std::uint8_t, N> mask(g, 0);
  for (engine::Index i = 0; i < mask.size(); ++i) mask[i] = marked(rng) ? 1 : 0;
  const auto d = engine::distanceToMask(mask);
  double worst = 0;
  forEachCell<N>(g, [&](engine::Index i, const engine::Coord<N>& c) {
    const double exact = bruteForce<N>(mask, c);
    if (std::isinf(exact)) {
      REQUIRE(std::isinf(d[i]));
    } else {
      worst = std::max(worst, std::abs(d[i] - exact));
    }
  });
  // The transform is exact: only rounding separates it from the brute force.
  REQUIRE(worst < 1e-9);
}

}  // namespace

TEST_CASE("distance transform: exact Euclidean distances in 2-D to 4-D", "[engine][distance]") {
  checkAgainstBruteForce<2>(engine::GridGeometry<2>({23, 17}), 0.02, 1);
  checkAgainstBruteForce<2>(engine::GridGeometry<2>({31, 9}, {0.5, 1.7}), 0.05, 2);
  checkAgainstBruteForce<3>(engine::GridGeometry<3>({9, 11, 7}, {1.0, 0.3, 2.0}), 0.01, 3);
  checkAgainstBruteForce<4>(engine::GridGeometry<4>({5, 6, 4, 7}, {1.0, 0.7, 1.3, 0.9}), 0.01, 4);
}

TEST_CASE("distance transform: a single point gives the distance to it, no mark gives +inf", "[engine][distance]") {
  const engine::GridGeometry<2> g({40, 30}, {0.25, 0.25});
  engine::DenseGrid<std::uint8_t, 2> mask(g, 0);
  auto none = engine::distanceToMask(mask);
  for (double v : none.values()) REQUIRE(std::isinf(v));
  mask.at({7, 22}) = 1;
  const auto d = engine::distanceToMask(mask);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    REQUIRE(d[i] == Approx((g.worldOf(c) - g.worldOf({7, 22})).norm()).margin(1e-12));
  });
}

TEST_CASE("distance transform: a grid large enough to run in parallel is exact and thread-count independent",
          "[engine][distance]") {
  // 24 x 20 x 18 x 16 = 138240 cells: above the size where the lines are shared out.
  const engine::GridGeometry<4> g({24, 20, 18, 16}, {1.0, 0.8, 1.1, 0.6});
  std::mt19937 rng(17);
  std::bernoulli_distribution marked(0.0005);
  engine::DenseGrid<std::uint8_t, 4> mask(g, 0);
  for (engine::Index i = 0; i < mask.size(); ++i) mask[i] = marked(rng) ? 1 : 0;
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = engine::distanceToMask(mask);
  omp_set_num_threads(2);
  const auto two = engine::distanceToMask(mask);
  omp_set_num_threads(before);
  for (engine::Index i = 0; i < one.size(); ++i) REQUIRE(one[i] == two[i]);
  // The caller's thread count (a learn's threads option) rather than OpenMP's default: the same bits.
  for (const int threads : {1, 2, 3}) {
    const auto counted = engine::distanceToMask(mask, threads);
    engine::Index differing = 0;
    for (engine::Index i = 0; i < one.size(); ++i) differing += counted[i] == one[i] ? 0 : 1;
    INFO("threads " << threads);
    REQUIRE(differing == 0);
  }
  // Exact against brute force on a sample of cells.
  std::uniform_int_distribution<engine::Index> pick(0, mask.size() - 1);
  const engine::DenseLayout<4> layout(g);
  for (int k = 0; k < 200; ++k) {
    const engine::Index i = pick(rng);
    REQUIRE(two[i] == Approx(bruteForce<4>(mask, layout.cellOf(i))).margin(1e-9));
  }
}

TEST_CASE("squared distance transform of any non-negative field: min over p of |x - p|² + f(p)", "[engine][distance]") {
  // Lines of 0 and +inf only take the two-scan path, the others the parabola
  // envelope: rows of each kind, and finite non-zero values.
  const engine::GridGeometry<2> g({13, 11}, {0.7, 1.3});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0.0, 4.0);
  std::bernoulli_distribution finite(0.2);
  engine::DenseGrid<double, 2> f(g, test::inf);
  for (engine::Index i = 0; i < f.size(); ++i) {
    const engine::Coord<2> c = f.layout().cellOf(i);
    if (c[0] == 3) f[i] = (c[1] % 4 == 0) ? 0.0 : test::inf;  // a binary line
    else if (c[0] != 8 && finite(rng)) f[i] = value(rng);      // row 8 stays all +inf
  }
  const engine::DenseGrid<double, 2> input = f;
  engine::squaredDistanceTransform(f);
  forEachCell<2>(g, [&](engine::Index i, const engine::Coord<2>& c) {
    double best = test::inf;
    forEachCell<2>(g, [&](engine::Index j, const engine::Coord<2>& p) {
      best = std::min(best, (g.worldOf(c) - g.worldOf(p)).squaredNorm() + input[j]);
    });
    REQUIRE(f[i] == Approx(best).margin(1e-9));
  });
}
