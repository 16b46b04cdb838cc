#include "eikon/solvers/param_set.hpp"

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
  const std::vector<solvers::ParamSpec> specs{{"order", "1", ""}, {"width", "1", ""}};
  CHECK_THROWS_WITH(p.checkKnown("fmm", specs), Contains("solver 'fmm' has no parameter 'big'; it takes: order, width"));
  CHECK_THROWS_WITH(p.checkKnown("plain", {}), Contains("(it takes none)"));
}
