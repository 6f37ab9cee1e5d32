#pragma once
// Progress on stderr: stage, step, simulated time, steps/s and ETA. A redrawn bar on a terminal,
// a plain line every 10 s otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace mhdem {

class Progress {
public:
  explicit Progress(bool enabled);
  void begin_stage(const std::string& name, int index, int count);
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
  std::int64_t last_steps_ = 0;
  double last_time_ = 0.0;
};

} // namespace mhdem
