#include "eikon/fml/experience.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace eikon;
using Catch::Matchers::Contains;
using P2 = engine::WorldPoint<2>;

TEST_CASE("The goal is the centroid of the demonstrations' final points", "[fml][experience]") {
  fml::Experience<2> e({{{P2(0, 0), P2(1, 1), P2(2, 0)}, {}, {}},
                        {{P2(5, 5), P2(4, 2)}, {0.0, 0.5}, {}},
                        {{P2(-1, 3), P2(0, 1)}, {}, {}}});
  CHECK(e.size() == 3);
  const P2 goal = e.goal();
  CHECK(goal[0] == Approx((2.0 + 4.0 + 0.0) / 3.0));
  CHECK(goal[1] == Approx((0.0 + 2.0 + 1.0) / 3.0));
  const auto [lo, hi] = e.bounds();
  CHECK(lo == P2(-1, 0));
  CHECK(hi == P2(5, 5));
}

TEST_CASE("Empty or malformed demonstrations are rejected by name", "[fml][experience][errors]") {
  CHECK_THROWS_WITH(fml::Experience<2>({}), Contains("no demonstrations"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0)}, {}, {}}, {{}, {}, {}}}), Contains("demonstration 1 has no points"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0), P2(std::nan(""), 0)}, {}, {}}}),
                    Contains("demonstration 0, point 1, coordinate 0 is nan; it must lie in [-1e+100, 1e+100]"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {0.0}, {}}}), Contains("2 points but 1 time stamps"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {1.0, 0.5}, {}}}),
                    Contains("time stamp 1 goes back in time"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {}, {P2(1, 0)}}}),
                    Contains("demonstration 0 has 2 points but 1 velocities"));
  CHECK_THROWS_WITH(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {}, {P2(1, 0), P2(0, std::nan(""))}}}),
                    Contains("demonstration 0, velocity 1, component 1 is nan; it must lie in [-1e+100, 1e+100]"));
  CHECK(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {}, {P2(1, 0), P2(0, 0)}}}).hasVelocities());
  CHECK_FALSE(fml::Experience<2>({{{P2(0, 0), P2(1, 0)}, {}, {P2(1, 0), P2(0, 0)}}, {{P2(0, 0)}, {}, {}}})
                  .hasVelocities());
}
