#pragma once
// Progress of the long commands (learn, arm, lasa, bench) on stderr: one line,
// rewritten in place, while stderr is a terminal and the command prints no
// JSON; nothing otherwise, so logs and pipes stay clean.

#include "eikon/engine/stopwatch.hpp"
#include "eikon/solvers/eikonal_solver.hpp"

#include <string>
#include <string_view>

namespace eikon::apps {

/// A solve observer that shows the current stage and the running solve's
/// progress, at most ten times a second; it never cancels (Ctrl-C ends the
/// command, and its staged outputs are removed).
class ProgressLine final : public solvers::SolveObserver {
 public:
  /// Shown only if @p enabled; see wanted().
  explicit ProgressLine(bool enabled);
  ~ProgressLine() override;
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Whether a command should show progress: stderr is a terminal and @p json is off.
  static bool wanted(bool json);

  /// The observer to hand SolveOptions: this line if shown, else none.
  solvers::SolveObserver* observer() { return enabled_ ? this : nullptr; }

  /// Names what the command is doing now ("shape 3/30: Angle", "second wave").
  void stage(std::string_view label);
  /// A finished step's line: printed on a line of its own (when shown).
  void note(std::string_view line);

  void progress(const solvers::SolveProgress& p) override;

 private:
  void show(const std::string& text);
  void clear();

  bool enabled_;
  std::string label_;
  engine::Stopwatch sinceShown_;
  engine::Stopwatch total_;
  std::size_t shownWidth_ = 0;
};

}  // namespace eikon::apps
