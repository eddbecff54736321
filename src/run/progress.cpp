#include "run/progress.hpp"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace wavesph {

Progress::Progress(double t_end, std::FILE* out, double plain_period)
    : t_end_(t_end), out_(out), tty_(out && isatty(fileno(out))), period_(tty_ ? 0.25 : plain_period) {
  start_ = last_ = Clock::now();
}

std::string Progress::format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long total = std::lround(s);
  if (total >= 3600) return fmt::format("{}:{:02}:{:02}", total / 3600, (total / 60) % 60, total % 60);
  return fmt::format("{}:{:02}", total / 60, total % 60);
}

std::string Progress::update(double t, std::uint64_t step, bool force) {
  const auto now = Clock::now();
  if (t_start_ < 0) {
    t_start_ = t;
    step_start_ = step;
  }
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (!force && since_last < period_) return "";
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? static_cast<double>(step - step_start_) / wall : 0;
  const double sim_rate = wall > 0 ? (t - t_start_) / wall : 0;
  const double eta = sim_rate > 0 ? (t_end_ - t) / sim_rate : NAN;
  const std::string line =
      fmt::format("t = {:.4f} / {:g} s ({:4.1f} %)  step {}  {:.0f} steps/s  elapsed {}  ETA {}", t, t_end_,
                  100.0 * t / t_end_, step, rate, format_duration(wall), format_duration(eta));
  if (out_) {
    if (tty_) {
      std::fprintf(out_, "\r%s\033[K", line.c_str());
      dirty_ = true;
    } else {
      std::fprintf(out_, "%s\n", line.c_str());
    }
    std::fflush(out_);
  }
  return line;
}

void Progress::finish() {
  if (out_ && tty_ && dirty_) std::fputc('\n', out_);
  dirty_ = false;
}

}  // namespace wavesph
