#pragma once
// Shared by the libFuzzer targets. The readers take paths, so each target
// writes its input to a file of its own (one per process, in $TMPDIR or
// /dev/shm, which is memory, so the disk is not worn) and calls the real
// reader on it. Only eikon::Error is caught: any other exception escapes and
// libFuzzer reports it as a crash, with the input that caused it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace eikon::fuzz {

/// A private scratch directory, made on first use and removed at exit.
inline const std::string& scratchDir() {
  struct Dir {
    std::string path;
    Dir() {
      const char* tmp = std::getenv("TMPDIR");
      std::string base = tmp != nullptr && *tmp != '\0' ? tmp : "/dev/shm";
      if (!std::filesystem::is_directory(base)) base = "/tmp";
      path = base + "/eikon-fuzz-" + std::to_string(::getpid());
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// Writes @p size bytes to scratchDir()/name (replacing it) and returns the path.
inline std::string writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness, not the parser, failed
  return path;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace eikon::fuzz
