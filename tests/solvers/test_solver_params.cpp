// Each solver's own parameters: defaults are accepted, bad values are refused by name.
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solve.hpp"

#include <catch2/catch.hpp>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::unique_ptr<solvers::EikonalSolver<engine::DenseGrid2d>> make(const std::string& name, const std::string& params) {
  return solvers::Registry::global().create<engine::DenseGrid2d>(name, solvers::ParamSet::parse(params));
}

}  // namespace

TEST_CASE("Solver parameters out of range are refused by name", "[solvers][params][errors]") {
  CHECK_THROWS_WITH(make("ufmm", "width=0"), Contains("width=0 is outside"));
  CHECK_THROWS_WITH(make("ufmm", "width=abc"), Contains("width='abc' is not a finite number"));
  CHECK_THROWS_WITH(make("fsm", "tolerance=-1"), Contains("tolerance=-1 is outside"));
  CHECK_THROWS_WITH(make("lsm", "block=1"), Contains("block=1 is outside [2, 4096]"));
  CHECK_THROWS_WITH(make("fim", "tolerance=0.5"), Contains("tolerance=0.5 is outside"));
  CHECK_THROWS_WITH(make("fim", "block=8"), Contains("solver 'fim' has no parameter 'block'; it takes: tolerance"));
  CHECK_NOTHROW(make("ufmm", "width=2"));
  CHECK_NOTHROW(make("fsm", "tolerance=0,block=16"));
}

TEST_CASE("A narrower ufmm bucket is closer to fmm", "[solvers][ufmm]") {
  const engine::GridGeometry<2> g({120, 90});
  engine::DenseGrid2d speed(g);
  for (engine::Index i = 0; i < speed.size(); ++i) speed[i] = 1.0 + 9.0 * static_cast<double>((i * 7919) % 101) / 100.0;
  solvers::Problem<engine::DenseGrid2d> p(speed);
  p.addSource({60, 45});
  const auto reference = solvers::solve(p, "fmm");
  auto worst = [&](const std::string& width) {
    const auto s = solvers::solve(p, "ufmm", solvers::ParamSet::parse("width=" + width));
    double w = 0;
    for (engine::Index i = 0; i < s.arrival.size(); ++i) {
      if (reference.arrival[i] > 0) w = std::max(w, std::abs(s.arrival[i] - reference.arrival[i]) / reference.arrival[i]);
    }
    return w;
  };
  const double wide = worst("4");
  const double narrow = worst("0.1");
  INFO("width 4: " << wide << ", width 0.1: " << narrow);
  CHECK(narrow < wide);
  CHECK(narrow < 1e-3);
}

TEST_CASE("ufmm keeps far-apart source values correct through its overflow queue", "[solvers][ufmm]") {
  // Source values 1000 time units apart: far beyond the bucket array's span
  // (h_max / F_min = 1), so the second source waits in the overflow heap.
  const engine::DenseGrid2d speed(engine::GridGeometry<2>({50, 50}), 1.0);
  solvers::Problem<engine::DenseGrid2d> p(speed);
  p.addSource({5, 5}, 0.0).addSource({45, 45}, 1000.0);
  const auto u = solvers::solve(p, "ufmm");
  const auto f = solvers::solve(p, "fmm");
  CHECK(u.report.status == solvers::SolveStatus::Converged);
  CHECK(u.arrival.at({45, 45}) == 1000.0);
  for (engine::Index i = 0; i < u.arrival.size(); ++i) REQUIRE(u.arrival[i] == Approx(f.arrival[i]).epsilon(1e-2));
}
