// The progress display of a long run: simulated time, step rate and ETA. On a terminal one line
// rewritten in place a few times a second; otherwise (a log, a batch job) a plain line every
// `plain_period` seconds of wall time.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace wavesph {

class Progress {
 public:
  Progress(double t_end, std::FILE* out, double plain_period = 10.0);
  // Called after each step; prints when due. Returns the line printed, or "" when nothing was.
  std::string update(double t, std::uint64_t step, bool force = false);
  // Ends the in-place line (prints a newline on a terminal).
  void finish();
  static std::string format_duration(double seconds);

 private:
  using Clock = std::chrono::steady_clock;
  double t_end_;
  std::FILE* out_;
  bool tty_;
  double period_;
  Clock::time_point start_, last_;
  double t_start_ = -1;
  std::uint64_t step_start_ = 0;
  bool dirty_ = false;
};

}  // namespace wavesph
