#include "eikon/engine/dense_grid.hpp"
#include "eikon/solvers/local_update.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace eikon;
using solvers::UpwindTerm;

TEST_CASE("The upwind quadratic has the closed-form solutions of one and two equal terms", "[solvers][update]") {
  UpwindTerm one[1] = {{3.0, 1.0 / (0.5 * 0.5)}};
  CHECK(solvers::solveUpwind(one, 1, 1.0 / (2.0 * 2.0)) == Approx(3.0 + 0.5 / 2.0));
  // Two equal neighbours, h = 1, F = 1: t = v + 1/sqrt(2).
  UpwindTerm two[2] = {{1.0, 1.0}, {1.0, 1.0}};
  CHECK(solvers::solveUpwind(two, 2, 1.0) == Approx(1.0 + std::sqrt(0.5)));
  UpwindTerm none[1] = {{0.0, 1.0}};
  CHECK(std::isinf(solvers::solveUpwind(none, 0, 1.0)));
}

TEST_CASE("A neighbour that is not upwind of the solution is dropped", "[solvers][update]") {
  // v1 - v0 = 2 > h/F = 1: the 1-D solution 0 + 1 does not reach v1, so v1 must not count.
  UpwindTerm terms[2] = {{2.0, 1.0}, {0.0, 1.0}};
  CHECK(solvers::solveUpwind(terms, 2, 1.0) == Approx(1.0));
}

TEST_CASE("The upwind solution satisfies the quadratic over exactly the terms below it", "[solvers][update]") {
  // For random term sets, the result t must satisfy sum_{v_k < t} c_k (t - v_k)^2 = rhs
  // and every dropped term must have v_k >= t: the defining property of the
  // Godunov update, whichever order the terms come in.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> value(0.0, 3.0);
  std::uniform_real_distribution<double> h(0.2, 2.0);
  std::uniform_real_distribution<double> f(0.1, 10.0);
  std::uniform_int_distribution<int> count(1, 4);
  for (int trial = 0; trial < 20000; ++trial) {
    UpwindTerm terms[4];
    const int n = count(rng);
    for (int k = 0; k < n; ++k) {
      const double hk = h(rng);
      terms[k] = {value(rng), (trial % 3 == 0 ? 2.25 : 1.0) / (hk * hk)};
    }
    UpwindTerm copy[4];
    std::copy(terms, terms + n, copy);
    const double speed = f(rng);
    const double rhs = 1.0 / (speed * speed);
    const double t = solvers::solveUpwind(copy, n, rhs);
    double lhs = 0.0;
    for (int k = 0; k < n; ++k) {
      if (terms[k].value < t) {
        lhs += terms[k].coef * (t - terms[k].value) * (t - terms[k].value);
      }
    }
    INFO("trial " << trial << ", " << n << " terms, t = " << t);
    REQUIRE(lhs == Approx(rhs).epsilon(1e-9));
    double smallest = terms[0].value;
    for (int k = 1; k < n; ++k) smallest = std::min(smallest, terms[k].value);
    REQUIRE(t > smallest);
  }
}

TEST_CASE("upwindUpdate uses the smaller known neighbour per axis and honours borders", "[solvers][update]") {
  const engine::GridGeometry<2> g({3, 3}, {1.0, 2.0});
  const engine::DenseLayout<2> layout(g);
  engine::DenseGrid2d t(g, 100.0);
  std::vector<bool> known(9, false);
  auto set = [&](engine::Coord<2> c, double v) {
    t.at(c) = v;
    known[layout.indexOf(c)] = true;
  };
  const std::array<double, 2> invH2{1.0, 0.25};
  auto value = [&](engine::Index j) { return t[j]; };
  auto isKnown = [&](engine::Index j) { return known[j]; };
  // Only the larger neighbour on axis 0 at first; then a smaller one on the other side.
  set({2, 1}, 5.0);
  const engine::Index centre = layout.indexOf({1, 1});
  CHECK(solvers::upwindUpdate(layout, centre, {1, 1}, 1.0, invH2, 1, value, isKnown) == Approx(6.0));
  set({0, 1}, 4.0);
  CHECK(solvers::upwindUpdate(layout, centre, {1, 1}, 1.0, invH2, 1, value, isKnown) == Approx(5.0));
  // Axis 1 has spacing 2: a neighbour at 4 alone gives 4 + 2/F.
  std::fill(known.begin(), known.end(), false);
  set({1, 0}, 4.0);
  CHECK(solvers::upwindUpdate(layout, centre, {1, 1}, 0.5, invH2, 1, value, isKnown) == Approx(8.0));
  // A corner cell has one neighbour per axis; nothing known gives +inf.
  std::fill(known.begin(), known.end(), false);
  CHECK(std::isinf(solvers::upwindUpdate(layout, 0, {0, 0}, 1.0, invH2, 1, value, isKnown)));
}

TEST_CASE("Second order applies where the second neighbour is known and no larger", "[solvers][update]") {
  const engine::GridGeometry<2> g({5, 1 + 4});
  const engine::DenseLayout<2> layout(g);
  engine::DenseGrid2d t(g, 0.0);
  std::vector<bool> known(25, false);
  const std::array<double, 2> invH2{1.0, 1.0};
  auto value = [&](engine::Index j) { return t[j]; };
  auto isKnown = [&](engine::Index j) { return known[j]; };
  // A plane wave T = x along axis 0: T(0) = 0, T(1) = 1; the update of x = 2 is
  // exact in both orders, but the second-order one uses (4 T1 - T2) / 3 + 2/3 = 2.
  t.at({0, 2}) = 0.0;
  t.at({1, 2}) = 1.0;
  known[layout.indexOf({0, 2})] = known[layout.indexOf({1, 2})] = true;
  const engine::Index c = layout.indexOf({2, 2});
  CHECK(solvers::upwindUpdate(layout, c, {2, 2}, 1.0, invH2, 2, value, isKnown) == Approx(2.0));
  // A curved profile T = x^2 / 4 sampled at 0, 1: T1 = 0.25. Second order solves
  // (3t - 4 T1 + T2) / 2 = 1 -> t = (2 + 1) / 3 = 1; first order gives 1.25.
  t.at({1, 2}) = 0.25;
  CHECK(solvers::upwindUpdate(layout, c, {2, 2}, 1.0, invH2, 2, value, isKnown) == Approx(1.0));
  CHECK(solvers::upwindUpdate(layout, c, {2, 2}, 1.0, invH2, 1, value, isKnown) == Approx(1.25));
  // A second neighbour larger than the first is not upwind: first order is used.
  t.at({0, 2}) = 0.5;
  CHECK(solvers::upwindUpdate(layout, c, {2, 2}, 1.0, invH2, 2, value, isKnown) == Approx(1.25));
}
