#pragma once
// A progress line on standard error for any run over about a second (synth, Pareto, sweep,
// report --uncertainty, fit, campaign, drive, dimension), on a terminal only: a bar when the total
// is known, the count and the time otherwise. Redrawn at most ten times a second and erased when
// the run ends, so the output and any error line stay clean.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace terramech::cli {

class ProgressLine {
 public:
  /// A line labelled `label` (e.g. "sweep") counting `what` (e.g. "designs"); drawn only when
  /// standard error is a terminal.
  ProgressLine(std::string label, std::string what);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { erase(); }

  /// `done` of `total` (0: not known); safe to call from several threads.
  void update(std::size_t done, std::size_t total = 0);

  /// One more of an unknown total.
  void tick();

  /// Removes the line (before an error message or the output).
  void erase();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(std::size_t done, std::size_t total);

  std::string label_;
  std::string what_;
  bool enabled_;
  bool drawn_ = false;
  std::size_t ticks_ = 0;
  Clock::time_point start_;
  Clock::time_point last_;
  std::mutex mutex_;
};

}  // namespace terramech::cli
