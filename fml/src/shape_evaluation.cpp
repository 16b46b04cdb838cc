#include "eikon/fml/shape_evaluation.hpp"

#include "eikon/engine/median.hpp"
#include "eikon/engine/ranges.hpp"
#include "eikon/engine/stopwatch.hpp"
#include "eikon/error.hpp"

#include <algorithm>
#include <optional>

namespace eikon::fml {

namespace {


// 0 for no sample (a summary of nothing), else engine::median.
double median(std::vector<double> v) { return v.empty() ? 0.0 : engine::median(std::move(v)); }

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

template <class FnT>
double meanOf(const std::vector<DemoScore>& demos, FnT&& value) {
  double s = 0;
  for (const DemoScore& d : demos) s += value(d);
  return demos.empty() ? 0.0 : s / static_cast<double>(demos.size());
}

// The reproduction from the demonstration's start, scored against it.
DemoScore scoreDemo(const FmlModel<2>& model, const Path<2>& demo, const ShapeEvaluationOptions& protocol) {
  std::vector<double> times;
  Reproduction<2> rep;
  for (int r = 0; r < protocol.reps; ++r) {
    const engine::Stopwatch watch;
    rep = model.reproduce(demo.front());
    times.push_back(watch.seconds());
  }
  const auto a = resampleByArcLength<2>(demo, protocol.resampled);
  const auto b = resampleByArcLength<2>(rep.path, protocol.resampled);
  DemoScore s;
  s.reached = rep.reached();
  s.frechet = discreteFrechet<2>(a, b);
  s.dtw = dtwDistance<2>(a, b);
  s.sea = sweptErrorArea(a, b);
  s.finalDistance = rep.reached() ? rep.finalDistance : (rep.path.back() - model.goal()).norm();
  s.length = rep.length;
  s.steps = rep.steps;
  s.reproduceSeconds = median(times);
  s.path = std::move(rep.path);
  return s;
}

// Global stability: starts on a lattice over the whole grid, corners included.
std::size_t latticeReached(const FmlModel<2>& model, int lattice) {
  const auto& g = model.geometry();
  std::size_t reached = 0;
  for (int i = 0; i < lattice; ++i) {
    for (int j = 0; j < lattice; ++j) {
      const engine::Coord<2> c{(g.extent(0) - 1) * i / (lattice - 1), (g.extent(1) - 1) * j / (lattice - 1)};
      reached += model.reproduce(g.worldOf(c)).reached() ? 1 : 0;
    }
  }
  return reached;
}

}  // namespace

int checkRepetitions(int reps, std::string_view what) { return engine::requireInRange(reps, 1, 1000, what); }

int checkLattice(int lattice, std::string_view what) { return engine::requireInRange(lattice, 2, 1000, what); }

ShapeEvaluation evaluateShape(const Experience<2>& experience, const WorkspaceSpec<2>& spec,
                              const LearnOptions& options, const ShapeEvaluationOptions& protocol) {
  checkRepetitions(protocol.reps, "reps");
  checkLattice(protocol.lattice);
  if (protocol.resampled < 2) throw InvalidArgument("resampled must be at least 2 points");
  const auto g = makeWorkspace<2>(experience.bounds(), spec);
  std::vector<double> learnTimes;
  std::optional<FmlModel<2>> model;
  for (int r = 0; r < protocol.reps; ++r) {
    model.emplace(FmlModel<2>::learn(experience, g, options));
    learnTimes.push_back(model->report().seconds);
  }
  ShapeEvaluation e(std::move(*model));
  std::vector<double> reproduceTimes;
  for (const Demonstration<2>& d : experience.demonstrations()) {
    e.demos.push_back(scoreDemo(e.model, d.points, protocol));
    e.reached += e.demos.back().reached ? 1 : 0;
    reproduceTimes.push_back(e.demos.back().reproduceSeconds);
  }
  e.latticeStarts = static_cast<std::size_t>(protocol.lattice) * static_cast<std::size_t>(protocol.lattice);
  e.latticeReached = latticeReached(e.model, protocol.lattice);
  e.learnSeconds = median(learnTimes);
  e.reproduceSeconds = median(reproduceTimes);
  e.frechetMean = meanOf(e.demos, [](const DemoScore& d) { return d.frechet; });
  e.dtwSumMean = meanOf(e.demos, [](const DemoScore& d) { return d.dtw.sum; });
  e.dtwPerPointMean = meanOf(e.demos, [](const DemoScore& d) { return d.dtw.perPoint; });
  e.seaMean = meanOf(e.demos, [](const DemoScore& d) { return d.sea; });
  for (const DemoScore& d : e.demos) e.finalDistanceMax = std::max(e.finalDistanceMax, d.finalDistance);
  return e;
}

void EvaluationTotals::add(const ShapeEvaluation& e) {
  for (const DemoScore& d : e.demos) {
    frechet_.push_back(d.frechet);
    dtwSum_.push_back(d.dtw.sum);
    dtwPerPoint_.push_back(d.dtw.perPoint);
    sea_.push_back(d.sea);
    reproduce_.push_back(d.reproduceSeconds);
  }
  learn_.push_back(e.learnSeconds);
  counts_.shapes += 1;
  counts_.demos += e.demos.size();
  counts_.reached += e.reached;
  counts_.latticeStarts += e.latticeStarts;
  counts_.latticeReached += e.latticeReached;
}

EvaluationSummary EvaluationTotals::summary() const {
  EvaluationSummary s = counts_;
  s.frechetMean = mean(frechet_);
  s.dtwSumMean = mean(dtwSum_);
  s.dtwPerPointMean = mean(dtwPerPoint_);
  s.seaMean = mean(sea_);
  s.learnSecondsMean = mean(learn_);
  s.learnSecondsMedian = median(learn_);
  s.reproduceSecondsMean = mean(reproduce_);
  s.reproduceSecondsMedian = median(reproduce_);
  return s;
}

}  // namespace eikon::fml
