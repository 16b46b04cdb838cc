#include "input_file.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/error.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace eikon::apps {

void requireInputFile(const std::string& path, std::uintmax_t maxBytes, const std::string& what) {
  if (path.empty()) throw IoError(what + ": an empty name is not a file");
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw IoError("cannot open " + path + ": " + std::strerror(errno));
  const char* kind = S_ISREG(st.st_mode)    ? nullptr
                     : S_ISDIR(st.st_mode)  ? "a directory"
                     : S_ISFIFO(st.st_mode) ? "a FIFO"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a regular file";
  if (kind != nullptr) throw IoError("cannot read " + path + " (" + what + "): it is " + kind + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    throw IoError("cannot read " + path + " (" + what + "): it holds " +
                  engine::formatBytes(static_cast<double>(st.st_size)) + ", more than the " +
                  engine::formatBytes(static_cast<double>(maxBytes)) + " eikon reads from such a file");
  }
}

}  // namespace eikon::apps
