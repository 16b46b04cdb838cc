#pragma once
// Outputs that appear together or not at all.

#include "eikon/fml_io/checked_files.hpp"

#include <functional>
#include <string>
#include <vector>

namespace eikon::apps {

/// @brief A command's outputs, staged beside their targets and swapped in together.
///
/// - stage(file): the content goes to a new hidden sibling, `.NAME.eikon-XXXXXX`,
///   created exclusively (so it is never a file someone else made).
/// - stageDirectory(dir, ownsEntry): a directory output (a learned model) is
///   built in a new hidden sibling directory; files staged under dir go there.
///   At commit the existing directory, if any, is replaced by renames; entries
///   of the old directory for which ownsEntry is false (a user's paths.csv in
///   a model folder) are moved into the new one first, so they are kept.
/// - ensureDirectory(dir): creates missing parents of file outputs; those it
///   created are removed again if the command fails.
///
/// commit() swaps every output in, a signal meanwhile only noted: each existing target
/// is first renamed to a backup, so that when a later rename fails the earlier
/// targets are restored and the command's failure leaves everything as it was.
/// A target that exists and is not a regular file (a directory, a symbolic
/// link, a device, a FIFO) is refused when staged, before anything is written:
/// eikon never replaces one by a file of another kind.
///
/// Until commit, SIGINT, SIGTERM and SIGHUP remove everything staged (with
/// async-signal-safe unlink/rmdir) and end the process with 128 + the signal
/// (130, 143, 129); installSignalCleanup() installs those handlers once per
/// process (the constructor does it). Destroyed without commit (an exception on
/// the way), the staged files and directories are removed.
///
/// For tests only: when EIKON_TEST_STALL_BEFORE_COMMIT is set to a number of
/// seconds, commit() first sleeps that long, so that a test can interrupt a
/// command while its outputs are staged.
class StagedOutputs {
 public:
  StagedOutputs();
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  /// @brief The path to write @p finalPath's content to.
  /// @throw eikon::InvalidArgument if @p finalPath is empty or names something
  ///        other than a regular file; eikon::IoError if the sibling cannot be created.
  std::string stage(const std::string& finalPath);

  /// @brief Stages @p dir as a whole.
  /// @param ownsEntry whether an entry name of an existing @p dir belongs to this
  ///        output (it is replaced) rather than to the user (it is carried over).
  /// @throw eikon::InvalidArgument if @p dir exists and is not a directory, or is a
  ///        non-empty directory whose @p isOurs check fails.
  void stageDirectory(const std::string& dir, std::function<bool(const std::string&)> ownsEntry,
                      std::function<bool(const std::string&)> isOurs);

  /// @brief Creates @p dir and its missing parents (removed again on failure).
  /// @throw eikon::InvalidArgument if @p dir is empty or exists as a non-directory;
  ///        eikon::IoError if it cannot be created.
  void ensureDirectory(const std::string& dir);

  /// Swaps every staged output in; throws eikon::IoError (and restores what was there).
  void commit();

  /// Installs the SIGINT/SIGTERM/SIGHUP handlers (idempotent).
  static void installSignalCleanup();

  /// @p message with every staged path this process made replaced by its
  /// target's path: a writer's error names the file the user asked for.
  static std::string withFinalNames(std::string message);

 private:
  struct File {
    std::string final, staged;
  };
  struct Directory {
    std::string final, staged;
    std::function<bool(const std::string&)> ownsEntry;
  };
  void commitFiles(std::vector<std::pair<std::string, std::string>>& done);
  void rollback(const std::vector<std::pair<std::string, std::string>>& done);
  void removeBackups();

  std::vector<File> files_;
  std::vector<Directory> dirs_;
  std::vector<std::string> createdDirs_;  // by ensureDirectory, outermost first
  std::vector<std::string> backups_;      // replaced targets during commit
  bool committed_ = false;
};

/// The checked write of every output file (the library's): staged outputs are
/// written with it too.
using fml_io::writeFileChecked;

}  // namespace eikon::apps
