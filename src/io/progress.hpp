#pragma once
// A run's progress on stderr: on a terminal one line rewritten in place
// twice a second; otherwise (a batch job's log) one plain line per
// `batch_interval` seconds of wall time, so a log shows how a run goes.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace poresph {

class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  Progress(bool quiet, double batch_interval)
      : on_(!quiet && batch_interval > 0),
        terminal_(isatty(STDERR_FILENO) != 0),
        interval_(terminal_ ? 0.5 : batch_interval),
        last_(Clock::now()) {}
  // True when a line is due now (and counts it as printed).
  bool due() {
    if (!on_ || std::chrono::duration<double>(Clock::now() - last_).count() < interval_) return false;
    last_ = Clock::now();
    return true;
  }
  void print(const std::string& line) {
    if (terminal_)
      std::fprintf(stderr, "\r%s  ", line.c_str());
    else
      std::fprintf(stderr, "poresph: %s\n", line.c_str());
    printed_ = true;
  }
  // Ends the terminal's line before anything else is printed.
  void finish() {
    if (terminal_ && printed_) std::fprintf(stderr, "\n");
    printed_ = false;
  }

 private:
  bool on_, terminal_;
  double interval_;  // [s]
  Clock::time_point last_;
  bool printed_ = false;
};

}  // namespace poresph
