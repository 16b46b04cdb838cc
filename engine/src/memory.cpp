#include "eikon/engine/memory.hpp"

#include "eikon/error.hpp"

#include "eikon/engine/large_page_allocator.hpp"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>

#include <cstdio>
#include <string>

namespace eikon::engine {

namespace {
constexpr std::size_t hugePage = std::size_t{2} << 20;
std::size_t roundedToHugePages(std::size_t bytes) { return (bytes + hugePage - 1) / hugePage * hugePage; }
}  // namespace

void* allocateLarge(std::size_t bytes) {
  if (bytes < largePageThreshold) return ::operator new(bytes);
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
