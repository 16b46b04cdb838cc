// The planar arm of `eikon arm`.

#include "planar_arm.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace eikon;

TEST_CASE("planar arm: kinematics, collisions and generated demonstrations", "[apps][arm]") {
  const apps::PlanarArm arm({0.4, 0.3, 0.2, 0.1}, {{0.5, 0.5, 0.1}});
  // Stretched along x: the end effector at the sum of the lengths.
  const auto p = arm.joints(apps::PlanarArm::Joints(0, 0, 0, 0));
  REQUIRE(p[4][0] == Approx(1.0));
  REQUIRE(p[4][1] == Approx(0.0).margin(1e-15));
  // A right angle at the first joint: straight up.
  REQUIRE(arm.endEffector(apps::PlanarArm::Joints(std::numbers::pi / 2, 0, 0, 0))[1] == Approx(1.0));
  REQUIRE_FALSE(arm.collides(apps::PlanarArm::Joints(0, 0, 0, 0)));
  REQUIRE(arm.collides(apps::PlanarArm::Joints(std::numbers::pi / 4, 0, 0, 0)));  // the diagonal passes (0.5, 0.5)
  REQUIRE(arm.collides(apps::PlanarArm::Joints(0.6, 0, 0, 0), 0.2));           // near it, with a margin
  // IK reaches a reachable target to within 1 mm of a 1 m arm: damped least
  // squares with a posture pull trades exactness for smooth joint motion.
  const auto q = arm.solveIk({0.3, 0.6}, apps::PlanarArm::Joints(1.0, 0.5, 0.3, 0.1));
  const auto e = arm.endEffector(q);
  REQUIRE(std::hypot(e[0] - 0.3, e[1] - 0.6) < 1e-3);
  // The example's demonstrations: collision-free, ending exactly at the goal configuration.
  const auto scene = apps::makeArmScene(4, 3);
  REQUIRE(scene.demonstrations.size() == 4);
  for (const auto& d : scene.demonstrations.demonstrations()) {
    REQUIRE((d.points.back() - scene.goal).norm() == 0.0);
    for (const auto& c : d.points) REQUIRE_FALSE(scene.arm.collides(c));
  }
}
