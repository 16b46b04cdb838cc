#include "eikon/engine/median.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

using namespace eikon;

TEST_CASE("median: the middle value of an odd count, whatever the order", "[engine][median]") {
  CHECK(engine::median({7.0}) == 7.0);
  CHECK(engine::median({3.0, 1.0, 2.0}) == 2.0);
  CHECK(engine::median({5.0, -1.0, 100.0, 4.0, 4.5}) == 4.5);
}

TEST_CASE("median: the mean of the two middle values of an even count", "[engine][median]") {
  CHECK(engine::median({1.0, 2.0}) == 1.5);
  CHECK(engine::median({10.0, 1.0, 4.0, 2.0}) == 3.0);  // 2 and 4, not the upper middle 4
  CHECK(engine::median({2.0, 2.0, 9.0, 9.0}) == 5.5);
  CHECK(engine::median({-3.0, 3.0}) == 0.0);
}

TEST_CASE("median: an empty sample is an error", "[engine][median][errors]") {
  CHECK_THROWS_AS(engine::median({}), InvalidArgument);
  CHECK_THROWS_WITH(engine::median({}), Catch::Matchers::Contains("empty"));
}
