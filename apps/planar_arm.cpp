#include "planar_arm.hpp"

#include "eikon/error.hpp"
#include "eikon/fml/split_mix.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

namespace eikon::apps {

namespace {

double segmentPointDistance(const PlanarArm::Point& a, const PlanarArm::Point& b, double px, double py) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - a[0]) * dx + (py - a[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a[0] + t * dx - px, a[1] + t * dy - py);
}

}  // namespace

PlanarArm::PlanarArm(std::array<double, 4> lengths, std::vector<Disc> obstacles)
    : lengths_(lengths), obstacles_(std::move(obstacles)) {
  for (double l : lengths_) {
    if (!(l > 0)) throw InvalidArgument("arm link lengths must be positive");
  }
}

std::array<PlanarArm::Point, 5> PlanarArm::joints(const Joints& q) const {
  std::array<Point, 5> p{};
  double theta = 0;
  for (int k = 0; k < 4; ++k) {
    theta += q[k];
    p[k + 1] = {p[k][0] + lengths_[k] * std::cos(theta), p[k][1] + lengths_[k] * std::sin(theta)};
  }
  return p;
}

bool PlanarArm::collides(const Joints& q, double margin) const {
  const auto p = joints(q);
  for (const Disc& d : obstacles_) {
    for (int k = 0; k < 4; ++k) {
      if (segmentPointDistance(p[k], p[k + 1], d.x, d.y) < d.r + margin) return true;
    }
  }
  return false;
}

PlanarArm::Joints PlanarArm::lower() { return Joints(-std::numbers::pi, -2.6, -2.6, -2.6); }
PlanarArm::Joints PlanarArm::upper() { return Joints(std::numbers::pi, 2.6, 2.6, 2.6); }

PlanarArm::Joints PlanarArm::solveIk(const Point& target, Joints q, int iterations) const {
  const Joints relaxed(0.0, 0.6, 0.6, 0.3);
  for (int it = 0; it < iterations; ++it) {
    const auto p = joints(q);
    const Eigen::Vector2d err(target[0] - p[4][0], target[1] - p[4][1]);
    if (err.norm() < 1e-7) break;
    Eigen::Matrix<double, 2, 4> jac;
    for (int k = 0; k < 4; ++k) {
      // d(end)/d(q_k) = z × (end − joint_k)
      jac(0, k) = -(p[4][1] - p[k][1]);
      jac(1, k) = p[4][0] - p[k][0];
    }
    const double lambda = 0.05;
    const Eigen::Matrix2d jjt = jac * jac.transpose() + lambda * lambda * Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> pinv = jac.transpose() * jjt.inverse();
    const Eigen::Matrix4d nullspace = Eigen::Matrix4d::Identity() - pinv * jac;
    Eigen::Vector4d dq = pinv * err + 0.1 * nullspace * (Eigen::Vector4d(relaxed) - Eigen::Vector4d(q));
    const double step = dq.norm();
    if (step > 0.2) dq *= 0.2 / step;
    q += Joints(dq);
    for (int k = 0; k < 4; ++k) q[k] = std::clamp(q[k], lower()[k], upper()[k]);
  }
  return q;
}

std::vector<PlanarArm::Joints> PlanarArm::reach(const Joints& q0, const Point& via, const Joints& qGoal,
                                                int samples) const {
  const Point a = endEffector(q0), c = endEffector(qGoal);
  std::vector<Joints> path;
  Joints q = q0;
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const double e = 0.5 - 0.5 * std::cos(std::numbers::pi * s);  // slow at both ends
    const Point target{(1 - e) * (1 - e) * a[0] + 2 * (1 - e) * e * via[0] + e * e * c[0],
                       (1 - e) * (1 - e) * a[1] + 2 * (1 - e) * e * via[1] + e * e * c[1]};
    q = solveIk(target, q, 30);
    path.push_back(q);
  }
  // Blend into the common goal configuration over the last third.
  const Joints offset = qGoal - path.back();
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const double w = s < 2.0 / 3.0 ? 0.0 : std::pow((s - 2.0 / 3.0) * 3.0, 2);
    path[static_cast<std::size_t>(k)] += w * offset;
  }
  path.back() = qGoal;
  return path;
}

double wrapAngle(double angle) {
  double a = std::fmod(angle + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}

ArmScene makeArmScene(int count, std::uint64_t seed, double rotation) {
  if (count < 1) throw InvalidArgument("the arm example needs at least one demonstration");
  // Two discs beside the demonstrated motion: new starts elsewhere must go around them.
  PlanarArm arm({0.35, 0.3, 0.2, 0.15}, {{0.78, 0.52, 0.1}, {-0.5, -0.42, 0.12}});
  fml::SplitMix64 rnd(seed);
  const PlanarArm::Joints goalSeed(1.9, 0.7, 0.6, 0.3);
  const PlanarArm::Joints goal = arm.solveIk({-0.35, 0.6}, goalSeed);
  std::vector<fml::Demonstration<4>> demos;
  int attempts = 0;
  while (static_cast<int>(demos.size()) < count) {
    if (++attempts > 50 * count) throw Error("could not generate collision-free arm demonstrations");
    // Starts below-right of the base, reaching up and left past the discs.
    const PlanarArm::Joints q0 = arm.solveIk({0.6 + 0.05 * rnd.symmetric(), -0.35 + 0.05 * rnd.symmetric()},
                                             PlanarArm::Joints(-0.7, 0.5, 0.4, 0.2));
    const PlanarArm::Point via{0.5 + 0.05 * rnd.symmetric(), 0.4 + 0.05 * rnd.symmetric()};
    auto path = arm.reach(q0, via, goal, 300);
    // Smooth noise, none at the ends.
    std::array<double, 4> amp;
    for (double& x : amp) x = 0.04 * rnd.symmetric();
    fml::Demonstration<4> demo;
    bool free = true;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(path.size() - 1);
      for (int a = 0; a < 4; ++a) path[k][a] += amp[static_cast<std::size_t>(a)] * std::sin(std::numbers::pi * s) * std::sin(2 * std::numbers::pi * s);
      free = free && !arm.collides(path[k], 0.02);
      demo.points.push_back(path[k]);
      demo.times.push_back(0.01 * static_cast<double>(k));
    }
    if (free) demos.push_back(std::move(demo));
  }
  if (rotation == 0.0) return ArmScene{std::move(arm), goal, fml::Experience<4>(std::move(demos))};
  // Turning the world about the base turns the first joint and nothing else.
  const double c = std::cos(rotation), sn = std::sin(rotation);
  std::vector<Disc> discs = arm.obstacles();
  for (Disc& d : discs) d = {c * d.x - sn * d.y, sn * d.x + c * d.y, d.r};
  auto turn = [&](PlanarArm::Joints q) {
    q[0] = wrapAngle(q[0] + rotation);
    return q;
  };
  for (auto& demo : demos) {
    for (auto& q : demo.points) q = turn(q);
  }
  return ArmScene{PlanarArm(arm.lengths(), std::move(discs)), turn(goal), fml::Experience<4>(std::move(demos))};
}

}  // namespace eikon::apps
