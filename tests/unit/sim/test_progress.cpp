// The progress line's rate and ETA count only what this process did in the stage: a stage
// resumed from a checkpoint must not report its earlier steps as done in no time.
#include <gtest/gtest.h>

#include "sim/progress.hpp"

namespace {

using mhdem::estimate_progress;

// The estimates are a division or two of exact inputs: a few ulps.
constexpr double kRoundoff = 1e-12;

TEST(Progress, FreshStageRateAndEtaFromItsStart) {
  // 30 000 steps in 60 s, a quarter of the stage: 500 steps/s, three quarters left at that pace.
  const auto e = estimate_progress(30000, 0, 0.25, 0.0, 60.0);
  EXPECT_NEAR(e.steps_per_s, 500.0, 500.0 * kRoundoff);
  EXPECT_NEAR(e.eta_s, 180.0, 180.0 * kRoundoff);
}

TEST(Progress, ResumedStageLeavesOutItsEarlierSteps) {
  // Resumed at step 1 000 000 (40 % done); 5 000 steps and 0.2 % of the stage in the 10 s
  // since: 500 steps/s (not 100 500), and 59.8 % left at 0.02 %/s is 2990 s (not 15 s).
  const auto e = estimate_progress(1005000, 1000000, 0.402, 0.4, 10.0);
  EXPECT_NEAR(e.steps_per_s, 500.0, 500.0 * kRoundoff);
  // The ETA divides by 0.402 - 0.4, whose cancellation leaves at most ~3e-14 relative of the
  // decimals' binary rounding: inside kRoundoff.
  EXPECT_NEAR(e.eta_s, 2990.0, 2990.0 * kRoundoff);
}

TEST(Progress, UnknownFractionOrNoneGainedHasNoEta) {
  EXPECT_LT(estimate_progress(100, 0, -1.0, 0.0, 5.0).eta_s, 0.0);  // the stage's end unknown
  EXPECT_LT(estimate_progress(100, 50, 0.3, 0.3, 5.0).eta_s, 0.0);  // nothing gained yet
  EXPECT_LT(estimate_progress(100, 0, 0.5, 0.0, 0.0).eta_s, 0.0);   // no time yet
  EXPECT_LT(estimate_progress(100, 50, 0.5, -1.0, 5.0).eta_s, 0.0); // share unknown at resume
  EXPECT_EQ(estimate_progress(100, 0, 0.5, 0.0, 0.0).steps_per_s, 0.0);
}

} // namespace
