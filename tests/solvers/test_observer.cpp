// The solve observer: progress reports and cancellation, for every registered solver.
#include "eikon/solvers/registry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace eikon;

namespace {

using Grid = engine::DenseGrid2d;
using Tiled = engine::TiledGrid2d;

// Records every poll; cancels at poll number cancelAt (0: never).
class Recorder final : public solvers::SolveObserver {
 public:
  explicit Recorder(int cancelAt = 0) : cancelAt_(cancelAt) {}
  void progress(const solvers::SolveProgress& p) override {
    monotone_ = monotone_ && p.acceptedCells >= last_.acceptedCells && p.iterations >= last_.iterations &&
                p.seconds >= last_.seconds;
    last_ = p;
    ++polls_;
  }
  bool cancelled() override { return cancelAt_ > 0 && polls_ >= cancelAt_; }
  int polls() const { return polls_; }
  bool monotone() const { return monotone_; }
  const solvers::SolveProgress& last() const { return last_; }

 private:
  int cancelAt_;
  int polls_ = 0;
  bool monotone_ = true;
  solvers::SolveProgress last_;
};

template <class GridT>
GridT randomSpeed(const engine::GridGeometry<2>& g) {
  GridT speed(typename GridT::LayoutType(g), 1.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(1.0, 4.0);
  speed.layout().forEachIndex([&](engine::Index i) { speed.set(i, u(rng)); });
  return speed;
}

template <class GridT>
void checkSolver(const std::string& name) {
  // Enough cells for a marching solver to poll a few times (pollCells apart).
  const engine::GridGeometry<2> g({400, 300});
  const GridT speed = randomSpeed<GridT>(g);
  solvers::Problem<GridT> problem(speed);
  problem.addSource({7, 9}).addSource({350, 250}, 2.0);
  auto solver = solvers::Registry::global().create<GridT>(name);
  const auto& layout = speed.layout();
  GridT plain(layout), watched(layout), cancelled(layout);
  const auto reference = solver->solve(problem, plain, {.threads = 2});

  Recorder recorder;
  const auto report = solver->solve(problem, watched, {.threads = 2, .observer = &recorder});
  INFO(name);
  CHECK(report.status == reference.status);
  CHECK(recorder.polls() > 0);
  CHECK(recorder.monotone());
  CHECK(recorder.last().passableCells == g.cellCount());
  bool same = true;
  layout.forEachIndex([&](engine::Index i) { same = same && plain.get(i) == watched.get(i); });
  CHECK(same);  // watching changes nothing

  Recorder canceller(1);
  const auto stopped = solver->solve(problem, cancelled, {.threads = 2, .observer = &canceller});
  CHECK(stopped.status == solvers::SolveStatus::Cancelled);
  CHECK(stopped.stopReason == solvers::StopReason::Cancelled);
  CHECK(canceller.polls() == 1);
  std::int64_t finite = 0;
  bool final = true, bounded = true;
  layout.forEachIndex([&](engine::Index i) {
    const double t = cancelled.get(i);
    if (!std::isfinite(t)) return;
    ++finite;
    final = final && t == plain.get(i);
    bounded = bounded && t >= plain.get(i);
  });
  CHECK(finite < g.cellCount());  // it did stop before the end
  if (solver->traits().earlyStop) {
    // Marching: every finite value is final, as after a stop condition.
    CHECK(final);
    CHECK(stopped.acceptedCells == finite);
    CHECK(finite >= solvers::SolveObserver::pollCells);
  } else {
    CHECK(bounded);  // sweeps and iterations: upper bounds of the converged field
  }
}

}  // namespace

TEST_CASE("Every solver reports progress to an observer and stops when it cancels", "[solvers][observer]") {
  for (const auto& name : solvers::Registry::global().names()) {
    SECTION(name + " dense") { checkSolver<Grid>(name); }
    SECTION(name + " tiled") { checkSolver<Tiled>(name); }
  }
}
