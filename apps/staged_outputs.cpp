#include "staged_outputs.hpp"

#include "eikon/error.hpp"

#include <filesystem>

namespace eikon::apps {

StagedOutputs::~StagedOutputs() {
  std::error_code ignored;
  for (const auto& f : finals_) std::filesystem::remove(f + ".partial", ignored);
}

std::string StagedOutputs::stage(const std::string& finalPath) {
  finals_.push_back(finalPath);
  return finalPath + ".partial";
}

void StagedOutputs::commit() {
  for (const auto& f : finals_) {
    std::error_code ec;
    std::filesystem::rename(f + ".partial", f, ec);
    if (ec) throw IoError("cannot write '" + f + "': " + ec.message());
  }
  finals_.clear();
}

}  // namespace eikon::apps
