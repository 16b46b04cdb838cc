#include "staged_outputs.hpp"

#include "eikon/error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

namespace eikon::apps {

namespace {

namespace fs = std::filesystem;

// --- What a signal handler removes -------------------------------------------
// Fixed slots of heap strings, 'f' or 'd' then the path: the handler only
// reads pointers (lock-free atomics) and calls unlink/rmdir/_exit, all
// async-signal-safe.
constexpr int maxSlots = 1024;
std::atomic<char*> slots[maxSlots];
static_assert(std::atomic<char*>::is_always_lock_free);
// While outputs are swapped in, a signal (on whichever thread it lands) is
// only noted; the commit finishes or rolls back, then the process exits.
std::atomic<int> committing{0};
std::atomic<int> pendingSignal{0};

void claimSlot(const std::string& path, bool isDir) {
  const std::string tagged = (isDir ? "d" : "f") + path;
  char* copy = ::strdup(tagged.c_str());
  if (copy == nullptr) throw std::bad_alloc();
  for (int s = 0; s < maxSlots; ++s) {
    char* expected = nullptr;
    if (slots[s].compare_exchange_strong(expected, copy)) return;
  }
  std::free(copy);
  throw IoError("more than " + std::to_string(maxSlots) + " staged outputs at once");
}

void releaseSlot(const std::string& path) {
  for (int s = 0; s < maxSlots; ++s) {
    char* p = slots[s].load();
    if (p != nullptr && path == p + 1 && slots[s].compare_exchange_strong(p, nullptr)) {
      std::free(p);
      return;
    }
  }
}

extern "C" void removeStagedAndExit(int sig) {
  if (committing.load() != 0) {
    pendingSignal.store(sig);
    return;
  }
  for (int s = 0; s < maxSlots; ++s) {
    const char* p = slots[s].load();
    if (p != nullptr && p[0] == 'f') ::unlink(p + 1);
  }
  for (int s = maxSlots - 1; s >= 0; --s) {  // inner directories were claimed later
    const char* p = slots[s].load();
    if (p != nullptr && p[0] == 'd') ::rmdir(p + 1);
  }
  ::_exit(128 + sig);
}

constexpr int cleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::string errnoText() { return std::strerror(errno); }

// Staged path -> the user's path, for messages; kept after the outputs are
// gone, since the message is printed once the stack has unwound.
std::mutex namesMutex;
std::vector<std::pair<std::string, std::string>> stagedNames;

void rememberName(const std::string& staged, const std::string& final) {
  const std::lock_guard<std::mutex> lock(namesMutex);
  stagedNames.emplace_back(staged, final);
}

// What an existing non-regular target is, for the refusal; empty if it is a
// regular file or absent.
std::string otherKind(const std::string& path, bool* exists) {
  struct stat st;
  *exists = ::lstat(path.c_str(), &st) == 0;
  if (!*exists || S_ISREG(st.st_mode)) return {};
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

// A new hidden sibling of @p path, made exclusively: a file or a directory.
std::string uniqueSibling(const std::string& path, const char* tag, bool directory) {
  const std::size_t slash = path.rfind('/');
  std::string templ = slash == std::string::npos ? std::string("./") : path.substr(0, slash + 1);
  templ.append(".").append(slash == std::string::npos ? path : path.substr(slash + 1));
  templ.append(".").append(tag).append("-XXXXXX");
  if (directory) {
    if (::mkdtemp(templ.data()) == nullptr) throw IoError("cannot write '" + path + "': " + errnoText());
  } else {
    const int fd = ::mkstemp(templ.data());
    if (fd < 0) throw IoError("cannot write '" + path + "': " + errnoText());
    ::close(fd);
  }
  return templ;
}

void renameOrThrow(const std::string& from, const std::string& to, const std::string& target) {
  if (::rename(from.c_str(), to.c_str()) != 0) throw IoError("cannot write '" + target + "': " + errnoText());
}

}  // namespace

void StagedOutputs::installSignalCleanup() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = removeStagedAndExit;
    sigemptyset(&sa.sa_mask);
    for (int s : cleanupSignals) sigaddset(&sa.sa_mask, s);
    for (int s : cleanupSignals) ::sigaction(s, &sa, nullptr);
    return true;
  }();
  (void)installed;
}

StagedOutputs::StagedOutputs() { installSignalCleanup(); }

std::string StagedOutputs::withFinalNames(std::string message) {
  const std::lock_guard<std::mutex> lock(namesMutex);
  // Longest first: a staged directory's path is a prefix of its files' paths.
  auto names = stagedNames;
  std::sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  for (const auto& [staged, final] : names) {
    for (std::size_t at = message.find(staged); at != std::string::npos; at = message.find(staged, at + final.size())) {
      message.replace(at, staged.size(), final);
    }
  }
  return message;
}

StagedOutputs::~StagedOutputs() {
  if (committed_) return;
  for (const File& f : files_) {
    ::unlink(f.staged.c_str());
    releaseSlot(f.staged);
  }
  for (const Directory& d : dirs_) {
    std::error_code ignored;
    fs::remove_all(d.staged, ignored);  // made by mkdtemp: everything in it is ours
    releaseSlot(d.staged);
  }
  for (auto it = createdDirs_.rbegin(); it != createdDirs_.rend(); ++it) {
    ::rmdir(it->c_str());  // only if still empty
    releaseSlot(*it);
  }
}

void StagedOutputs::ensureDirectory(const std::string& dir) {
  if (dir.empty()) throw InvalidArgument("an output directory name is empty");
  std::vector<std::string> missing;
  for (fs::path p(dir); !p.empty(); p = p.parent_path()) {
    struct stat st;
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw InvalidArgument("'" + p.string() + "' exists and is not a directory");
      break;
    }
    missing.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) throw IoError("cannot create '" + *it + "': " + errnoText());
    createdDirs_.push_back(*it);
    claimSlot(*it, true);
  }
}

std::string StagedOutputs::stage(const std::string& finalPath) {
  if (finalPath.empty()) throw InvalidArgument("an output file name is empty");
  for (const Directory& d : dirs_) {
    if (finalPath.compare(0, d.final.size() + 1, d.final + "/") == 0) {
      const std::string staged = d.staged + finalPath.substr(d.final.size());
      const int fd = ::open(staged.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
      if (fd < 0) throw IoError("cannot write '" + finalPath + "': " + errnoText());
      ::close(fd);
      claimSlot(staged, false);
      rememberName(staged, finalPath);
      files_.push_back({std::string(), staged});  // renamed with its directory
      return staged;
    }
  }
  bool exists = false;
  const std::string kind = otherKind(finalPath, &exists);
  if (!kind.empty()) {
    throw InvalidArgument("output '" + finalPath + "' is " + kind + "; eikon writes regular files and does not replace it");
  }
  const std::string staged = uniqueSibling(finalPath, "eikon", false);
  claimSlot(staged, false);
  rememberName(staged, finalPath);
  files_.push_back({finalPath, staged});
  return staged;
}

void StagedOutputs::stageDirectory(const std::string& dir, std::function<bool(const std::string&)> ownsEntry,
                                   std::function<bool(const std::string&)> isOurs) {
  if (dir.empty()) throw InvalidArgument("an output directory name is empty");
  std::string final = dir;
  while (final.size() > 1 && final.back() == '/') final.pop_back();
  bool exists = false;
  const std::string kind = otherKind(final, &exists);
  if (exists && kind != "a directory") {
    throw InvalidArgument("output directory '" + final + "' exists and is " + (kind.empty() ? "a file" : kind));
  }
  std::error_code ec;
  if (exists && !fs::is_empty(final, ec) && !isOurs(final)) {
    throw InvalidArgument("output directory '" + final +
                          "' exists, is not empty and is not an eikon model; eikon replaces only its own outputs: "
                          "choose a new or empty directory");
  }
  const std::string parent = fs::path(final).parent_path().string();
  if (!parent.empty()) ensureDirectory(parent);  // missing parents are made (and removed on failure)
  const std::string staged = uniqueSibling(final, "eikon", true);
  claimSlot(staged, true);
  rememberName(staged, final);
  dirs_.push_back({final, staged, std::move(ownsEntry)});
}

void StagedOutputs::rollback(const std::vector<std::pair<std::string, std::string>>& done) {
  for (auto it = done.rbegin(); it != done.rend(); ++it) ::rename(it->second.c_str(), it->first.c_str());
}

void StagedOutputs::commitFiles(std::vector<std::pair<std::string, std::string>>& done) {
  // Each rename done is recorded as (from, to) so that rollback can undo it.
  auto move = [&](const std::string& from, const std::string& to, const std::string& target) {
    renameOrThrow(from, to, target);
    done.emplace_back(from, to);
  };
  for (const Directory& d : dirs_) {
    struct stat st;
    if (::lstat(d.final.c_str(), &st) == 0) {
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(d.final, ec)) {
        const std::string name = entry.path().filename().string();
        if (!d.ownsEntry(name)) move(entry.path().string(), d.staged + "/" + name, d.final);
      }
      if (ec) throw IoError("cannot read '" + d.final + "': " + ec.message());
      const std::string backup = uniqueSibling(d.final, "eikon-old", true);
      backups_.push_back(backup);
      move(d.final, backup, d.final);
    }
    move(d.staged, d.final, d.final);
  }
  for (const File& f : files_) {
    if (f.final.empty()) continue;
    bool exists = false;
    const std::string kind = otherKind(f.final, &exists);
    if (!kind.empty()) throw IoError("cannot write '" + f.final + "': it became " + kind);
    if (exists) {
      const std::string backup = uniqueSibling(f.final, "eikon-old", false);
      backups_.push_back(backup);
      move(f.final, backup, f.final);
    }
    move(f.staged, f.final, f.final);
  }
}

void StagedOutputs::commit() {
  if (const char* stall = std::getenv("EIKON_TEST_STALL_BEFORE_COMMIT")) {
    std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(stall)));
  }
  committing.store(1);
  std::vector<std::pair<std::string, std::string>> done;
  try {
    commitFiles(done);
  } catch (...) {
    rollback(done);
    removeBackups();
    committing.store(0);
    if (const int sig = pendingSignal.load()) removeStagedAndExit(sig);
    throw;
  }
  removeBackups();  // the replaced outputs
  for (const File& f : files_) releaseSlot(f.staged);
  for (const Directory& d : dirs_) releaseSlot(d.staged);
  for (const std::string& d : createdDirs_) releaseSlot(d);
  committed_ = true;
  committing.store(0);
  if (const int sig = pendingSignal.load()) ::_exit(128 + sig);  // interrupted, but the outputs are whole
}

void StagedOutputs::removeBackups() {
  for (const std::string& b : backups_) {
    std::error_code ignored;
    fs::remove_all(b, ignored);  // made by us: emptied by a rollback, or holding what was replaced
  }
  backups_.clear();
}

}  // namespace eikon::apps
