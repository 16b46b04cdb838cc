#include "eikon/fml/ds_opt_protocol.hpp"

#include "eikon/engine/median.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/fml/shape_evaluation.hpp"
#include "eikon/fml/speed_profile.hpp"
#include "eikon/error.hpp"

#include <cmath>
#include <string>

namespace eikon::fml {

namespace {

// Every subsample-th sample of demonstrations [first, first + count), as ds-opt keeps them.
Experience<2> subsampled(const Experience<2>& all, int first, int count, int step, int startSample) {
  std::vector<Demonstration<2>> out;
  for (int d = first; d < first + count; ++d) {
    const Demonstration<2>& in = all.demonstrations()[static_cast<std::size_t>(d)];
    const std::string name = "demonstration " + std::to_string(d);
    if (in.times.empty()) throw InvalidArgument(name + " has no time stamps: its speed cannot be learned");
    if (in.velocities.empty()) throw InvalidArgument(name + " has no recorded velocities (LASA's 'vel')");
    Demonstration<2> s;
    for (std::size_t k = 0; k < in.points.size(); k += static_cast<std::size_t>(step)) {
      s.points.push_back(in.points[k]);
      s.times.push_back(in.times[k]);
      s.velocities.push_back(in.velocities[k]);
    }
    if (s.points.size() <= static_cast<std::size_t>(startSample)) {
      throw InvalidArgument(name + " has " + std::to_string(s.points.size()) + " samples after subsampling; the " +
                            "protocol starts its reproduction at sample " + std::to_string(startSample));
    }
    out.push_back(std::move(s));
  }
  return Experience<2>(std::move(out));
}

// f(x): the learned speed along the direction the model moves in from x.
engine::WorldPoint<2> velocityAt(const FmlModel<2>& model, const SpeedProfile<2>& speed, const engine::WorldPoint<2>& x) {
  return speed.speedAt(x) * model.descentDirection(x);
}

// RMSE and ė over every sample of @p set (ds-opt's rmse_error.m and edot_error.m).
void scoreVelocities(const FmlModel<2>& model, const SpeedProfile<2>& speed, const Experience<2>& set,
                     DsOptScores& out) {
  double rmse = 0, edot = 0;
  std::size_t n = 0;
  for (const Demonstration<2>& d : set.demonstrations()) {
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      const engine::WorldPoint<2> f = velocityAt(model, speed, d.points[k]);
      const engine::WorldPoint<2>& v = d.velocities[k];
      rmse += (f - v).norm() / std::sqrt(2.0);
      const double norms = f.norm() * v.norm();
      edot += norms > 0 ? std::abs(1.0 - f.dot(v) / norms) : 0.0;  // ds-opt counts NaN as 0
      ++n;
    }
  }
  out.samples = n;
  out.rmse = rmse / static_cast<double>(n);
  out.edot = edot / static_cast<double>(n);
}

// Reproductions from each demonstration's start sample, every dt, scored by the raw DTW sum.
void scoreReproductions(const FmlModel<2>& model, const SpeedProfile<2>& speed, const Experience<2>& set,
                        const DsOptProtocol& protocol, DsOptScores& out) {
  double sum = 0;
  for (const Demonstration<2>& d : set.demonstrations()) {
    const Reproduction<2> r = model.reproduce(d.points[static_cast<std::size_t>(protocol.startSample)]);
    Path<2> timed;
    for (const auto& [t, x] : speed.timeParametrise(r.path, protocol.dt, protocol.maxSamples)) timed.push_back(x);
    // Cut at maxSamples before its end: the simulation's step bound ran out first.
    const bool cut = !(timed.back() == r.path.back());
    out.truncated += cut ? 1 : 0;
    out.reached += r.reached() && !cut ? 1 : 0;
    out.dtwd.push_back(dtwDistance<2>(d.points, timed).sum);
    sum += out.dtwd.back();
    out.reproductions.push_back(std::move(timed));
  }
  out.dtwdMean = out.dtwd.empty() ? 0.0 : sum / static_cast<double>(out.dtwd.size());
}

}  // namespace

void checkDsOptProtocol(const DsOptProtocol& p) {
  engine::requireInRange(p.subsample, 1, 1000, "ds-opt subsample");
  engine::requireInRange(p.trainDemos, 1, 1000, "ds-opt training demonstrations");
  engine::requireInRange(p.testDemos, 0, 1000, "ds-opt test demonstrations");
  engine::requireInRange(p.startSample, 0, 1000000, "ds-opt start sample");
  engine::requireInRange(p.dt, 1e-6, 1.0, "ds-opt time step");
  engine::requireInRange(p.maxSamples, std::int64_t{2}, SpeedProfile<2>::maxSamples, "ds-opt samples per reproduction");
  checkRepetitions(p.reps, "ds-opt repetitions");
}

DsOptEvaluation evaluateDsOpt(const Experience<2>& experience, const WorkspaceSpec<2>& spec,
                              const LearnOptions& options, const DsOptProtocol& protocol) {
  checkDsOptProtocol(protocol);
  const std::size_t needed = static_cast<std::size_t>(protocol.trainDemos + protocol.testDemos);
  if (experience.size() < needed) {
    throw InvalidArgument("the ds-opt protocol needs " + std::to_string(needed) + " demonstrations (" +
                          std::to_string(protocol.trainDemos) + " to learn, " + std::to_string(protocol.testDemos) +
                          " held out), got " + std::to_string(experience.size()));
  }
  Experience<2> train = subsampled(experience, 0, protocol.trainDemos, protocol.subsample, protocol.startSample);
  std::optional<Experience<2>> test;
  if (protocol.testDemos > 0) {
    test = subsampled(experience, protocol.trainDemos, protocol.testDemos, protocol.subsample, protocol.startSample);
  }
  // The grid covers every demonstration used, held-out ones included: their starts must lie on it.
  auto bounds = train.bounds();
  if (test) {
    const auto [lo, hi] = test->bounds();
    bounds.first = bounds.first.cwiseMin(lo);
    bounds.second = bounds.second.cwiseMax(hi);
  }
  const engine::GridGeometry<2> grid = makeWorkspace<2>(bounds, spec);
  std::vector<double> learnTimes;
  std::optional<FmlModel<2>> model;
  LearnOptions full = options;
  full.fullArrival = true;  // f(x) takes a descent step at every sample: on T, not a wave each
  for (int r = 0; r < protocol.reps; ++r) {
    model.emplace(FmlModel<2>::learn(train, grid, full));
    learnTimes.push_back(model->report().seconds);
  }
  DsOptEvaluation e(std::move(*model), std::move(train), std::move(test));
  e.learnSeconds = engine::median(std::move(learnTimes));
  const SpeedProfile<2> speed = SpeedProfile<2>::fromExperience(e.trainDemos, grid);
  scoreVelocities(e.model, speed, e.trainDemos, e.train);
  scoreReproductions(e.model, speed, e.trainDemos, protocol, e.train);
  if (e.testDemos) {
    scoreVelocities(e.model, speed, *e.testDemos, e.test);
    scoreReproductions(e.model, speed, *e.testDemos, protocol, e.test);
  }
  return e;
}

}  // namespace eikon::fml
