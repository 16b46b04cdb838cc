#pragma once
// Output files that appear together or not at all.

#include <string>
#include <vector>

namespace eikon::apps {

/// Each output is written to "<path>.partial"; commit() renames them all into
/// place. Outputs not committed (an error on the way) are removed, so a failing
/// command leaves no partial or stale-looking file behind.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  /// The path to write @p finalPath's content to.
  std::string stage(const std::string& finalPath);

  /// Renames every staged file into place; throws eikon::IoError.
  void commit();

 private:
  std::vector<std::string> finals_;
};

}  // namespace eikon::apps
