// Terminal output of the mmsim CLI: a '\r'-updated status line and plain-text tables.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace mm::cli {

/// True if `stream` is a terminal (progress lines are only drawn there; logs stay clean).
bool IsTerminal(std::FILE* stream);

/// One status line on stderr, redrawn in place with '\r'. Updates are throttled to 10 Hz
/// (the runner reports every 0.1 s of simulated time, i.e. thousands of times per second at
/// high real-time factors). Not thread-safe: draw from one thread.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  ~ProgressLine() { Clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  /// Redraws the line unless the last redraw was less than 0.1 s ago (force: always).
  void Update(const std::string& text, bool force = false);
  /// Erases the line (before printing anything else to the terminal).
  void Clear();

 private:
  bool enabled_;
  std::size_t width_ = 0;  // chars on screen, to blank a shorter redraw
  std::chrono::steady_clock::time_point last_{};
};

/// printf-style formatting into a std::string.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// A metric value for tables: "%.6g".
std::string FormatValue(double value);

/// Left-aligned text table with a header row and a rule under it, two spaces between columns.
std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows,
                  const std::string& indent = "");

}  // namespace mm::cli
