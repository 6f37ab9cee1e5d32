#include "sim/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mhdem {

Progress::Progress(bool enabled)
    : enabled_(enabled)
    , tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::begin_stage(const std::string& name, int index, int count) {
  stage_ = name;
  index_ = index;
  count_ = count;
  stage_start_ = last_print_ = Clock::now();
  steps_at_start_ = 0;
  fraction_at_start_ = 0.0;
  resumed_ = false;
}

void Progress::resume_stage(std::int64_t stage_steps, double fraction) {
  steps_at_start_ = stage_steps;
  fraction_at_start_ = fraction;
  resumed_ = true;
}

ProgressEstimate estimate_progress(std::int64_t steps, std::int64_t steps_at_start, double fraction,
                                   double fraction_at_start, double wall_s) {
  ProgressEstimate e;
  if (!(wall_s > 0.0)) return e;
  e.steps_per_s = static_cast<double>(steps - steps_at_start) / wall_s;
  // A share unknown at the start (negative) leaves the gain unknown too.
  const double gained = fraction - fraction_at_start;
  if (fraction >= 0.0 && fraction <= 1.0 && fraction_at_start >= 0.0 && gained > 1e-6)
    e.eta_s = wall_s * (1.0 - fraction) / gained;
  return e;
}

void Progress::update(std::int64_t stage_steps, double sim_time, double fraction) {
  if (!enabled_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (tty_ ? 0.25 : 10.0)) return;
  last_print_ = now;
  print(stage_steps, sim_time, fraction, false);
}

void Progress::end_stage(const std::string& reason) {
  if (!enabled_) return;
  const double wall = std::chrono::duration<double>(Clock::now() - stage_start_).count();
  if (tty_) std::fputs("\r\033[K", stderr);
  std::fprintf(stderr, "[%d/%d] %s: done (%s) in %.1f s%s\n", index_ + 1, count_, stage_.c_str(),
               reason.c_str(), wall, resumed_ ? " since the resume" : "");
}

void Progress::print(std::int64_t steps, double sim_time, double fraction, bool final_line) {
  const double wall = std::chrono::duration<double>(Clock::now() - stage_start_).count();
  const ProgressEstimate e =
      estimate_progress(steps, steps_at_start_, fraction, fraction_at_start_, wall);
  const double rate = e.steps_per_s;
  char eta[32] = "?";
  if (e.eta_s >= 0.0) std::snprintf(eta, sizeof eta, "%.0f s", e.eta_s);
  if (tty_) {
    const int width = 24;
    const int filled =
        fraction >= 0.0 ? static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width) : 0;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, fraction >= 0.0 ? '.' : '?');
    std::fprintf(stderr, "\r\033[K[%d/%d] %s [%s] step %lld  t=%.4g s  %.3g steps/s  ETA %s",
                 index_ + 1, count_, stage_.c_str(), bar.c_str(), static_cast<long long>(steps),
                 sim_time, rate, eta);
  } else {
    std::fprintf(stderr, "[%d/%d] %s: step %lld  t=%.4g s  %.3g steps/s  %s%.0f%%  ETA %s\n",
                 index_ + 1, count_, stage_.c_str(), static_cast<long long>(steps), sim_time, rate,
                 fraction >= 0.0 ? "" : "~", 100.0 * std::max(0.0, fraction), eta);
  }
  if (final_line && tty_) std::fputc('\n', stderr);
  std::fflush(stderr);
}

} // namespace mhdem
