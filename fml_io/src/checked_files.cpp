#include "eikon/fml_io/checked_files.hpp"

#include "eikon/engine/memory.hpp"
#include "eikon/error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace eikon::fml_io {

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

void writeFileChecked(const std::string& path, const std::string& bytes) {
  const auto failed = [&](const std::string& why) { return IoError("cannot write '" + path + "': " + why); };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw failed(std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing was written";
      ::close(fd);
      throw failed(why);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw failed(std::strerror(errno));
}

}  // namespace eikon::fml_io
