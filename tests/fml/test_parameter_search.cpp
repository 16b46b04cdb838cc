// FML's automatic parameters (fml/parameter_search.hpp): leave-one-demonstration-out
// scores, the pattern search over the ladders, and the learn that uses its choice.

#include "eikon/error.hpp"
#include "eikon/fml/fml_model.hpp"
#include "eikon/fml/metrics.hpp"
#include "eikon/fml/parameter_search.hpp"
#include "eikon/fml/synthetic.hpp"
#include "eikon/fml/workspace.hpp"

#include "../test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

template <int N>
engine::GridGeometry<N> workspace(const fml::Experience<N>& e, std::int64_t cells) {
  fml::WorkspaceSpec<N> spec;
  spec.cells = test::cube<N>(cells);
  return fml::makeWorkspace<N>(e.bounds(), spec);
}

// A small search: three rungs an axis around the start.
fml::LearnOptions searching(fml::MetricKind metric) {
  fml::LearnOptions o = fml::LearnOptions::paper();
  o.aoi = 4;
  o.sat = 0.02;
  o.metric = metric;
  o.anisotropy = 5;
  o.search.aois = {2, 4, 8};
  o.search.sats = {0.01, 0.02, 0.05};
  o.search.anisotropies = {2, 5, 10};
  o.search.maxCandidates = 6;
  return o;
}

// The documented score of one setting, computed without the search: each
// demonstration left out in turn, a full learn from the others, the
// reproduction from its start against it.
template <int N>
double leaveOneOut(const fml::Experience<N>& e, const engine::GridGeometry<N>& g, const fml::SearchCandidate& c,
                   fml::LearnOptions o) {
  o.aoi = c.aoi;
  o.sat = c.sat;
  o.anisotropy = c.anisotropy;
  o.autoParameters = false;
  double sum = 0;
  const auto& demos = e.demonstrations();
  for (std::size_t k = 0; k < demos.size(); ++k) {
    std::vector<fml::Demonstration<N>> others;
    for (std::size_t j = 0; j < demos.size(); ++j) {
      if (j != k) others.push_back(demos[j]);
    }
    const auto model = fml::FmlModel<N>::learn(fml::Experience<N>(std::move(others)), g, o);
    const auto rep = model.reproduce(demos[k].points.front());
    REQUIRE(rep.reached());
    sum += fml::discreteFrechet<N>(fml::resampleByArcLength<N>(demos[k].points, o.search.resampled),
                                   fml::resampleByArcLength<N>(rep.path, o.search.resampled));
  }
  return sum / static_cast<double>(demos.size());
}

}  // namespace

TEST_CASE("parameter search: each score is the leave-one-out mean Frechet distance, the choice the lowest",
          "[fml][search]") {
  const auto metric = GENERATE(fml::MetricKind::Isotropic, fml::MetricKind::Anisotropic);
  const auto e = fml::syntheticDemonstrations<2>(4, 200, 3);
  const auto g = workspace<2>(e, 80);
  const fml::LearnOptions o = searching(metric);
  const fml::ParameterSearch s = fml::searchParameters<2>(e, g, o);
  REQUIRE(!s.tried.empty());
  CHECK(s.tried.size() <= 6);
  CHECK(s.folds == 4);
  CHECK(s.learns == 4 * s.tried.size());
  // The start is the rung nearest each given value.
  CHECK(s.tried.front().aoi == 4);
  CHECK(s.tried.front().sat == 0.02);
  CHECK(s.tried.front().anisotropy == 5);
  CHECK(s.startScore == s.tried.front().score);
  double lowest = std::numeric_limits<double>::infinity();
  for (const fml::SearchCandidate& c : s.tried) {
    INFO("aoi " << c.aoi << " sat " << c.sat << " R " << c.anisotropy);
    if (metric == fml::MetricKind::Isotropic) CHECK(c.anisotropy == 5);  // R is not searched
    REQUIRE(c.failure.empty());
    CHECK(c.reached == 4);
    // An early-stopped query wave (the search) and a full T give the same descent.
    CHECK(c.score == Approx(leaveOneOut<2>(e, g, c, o)).epsilon(1e-12));
    lowest = std::min(lowest, c.score);
  }
  CHECK(s.score == lowest);
  CHECK(s.score <= s.startScore);
  // Every setting is scored once.
  for (std::size_t i = 0; i < s.tried.size(); ++i) {
    for (std::size_t j = i + 1; j < s.tried.size(); ++j) {
      const auto& a = s.tried[i];
      const auto& b = s.tried[j];
      CHECK_FALSE((a.aoi == b.aoi && a.sat == b.sat && a.anisotropy == b.anisotropy));
    }
  }
}

TEST_CASE("parameter search: the same choice, bit for bit, with 1 and 2 threads", "[fml][search][race]") {
  const auto e = fml::syntheticDemonstrations<2>(3, 150, 5);
  const auto g = workspace<2>(e, 60);
  fml::LearnOptions o = searching(fml::MetricKind::Anisotropic);
  o.search.maxCandidates = 4;
  o.solveOptions.threads = 1;
  const auto one = fml::searchParameters<2>(e, g, o);
  o.solveOptions.threads = 2;
  const auto two = fml::searchParameters<2>(e, g, o);
  REQUIRE(one.tried.size() == two.tried.size());
  for (std::size_t i = 0; i < one.tried.size(); ++i) CHECK(one.tried[i].score == two.tried[i].score);
  CHECK(one.aoi == two.aoi);
  CHECK(one.sat == two.sat);
  CHECK(one.anisotropy == two.anisotropy);
}

TEST_CASE("parameter search: the search stops where it is told", "[fml][search]") {
  const auto e = fml::syntheticDemonstrations<2>(3, 150, 7);
  const auto g = workspace<2>(e, 60);
  fml::LearnOptions o = searching(fml::MetricKind::Isotropic);
  o.search.maxCandidates = 1;
  const auto s = fml::searchParameters<2>(e, g, o);
  CHECK(s.tried.size() == 1);
  CHECK(s.stop == fml::SearchStop::MaxCandidates);
  CHECK(s.aoi == 4);
  CHECK(s.score == s.startScore);
  // One rung per ladder: nowhere to move.
  o.search = {};
  o.search.aois = {4};
  o.search.sats = {0.02};
  const auto still = fml::searchParameters<2>(e, g, o);
  CHECK(still.tried.size() == 1);
  CHECK(still.stop == fml::SearchStop::Converged);
}

TEST_CASE("parameter search: a learn with autoParameters uses the choice and reaches the goal from every start",
          "[fml][search]") {
  const auto e = fml::syntheticDemonstrations<3>(3, 120, 11);
  const auto g = workspace<3>(e, 24);
  fml::LearnOptions o = searching(fml::MetricKind::Anisotropic);
  o.search.maxCandidates = 3;
  o.autoParameters = true;
  const auto model = fml::FmlModel<3>::learn(e, g, o);
  const auto& r = model.report();
  REQUIRE(r.search);
  CHECK(model.options().aoi == r.search->aoi);
  CHECK(model.options().sat == r.search->sat);
  CHECK(model.options().anisotropy == r.search->anisotropy);
  CHECK_FALSE(model.options().autoParameters);
  CHECK(r.searchSeconds == r.search->seconds);
  CHECK(r.seconds >= r.searchSeconds);
  for (const auto& d : e.demonstrations()) CHECK(model.reproduce(d.points.front()).reached());
  // The memory guard counts one learn per fold run at once.
  o.solveOptions.threads = 2;
  fml::LearnOptions fixed = o;
  fixed.autoParameters = false;
  CHECK(fml::FmlModel<3>::estimateLearnBytes(g, o, false) == 2 * fml::FmlModel<3>::estimateLearnBytes(g, fixed, false));
}

TEST_CASE("parameter search: bad input gets a clear error", "[fml][search]") {
  const auto e = fml::syntheticDemonstrations<2>(3, 100, 2);
  const auto g = workspace<2>(e, 40);
  fml::LearnOptions o = searching(fml::MetricKind::Isotropic);
  SECTION("one demonstration") {
    const auto single = fml::syntheticDemonstrations<2>(1, 100, 2);
    CHECK_THROWS_WITH(fml::searchParameters<2>(single, g, o), Contains("at least two demonstrations") && Contains("got 1"));
  }
  SECTION("a ladder that does not ascend") {
    o.search.sats = {0.02, 0.01};
    CHECK_THROWS_WITH(fml::searchParameters<2>(e, g, o), Contains("sats must ascend: value 1 is 0.01 after 0.02"));
  }
  SECTION("a value out of its range") {
    o.search.aois = {2, -1};
    CHECK_THROWS_AS(fml::searchParameters<2>(e, g, o), InvalidArgument);
    o.search = {};
    o.search.anisotropies = {0.5};
    CHECK_THROWS_WITH(fml::checkSearchOptions(o.search), Contains("anisotropies value 0") && Contains("0.5"));
  }
  SECTION("counts") {
    CHECK_THROWS_WITH(fml::checkSearchCandidates(0, "--auto-candidates"), Contains("--auto-candidates") && Contains("0"));
    CHECK_THROWS_AS(fml::checkSearchBudget(std::nan(""), "--auto-budget"), InvalidArgument);
    o.search.resampled = 1;
    CHECK_THROWS_WITH(fml::checkSearchOptions(o.search), Contains("resampled points is 1"));
  }
  SECTION("no feasible setting names the start's failure") {
    o.aoi = 25;  // a tube over the whole 40-cell grid, at every rung
    o.search.aois = {1000, 2000};
    CHECK_THROWS_WITH(fml::searchParameters<2>(e, g, o), Contains("no setting") && Contains("aoi 1000"));
  }
  CHECK(fml::parseSearchStop("budget") == fml::SearchStop::Budget);
  CHECK_THROWS_WITH(fml::parseSearchStop("done", "M/model.json field 'stop'"), Contains("'done'"));
}

namespace {
struct CancelAtOnce : solvers::SolveObserver {
  bool cancelled() override { return true; }
};
}  // namespace

TEST_CASE("parameter search: a cancel is seen between settings, and ends as a cancelled learn does", "[fml][search]") {
  const auto e = fml::syntheticDemonstrations<2>(3, 100, 4);
  const auto g = workspace<2>(e, 40);
  fml::LearnOptions o = searching(fml::MetricKind::Isotropic);
  CancelAtOnce cancel;
  o.solveOptions.observer = &cancel;
  // The start's folds run without the observer; the search stops before the next setting.
  const auto s = fml::searchParameters<2>(e, g, o);
  CHECK(s.stop == fml::SearchStop::Cancelled);
  CHECK(s.tried.size() == 1);
  // Nothing feasible when the cancel comes: the start's values, no "no setting" error.
  o.aoi = 1000;
  o.search.aois = {1000, 2000};
  const auto none = fml::searchParameters<2>(e, g, o);
  CHECK(none.stop == fml::SearchStop::Cancelled);
  CHECK(none.aoi == 1000);
  CHECK(std::isinf(none.score));
}
