#include "eikon/fml/fm2.hpp"
#include "eikon/fml/speed_profile.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace eikon;

TEST_CASE("fm2: the path goes through the gap of a wall, keeping clear of it", "[fml][fm2]") {
  const engine::GridGeometry<2> g({80, 60});
  engine::DenseGrid<std::uint8_t, 2> map(g, 0);
  for (int j = 0; j < 60; ++j) {
    if (j < 40 || j > 50) {
      for (int i = 38; i <= 41; ++i) map.at({i, j}) = 1;
    }
  }
  engine::WorldPoint<2> start(10, 10), goal(70, 10);
  const auto plan = fml::planFm2<2>(map, start, goal);
  REQUIRE(plan.path.reached());
  REQUIRE(plan.path.path.back() == goal);
  double highest = 0, clearance = test::inf;
  for (const auto& p : plan.path.path) {
    REQUIRE(map.at(g.nearestCellOf(p)) == 0);
    if (p[0] > 37 && p[0] < 42) {
      highest = std::max(highest, p[1]);
      clearance = std::min({clearance, p[1] - 39.5, 50.5 - p[1]});
    }
  }
  REQUIRE(highest > 39.5);  // it crossed the wall's line inside the gap
  REQUIRE(clearance > 2.0);  // near the middle of the 11-cell gap, not hugging a side
  // Longer than the straight line, shorter than a generous detour bound.
  REQUIRE(plan.path.length > (goal - start).norm());
  REQUIRE(plan.path.length < 3 * (goal - start).norm());
  // Saturation: far from the wall the velocity is 1; in the wall it is 0.
  REQUIRE(plan.velocity.at({5, 55}) == 1.0);
  REQUIRE(plan.velocity.at({39, 5}) == 0.0);
  engine::DenseGrid<std::uint8_t, 2> blocked = map;
  blocked.at({70, 10}) = 1;
  REQUIRE_THROWS_WITH(fml::planFm2<2>(blocked, start, goal), Catch::Contains("lies in an obstacle"));
  fml::Fm2Options bad;
  bad.sat = 0;
  REQUIRE_THROWS_WITH(fml::planFm2<2>(map, start, goal, bad), Catch::Contains("saturation"));
}

TEST_CASE("speed profile: a demonstration at constant speed gives duration = length / speed", "[fml][speed]") {
  const engine::GridGeometry<2> g({60, 20}, {0.5, 0.5});
  fml::Demonstration<2> demo;
  for (int k = 0; k <= 100; ++k) {
    demo.points.emplace_back(0.25 * k, 5.0);  // 0.25 per 0.1 s: speed 2.5
    demo.times.push_back(0.1 * k);
  }
  const fml::Experience<2> experience({demo});
  const auto profile = fml::SpeedProfile<2>::fromExperience(experience, g);
  REQUIRE(profile.speedAt(engine::WorldPoint<2>(10, 5)) == Approx(2.5));
  REQUIRE(profile.speedAt(engine::WorldPoint<2>(10, 9)) == Approx(2.5));  // nearest sampled cell
  const std::vector<engine::WorldPoint<2>> path{{0, 5}, {20, 5}};
  const auto samples = profile.timeParametrise(path, 0.5);
  REQUIRE(samples.back().first == Approx(20 / 2.5));
  REQUIRE(samples.back().second == path.back());
  for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
    REQUIRE(samples[k].first - samples[k - 1].first == Approx(0.5));
    REQUIRE((samples[k].second - samples[k - 1].second).norm() == Approx(0.5 * 2.5));
  }
  REQUIRE_THROWS_WITH(profile.timeParametrise(path, 0.0), Catch::Contains("dt must be finite and positive"));
  fml::Demonstration<2> untimed;
  untimed.points = demo.points;
  REQUIRE_THROWS_WITH(fml::SpeedProfile<2>::fromExperience(fml::Experience<2>({untimed}), g),
                      Catch::Contains("no time stamps"));
}
