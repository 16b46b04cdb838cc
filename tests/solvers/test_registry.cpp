#include "eikon/solvers/registry.hpp"

#include "../user_solver.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <thread>

using namespace eikon;
using Catch::Matchers::Contains;

using test::UserKind;
template <class GridT>
using MySolver = test::UserSolver<GridT>;

TEST_CASE("The global registry lists the built-in solvers with their traits", "[solvers][registry]") {
  const auto& registry = solvers::Registry::global();
  const auto names = registry.names();
  REQUIRE(std::find(names.begin(), names.end(), "fmm") != names.end());
  const auto fmm = registry.info("fmm");
  CHECK(fmm.traits.exact);
  CHECK_FALSE(fmm.traits.parallel);
  CHECK(fmm.traits.order == 2);
  CHECK(fmm.traits.earlyStop);
  CHECK(fmm.params.size() == 1);
  CHECK(fmm.params[0].name == "order");
  CHECK(registry.list().size() == names.size());
  auto solver = registry.create<engine::DenseGrid3d>("fmm");
  CHECK(solver->name() == "fmm");
}

TEST_CASE("An unknown solver name is an error that lists the known ones", "[solvers][registry][errors]") {
  CHECK_THROWS_AS(solvers::Registry::global().create<engine::DenseGrid2d>("fnm"), InvalidArgument);
  CHECK_THROWS_WITH(solvers::Registry::global().info("fnm"),
                    Contains("unknown solver 'fnm'") && Contains("known solvers: fmm, "));
}

TEST_CASE("Undeclared parameters are rejected with the declared ones listed", "[solvers][registry][errors]") {
  solvers::ParamSet params;
  params.set("buckets", "10");
  CHECK_THROWS_WITH(solvers::Registry::global().create<engine::DenseGrid2d>("fmm", params),
                    Contains("solver 'fmm' has no parameter 'buckets'; it takes: order"));
}

TEST_CASE("A registry takes user solvers and rejects duplicate names", "[solvers][registry]") {
  solvers::Registry registry;
  CHECK(registry.names().empty());
  CHECK_THROWS_WITH(registry.info("mine"), Contains("known solvers: (none)"));
  registry.add<MySolver>({"mine", "my planner's FMM", {}, {}});
  CHECK(registry.contains("mine"));
  CHECK_THROWS_WITH(registry.add<MySolver>({"mine", "again", {}, {}}), Contains("already registered"));
  CHECK_THROWS_WITH(registry.add<MySolver>({"", "nameless", {}, {}}), Contains("non-empty name"));
  auto solver = registry.create<engine::DenseGrid4d>("mine");
  const engine::DenseGrid4d speed(engine::GridGeometry<4>({3, 3, 3, 3}), 1.0);
  solvers::Problem<engine::DenseGrid4d> p(speed);
  p.addSource({1, 1, 1, 1});
  engine::DenseGrid4d arrival(speed.layout());
  const auto report = solver->solve(p, arrival);
  CHECK(report.status == solvers::SolveStatus::Converged);
  CHECK(arrival.at({1, 1, 1, 2}) == Approx(1.0));
}

TEST_CASE("The registry serves concurrent creation and listing", "[solvers][registry]") {
  // Planners create solvers from several threads; every call must see the built-ins.
  std::vector<std::thread> workers;
  std::atomic<int> created{0};
  for (int t = 0; t < 4; ++t) {
    workers.emplace_back([&] {
      for (int k = 0; k < 50; ++k) {
        auto s = solvers::Registry::global().create<engine::DenseGrid3d>(k % 2 ? "fmm" : "lsm");
        if (s && !solvers::Registry::global().list().empty()) ++created;
      }
    });
  }
  for (auto& w : workers) w.join();
  CHECK(created == 200);
}

TEST_CASE("A kind registers under the info it states, with its typed parameters", "[solvers][registry]") {
  solvers::Registry registry;
  registry.add<UserKind>();
  const auto info = registry.info("mine-kind");
  CHECK(info.summary == UserKind::info().summary);
  CHECK(info.traits.parallel);
  CHECK_FALSE(info.traits.exact);
  CHECK(info.traits.order == 2);
  CHECK_FALSE(info.traits.earlyStop);
  REQUIRE(info.params.size() == 1);
  CHECK(info.params[0].name == "scale");
  CHECK(info.params[0].type == solvers::ParamType::Real);
  CHECK_THROWS_WITH(registry.create<engine::TiledGrid2d>("mine-kind", solvers::ParamSet::parse("scale=1000")),
                    Contains("scale=1000 is outside [0.5, 2]"));
  CHECK_THROWS_WITH(registry.create<engine::DenseGrid3d>("mine-kind", solvers::ParamSet::parse("width=1")),
                    Contains("solver 'mine-kind' has no parameter 'width'; it takes: scale"));
  auto solver = registry.create<engine::TiledGrid2d>("mine-kind", solvers::ParamSet::parse("scale=2"));
  const engine::TiledGrid2d speed(engine::GridGeometry<2>({5, 4}), 1.0);
  solvers::Problem<engine::TiledGrid2d> p(speed);
  p.addSource({0, 0});
  engine::TiledGrid2d arrival(speed.layout());
  CHECK(solver->solve(p, arrival).status == solvers::SolveStatus::Converged);
  CHECK(arrival.get(arrival.layout().indexOf({4, 0})) == Approx(4.0));
}
