#include "eikon/engine/memory.hpp"

#include "eikon/error.hpp"

#include "eikon/engine/large_page_allocator.hpp"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cstdlib>

#include <cstdio>
#include <string>

namespace eikon::engine {

namespace {
constexpr std::size_t hugePage = std::size_t{2} << 20;
std::size_t roundedToHugePages(std::size_t bytes) { return (bytes + hugePage - 1) / hugePage * hugePage; }

// The blocks a thread freed last, kept for its next grids of the same size
// (large_page_allocator.hpp: minReusableBlock, maxReusableBlocks, maxReusableBytes). Plain data, so that it stays usable while the thread
// ends; CacheCloser frees the blocks then.
struct CachedBlock {
  void* p;
  std::size_t bytes;
};
struct BlockCache {
  std::array<CachedBlock, maxReusableBlocks> blocks;
  std::size_t count;
  std::size_t held;  // bytes of the blocks held
  bool closed;       // the thread is ending: blocks are freed at once
};
constinit thread_local BlockCache cache{};

void forget(std::size_t k) {
  cache.held -= cache.blocks[k].bytes;
  for (std::size_t j = k + 1; j < cache.count; ++j) cache.blocks[j - 1] = cache.blocks[j];
  --cache.count;
}

struct CacheCloser {
  CacheCloser() = default;
  CacheCloser(const CacheCloser&) = delete;
  CacheCloser& operator=(const CacheCloser&) = delete;
  ~CacheCloser() {
    for (std::size_t k = 0; k < cache.count; ++k) ::operator delete(cache.blocks[k].p);
    cache.count = 0;
    cache.held = 0;
    cache.closed = true;
  }
};
thread_local CacheCloser closer;

void* takeCached(std::size_t bytes) {
  for (std::size_t k = cache.count; k-- > 0;) {  // the most recently freed first: likeliest in the cache
    if (cache.blocks[k].bytes == bytes) {
      void* p = cache.blocks[k].p;
      forget(k);
      return p;
    }
  }
  return nullptr;
}

bool keepCached(void* p, std::size_t bytes) noexcept {
  if (!reusesFreedBlocks || cache.closed) return false;  // a block below largePageThreshold always fits
  (void)&closer;  // its destructor frees what the thread still holds when it ends
  while (cache.count > 0 && (cache.count == maxReusableBlocks || cache.held + bytes > maxReusableBytes)) {
    ::operator delete(cache.blocks[0].p);  // the oldest goes
    forget(0);
  }
  cache.blocks[cache.count++] = {p, bytes};
  cache.held += bytes;
  return true;
}

}  // namespace

void* allocateLarge(std::size_t bytes) {
  if (bytes < largePageThreshold) {
    if (bytes >= minReusableBlock) {
      if (void* p = takeCached(bytes)) return p;
    }
    return ::operator new(bytes);
  }
  const std::size_t size = roundedToHugePages(bytes);
  void* p = std::aligned_alloc(hugePage, size);
  if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  // A hint: refused (EINVAL when THP is compiled out), the block still works.
  (void)::madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

void deallocateLarge(void* p, std::size_t bytes) noexcept {
  if (bytes < largePageThreshold) {
    if (p != nullptr && bytes >= minReusableBlock && keepCached(p, bytes)) return;
    ::operator delete(p);
  } else {
    std::free(p);  // NOLINT: aligned_alloc's block
  }
}

std::size_t physicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return 0;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize);
}

std::size_t peakRssBytes() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0 || usage.ru_maxrss < 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
}

std::string formatBytes(double bytes) {
  static constexpr const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 6) {
    bytes /= 1024.0;
    ++unit;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, unit == 0 ? "%.0f %s" : "%.2f %s", bytes, units[unit]);
  return buffer;
}

std::size_t availableMemoryBytes() {
  // MemAvailable counts what can be allocated without swapping; it shrinks as
  // earlier grids are filled, so successive checks see each other.
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (f != nullptr) {
    char line[256];
    unsigned long long kib = 0;
    bool found = false;
    while (std::fgets(line, sizeof line, f) != nullptr) {
      if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) {
        found = true;
        break;
      }
    }
    std::fclose(f);
    if (found) return static_cast<std::size_t>(kib) * 1024u;
  }
  return physicalMemoryBytes();
}

void checkAllocation(double bytes, std::string_view what) {
  if (bytes < 64.0 * 1024 * 1024) return;
  const std::size_t available = availableMemoryBytes();
  if (available != 0 && bytes > static_cast<double>(available)) {
    throw ResourceError(std::string(what) + " needs " + formatBytes(bytes) + " but only " +
                        formatBytes(static_cast<double>(available)) + " of memory is available");
  }
}

}  // namespace eikon::engine
