#include "eikon/engine/memory.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <memory>

using namespace eikon;

TEST_CASE("peakRssBytes: at least the memory this process touched, and it never shrinks", "[engine][memory]") {
  const std::size_t before = engine::peakRssBytes();
  REQUIRE(before > 0);  // Linux reports it
  constexpr std::size_t block = std::size_t{64} << 20;
  {
    auto touched = std::make_unique<char[]>(block);
    std::memset(touched.get(), 1, block);  // resident now
    CHECK(engine::peakRssBytes() >= block);
    CHECK(touched[block - 1] == 1);
  }
  CHECK(engine::peakRssBytes() >= before);  // a peak: freeing the block does not lower it
}
