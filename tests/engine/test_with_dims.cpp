#include "eikon/engine/with_dims.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace eikon;
using Catch::Matchers::Contains;

TEST_CASE("withDims calls the template with N = dims for 2, 3 and 4", "[engine][dims]") {
  for (int d : {2, 3, 4}) {
    const int got = engine::withDims(d, "test", []<int N>() { return N; });
    CHECK(got == d);
  }
  std::string seen;
  engine::withDims(3, "test", [&]<int N>() { seen = std::to_string(N) + "-D"; });
  CHECK(seen == "3-D");
}

TEST_CASE("withDims rejects other dimensions, naming the source", "[engine][dims][errors]") {
  auto n = []<int N>() { return N; };
  CHECK_THROWS_AS(engine::withDims(5, "--grid 1x2x3x4x5", n), InvalidArgument);
  CHECK_THROWS_WITH(engine::withDims(5, "--grid 1x2x3x4x5", n),
                    "--grid 1x2x3x4x5: 5 dimensions; eikon works in 2 to 4");
  CHECK_THROWS_WITH(engine::withDims(1, "demos.csv", n), Contains("demos.csv: 1 dimensions"));
  CHECK_THROWS_AS(engine::withDims(0, "x", n), InvalidArgument);
}
