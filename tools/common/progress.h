#pragma once
// Progress on stderr. On a terminal: one line rewritten in place with '\r', at most every
// `terminal_interval` seconds, finish() ends it. Otherwise (a log): a plain line at most every
// `log_interval` seconds, the first one after that long, and always the final one (`force`, or
// the last update at finish()).
// Disabled: nothing at all (-quiet).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace olsa::tools {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled = true, double terminal_interval = 0.1, double log_interval = 5.0)
      : enabled_(enabled),
        terminal_(::isatty(STDERR_FILENO) == 1),
        interval_(terminal_ ? terminal_interval : log_interval),
        last_(Clock::now()) {}

  bool enabled() const { return enabled_; }
  bool terminal() const { return terminal_; }

  /// Shows `text` unless the previous update is younger than the interval (`force` overrides).
  void update(const std::string& text, bool force = false) {
    if (!enabled_) return;
    const auto now = Clock::now();
    // A terminal shows the first update at once; a log waits an interval for its first line.
    if ((shown_ || !terminal_) && !force && std::chrono::duration<double>(now - last_).count() < interval_) {
      pending_ = text;  // a log's final line, if no later update comes
      return;
    }
    last_ = now;
    shown_ = true;
    pending_.clear();
    if (!terminal_) {
      std::fprintf(stderr, "%s\n", text.c_str());
      std::fflush(stderr);
      return;
    }
    // Pad over a longer previous line.
    std::string line = text;
    if (line.size() < width_) line.append(width_ - line.size(), ' ');
    width_ = text.size();
    std::fprintf(stderr, "\r%s", line.c_str());
    std::fflush(stderr);
  }

  /// Ends the terminal's line (if anything was shown) so that later output starts on a fresh line;
  /// in a log, writes the last update if it was not shown (the final line).
  void finish() {
    if (enabled_ && terminal_ && shown_) std::fprintf(stderr, "\n");
    if (enabled_ && !terminal_ && !pending_.empty()) std::fprintf(stderr, "%s\n", pending_.c_str());
    std::fflush(stderr);
    pending_.clear();
    shown_ = false;
    width_ = 0;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool terminal_;
  double interval_;
  bool shown_ = false;
  std::size_t width_ = 0;
  std::string pending_;
  Clock::time_point last_;
};

}  // namespace olsa::tools
