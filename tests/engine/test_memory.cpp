#include "eikon/engine/large_page_allocator.hpp"
#include "eikon/engine/memory.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <memory>
#include <vector>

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

namespace {

// Frees @p blocks of @p bytes each, in order, then takes as many blocks of that size again.
std::vector<void*> freeThenTake(const std::vector<void*>& blocks, std::size_t bytes) {
  for (void* p : blocks) engine::deallocateLarge(p, bytes);
  std::vector<void*> again;
  for (std::size_t k = 0; k < blocks.size(); ++k) again.push_back(engine::allocateLarge(bytes));
  return again;
}

std::vector<void*> takeBlocks(std::size_t count, std::size_t bytes) {
  std::vector<void*> blocks;
  for (std::size_t k = 0; k < count; ++k) blocks.push_back(engine::allocateLarge(bytes));
  return blocks;
}

}  // namespace

TEST_CASE("allocateLarge hands a thread's freed grid blocks back for its next blocks of the same size",
          "[engine][memory]") {
  if (!engine::reusesFreedBlocks) {
    WARN("built with AddressSanitizer: every block is freed at once, none is kept to reuse");
    return;
  }
  // Sizes no other test uses, so the thread's earlier blocks do not answer.
  constexpr std::size_t bytes = engine::minReusableBlock + 8 * 1237;
  void* first = engine::allocateLarge(bytes);
  engine::deallocateLarge(first, bytes);
  void* other = engine::allocateLarge(bytes + 8);  // another size: not that block
  CHECK(other != first);
  void* again = engine::allocateLarge(bytes);
  CHECK(again == first);
  engine::deallocateLarge(again, bytes);
  engine::deallocateLarge(other, bytes + 8);

  SECTION("at most maxReusableBlocks are kept, the most recently freed handed out first") {
    const auto blocks = takeBlocks(engine::maxReusableBlocks + 1, bytes);
    const auto again2 = freeThenTake(blocks, bytes);
    // The last maxReusableBlocks freed come back, newest first; the oldest was freed for good.
    for (std::size_t k = 0; k < engine::maxReusableBlocks; ++k) CHECK(again2[k] == blocks[blocks.size() - 1 - k]);
    for (std::size_t k = 0; k < again2.size(); ++k) engine::deallocateLarge(again2[k], bytes);
  }
  SECTION("and at most maxReusableBytes") {
    constexpr std::size_t big = engine::largePageThreshold - 4096 - 8 * 31;
    const std::size_t fit = engine::maxReusableBytes / big;
    REQUIRE(fit < engine::maxReusableBlocks);
    const auto blocks = takeBlocks(fit + 1, big);
    const auto again2 = freeThenTake(blocks, big);
    for (std::size_t k = 0; k < fit; ++k) CHECK(again2[k] == blocks[blocks.size() - 1 - k]);
    for (void* p : again2) engine::deallocateLarge(p, big);
  }
}
