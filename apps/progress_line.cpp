#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace eikon::apps {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled) {}

ProgressLine::~ProgressLine() { clear(); }

bool ProgressLine::wanted(bool json) { return !json && isatty(STDERR_FILENO) == 1; }

void ProgressLine::stage(std::string_view label) {
  label_ = label;
  show(label_);
}

void ProgressLine::note(std::string_view line) {
  if (!enabled_) return;
  clear();
  std::fprintf(stderr, "%.*s\n", static_cast<int>(line.size()), line.data());
}

void ProgressLine::progress(const solvers::SolveProgress& p) {
  if (!enabled_ || sinceShown_.seconds() < 0.1) return;
  char text[160];
  if (p.acceptedCells > 0 && p.passableCells > 0) {
    std::snprintf(text, sizeof text, ": %.0f %% of %lld cells, %.1f s", 100.0 * static_cast<double>(p.acceptedCells) /
                  static_cast<double>(p.passableCells), static_cast<long long>(p.passableCells), total_.seconds());
  } else {
    std::snprintf(text, sizeof text, ": iteration %lld, %.1f s", static_cast<long long>(p.iterations), total_.seconds());
  }
  show(label_ + text);
}

void ProgressLine::show(const std::string& text) {
  if (!enabled_) return;
  std::string line = "\r" + text;
  // Blank what a longer previous line left.
  if (text.size() < shownWidth_) line.append(shownWidth_ - text.size(), ' ');
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  shownWidth_ = text.size();
  sinceShown_.restart();
}

void ProgressLine::clear() {
  if (!enabled_ || shownWidth_ == 0) return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(shownWidth_), "");
  std::fflush(stderr);
  shownWidth_ = 0;
}

}  // namespace eikon::apps
