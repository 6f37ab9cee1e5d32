#pragma once
// Where a run's time goes (`mhdem run --timings`): wall time per part of the step, so that the
// cost of an accuracy setting can be attributed (docs/accuracy.md). Off by default: each lap is
// then one branch.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mhdem {

enum class StepPhase : std::size_t {
  neighbours,  // cell-list rebuilds and the automatic time step they re-derive
  contacts,    // disk-disk and disk-wall forces and their gather
  bonds,       // MH bond forces, breakage and its bookkeeping
  fluid,       // pore-fluid update and its forces on disks and walls
  integration, // velocity Verlet kicks and drift, local damping, wall servo and motion
  recorders,   // measurements: series values, snapshots, energy accounting, outputs.record
  output,      // result and checkpoint writing, progress display
  control,     // stage logic: end criteria, reversals, generation
  count
};

constexpr std::array<std::string_view, static_cast<std::size_t>(StepPhase::count)> kStepPhaseNames{
    "neighbours", "contacts", "bonds", "fluid", "integration", "recorders", "output", "control"};

// Lap timer: lap(phase) books the time since the previous lap to `phase`, so consecutive parts of
// a step are attributed without nesting.
class StepTimings {
public:
  using Clock = std::chrono::steady_clock;

  void enable() {
    enabled_ = true;
    last_ = Clock::now();
  }
  bool enabled() const { return enabled_; }
  void lap(StepPhase phase) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    seconds_[static_cast<std::size_t>(phase)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  // The time since the previous lap shared among parts that ran at the same time on different
  // threads (the fluid's pressure solve beside the contact passes), in proportion to the thread
  // time each took: the parts still add up to the wall time.
  template <std::size_t N>
  void lap_shared(const std::array<StepPhase, N>& phases, const std::array<double, N>& work) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_).count();
    double total = 0.0;
    for (double w : work) total += w;
    for (std::size_t k = 0; k < N; ++k)
      seconds_[static_cast<std::size_t>(phases[k])] +=
          total > 0.0 ? elapsed * work[k] / total : elapsed / static_cast<double>(N);
    last_ = now;
  }
  void count_step() { steps_ += enabled_ ? 1 : 0; }
  std::int64_t steps() const { return steps_; }
  double seconds(StepPhase phase) const { return seconds_[static_cast<std::size_t>(phase)]; }
  double total() const {
    double sum = 0.0;
    for (double s : seconds_) sum += s;
    return sum;
  }

private:
  bool enabled_ = false;
  Clock::time_point last_{};
  std::int64_t steps_ = 0;
  std::array<double, static_cast<std::size_t>(StepPhase::count)> seconds_{};
};

} // namespace mhdem
