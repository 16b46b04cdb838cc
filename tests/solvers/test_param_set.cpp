#include "eikon/solvers/param_set.hpp"
#include "eikon/solvers/registry.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

using namespace eikon;
using Catch::Matchers::Contains;

TEST_CASE("ParamSet parses key=value lists and reads typed values in range", "[solvers][params]") {
  const auto p = solvers::ParamSet::parse(" order=2, tolerance = 1e-9 ,name=x");
  CHECK(p.values().size() == 3);
  CHECK(p.getInt("order", 1, 1, 2) == 2);
  CHECK(p.getDouble("tolerance", 0.0, 0.0, 1.0) == Approx(1e-9));
  CHECK(p.getInt("absent", 7, 0, 10) == 7);
  CHECK(solvers::ParamSet::parse("").empty());
}

TEST_CASE("ParamSet names the parameter in every error", "[solvers][params][errors]") {
  CHECK_THROWS_WITH(solvers::ParamSet::parse("order"), Contains("'order' is not of the form key=value"));
  CHECK_THROWS_WITH(solvers::ParamSet::parse("=3"), Contains("not of the form key=value"));
  const auto p = solvers::ParamSet::parse("order=two,width=1.5,big=1e400");
  CHECK_THROWS_WITH(p.getInt("order", 1, 1, 2), Contains("order='two' is not an integer"));
  CHECK_THROWS_WITH(p.getInt("width", 1, 1, 2), Contains("width='1.5' is not an integer"));
  CHECK_THROWS_WITH(p.getDouble("width", 1, 2, 3), Contains("width=1.5 is outside [2"));
  CHECK_THROWS_WITH(p.getDouble("big", 1, 0, 1), Contains("not a finite number"));
  const std::vector<solvers::ParamSpec> specs{{.name = "order"}, {.name = "width"}};
  CHECK_THROWS_WITH(p.checkKnown("fmm", specs), Contains("solver 'fmm' has no parameter 'big'; it takes: order, width"));
  CHECK_THROWS_WITH(p.checkKnown("plain", {}), Contains("(it takes none)"));
}

TEST_CASE("A ParamSpec states type, default and range once; get() applies them", "[solvers][params]") {
  const solvers::ParamSpec order{.name = "order", .type = solvers::ParamType::Integer, .defaultValue = 1, .min = 1,
                                 .max = 2, .description = "accuracy order"};
  const solvers::ParamSpec width{.name = "width", .type = solvers::ParamType::Real, .defaultValue = 0.5, .min = 1e-3,
                                 .max = 100.0, .description = "bucket width"};
  CHECK(solvers::ParamSet{}.get(order) == 1.0);
  CHECK(solvers::ParamSet{}.get(width) == 0.5);
  CHECK(solvers::ParamSet::parse("order=2").get(order) == 2.0);
  CHECK(solvers::ParamSet::parse("width=0.25").get(width) == 0.25);
  CHECK_THROWS_WITH(solvers::ParamSet::parse("order=3").get(order), Contains("order=3 is outside [1, 2]"));
  CHECK_THROWS_WITH(solvers::ParamSet::parse("order=1.5").get(order), Contains("order='1.5' is not an integer"));
  CHECK_THROWS_WITH(solvers::ParamSet::parse("width=0.0005").get(width), Contains("width=0.0005 is outside [0.001, 100]"));
  CHECK(order.defaultText() == "1");
  CHECK(order.rangeText() == "[1, 2]");
  CHECK(width.defaultText() == "0.5");
  CHECK(width.rangeText() == "[0.001, 100]");
}

TEST_CASE("Every registered solver's parameters have a default inside their range or a note", "[solvers][params]") {
  for (const auto& info : solvers::Registry::global().list()) {
    for (const auto& spec : info.params) {
      INFO(info.name << " " << spec.name);
      CHECK(spec.min <= spec.max);
      CHECK(!spec.description.empty());
      if (spec.defaultNote.empty()) {
        CHECK(spec.defaultValue >= spec.min);
        CHECK(spec.defaultValue <= spec.max);
        // The default is what get() returns, and the solver accepts it spelled out.
        CHECK_NOTHROW(solvers::Registry::global().create<engine::DenseGrid2d>(
            info.name, solvers::ParamSet{}.set(spec.name, spec.defaultText())));
      }
    }
  }
}
