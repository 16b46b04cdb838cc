#pragma once
/// @file
/// @brief Guards against allocations the machine cannot hold.
///
/// On Linux a huge std::vector may be granted lazily and the process killed
/// later when the pages are touched; checking the size against physical memory
/// first turns that into a clear ResourceError.

#include <cstddef>
#include <string>
#include <string_view>

namespace eikon::engine {

/// Physical memory of the machine in bytes (0 if it cannot be determined).
std::size_t physicalMemoryBytes();

/// Memory that can be allocated now without swapping (MemAvailable on Linux;
/// physical memory elsewhere).
std::size_t availableMemoryBytes();

/// @brief The peak resident set size of this process so far, in bytes
/// (getrusage's ru_maxrss; it only grows). 0 if the system does not report it.
std::size_t peakRssBytes();

/// Human-readable size, e.g. "1.50 GiB".
std::string formatBytes(double bytes);

/// @brief Throws ResourceError if @p bytes exceed the memory available now.
/// Allocations below 64 MiB are not checked (they cannot be what exhausts the
/// machine, and the check reads /proc).
/// @param bytes the size of the allocation about to be made.
/// @param what names the allocation in the message ("a 100000x100000 grid of 8-byte values").
/// @throw eikon::ResourceError naming @p what, the size and the machine's memory.
void checkAllocation(double bytes, std::string_view what);

}  // namespace eikon::engine
