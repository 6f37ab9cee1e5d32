#pragma once
// Progress on stderr: stage, step, simulated time, steps/s and ETA. A redrawn bar on a terminal,
// a plain line every 10 s otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace mhdem {

// The rate and the time left of a stage from what this process did in it: `steps` and
// `fraction` now, `steps_at_start` and `fraction_at_start` when it began or resumed the stage
// (a resumed stage's earlier steps took no time here), `wall_s` since then.
struct ProgressEstimate {
  double steps_per_s = 0.0;
  double eta_s = -1.0; // negative: unknown (no fraction, or none gained yet)
};
ProgressEstimate estimate_progress(std::int64_t steps, std::int64_t steps_at_start, double fraction,
                                   double fraction_at_start, double wall_s);

class Progress {
public:
  explicit Progress(bool enabled);
  void begin_stage(const std::string& name, int index, int count);
  // After begin_stage, for a stage continued from a checkpoint: the steps it had done and the
  // share of it that was done (negative = unknown), which the rate and ETA then leave out.
  void resume_stage(std::int64_t stage_steps, double fraction);
  // fraction: estimated share of the stage done, in [0, 1] (negative = unknown).
  void update(std::int64_t stage_steps, double sim_time, double fraction);
  void end_stage(const std::string& reason);

private:
  using Clock = std::chrono::steady_clock;
  void print(std::int64_t stage_steps, double sim_time, double fraction, bool final_line);

  bool enabled_;
  bool tty_;
  std::string stage_;
  int index_ = 0, count_ = 0;
  Clock::time_point stage_start_, last_print_;
  std::int64_t steps_at_start_ = 0;
  double fraction_at_start_ = 0.0;
  bool resumed_ = false;
};

} // namespace mhdem
