#include <gtest/gtest.h>

#include <thread>

#include "sim/step_timings.hpp"

namespace mhdem {
namespace {

TEST(StepTimings, ASharedLapSplitsTheWallTimeByWork) {
  // The fluid's solve beside the contact passes: the lap's wall time goes to the parts in
  // proportion to the thread time each took, and the parts still add up to the wall time
  // (to rounding: 1e-12 s).
  using Clock = StepTimings::Clock;
  StepTimings t;
  const Clock::time_point before = Clock::now();
  t.enable();
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  t.lap(StepPhase::integration);
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  t.lap_shared<3>({StepPhase::fluid, StepPhase::contacts, StepPhase::bonds}, {2.0, 1.0, 1.0});
  const double outside = std::chrono::duration<double>(Clock::now() - before).count();
  const double shared =
      t.seconds(StepPhase::fluid) + t.seconds(StepPhase::contacts) + t.seconds(StepPhase::bonds);
  EXPECT_GE(shared, 3e-3); // slept at least that long
  EXPECT_NEAR(t.seconds(StepPhase::fluid), 0.5 * shared, 1e-12);
  EXPECT_NEAR(t.seconds(StepPhase::contacts), 0.25 * shared, 1e-12);
  EXPECT_NEAR(t.seconds(StepPhase::bonds), 0.25 * shared, 1e-12);
  // The laps cover the time from enable to the last lap, all of it and no more: within the
  // clock readings taken around them (two extra readings, far below 1 ms).
  EXPECT_LE(t.total(), outside);
  EXPECT_GE(t.total(), outside - 1e-3);
  // No work measured (a clock too coarse): equal parts, none lost.
  t.lap_shared<2>({StepPhase::recorders, StepPhase::output}, {0.0, 0.0});
  EXPECT_EQ(t.seconds(StepPhase::recorders), t.seconds(StepPhase::output));
  // Disabled: nothing booked.
  StepTimings off;
  off.lap_shared<1>({StepPhase::fluid}, {1.0});
  EXPECT_EQ(off.total(), 0.0);
}

} // namespace
} // namespace mhdem
