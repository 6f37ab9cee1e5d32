// The cyclic stage's progress: the share of its stress path 0 -> +q_cyc, then N times
// +q_cyc -> -q_cyc -> +q_cyc, as the runner's state (q / q_cyc, boundaries, direction) gives it.

#include <gtest/gtest.h>

#include "sim/cyclic_progress.hpp"

namespace mhdem {
namespace {

// The whole path of a 3-cycle stage in steps of 0.01 q_cyc, the runner's state updated as in
// cyclic_step (a boundary at each +q_cyc reversal): the fraction rises by the same amount every
// step (the path is uniform in q) from 0 to 1, and reaches (1 + 4k) / 13 at the (k+1)-th boundary.
TEST(CyclicProgress, RisesUniformlyAlongTheStressPathToOne) {
  constexpr int kCycles = 3;
  constexpr double kStep = 0.01; // of q_cyc
  const double total = 1.0 + 4.0 * kCycles;
  std::size_t boundaries = 0;
  bool unloading = false;
  double q = 0.0, previous = cyclic_path_fraction(q, boundaries, unloading, kCycles);
  EXPECT_EQ(previous, 0.0);
  int steps = 0;
  while (!(boundaries == kCycles + 1)) {
    q += unloading ? -kStep : kStep;
    ++steps;
    const double q_here = q;
    if (!unloading && q >= 1.0 - 1e-9) { // +q_cyc reversal
      ++boundaries;
      unloading = true;
      q = 1.0;
      EXPECT_NEAR(cyclic_path_fraction(q, boundaries, unloading, kCycles),
                  (1.0 + 4.0 * static_cast<double>(boundaries - 1)) / total, 1e-12);
    } else if (unloading && q <= -1.0 + 1e-9) {
      unloading = false;
      q = -1.0;
    }
    const double f = cyclic_path_fraction(q_here, boundaries, unloading, kCycles);
    // Rounding of q's sum over 1300 steps: far below the step's 0.01 / 13.
    EXPECT_NEAR(f - previous, kStep / total, 1e-9) << "step " << steps;
    previous = f;
  }
  EXPECT_NEAR(previous, 1.0, 1e-9);
  EXPECT_EQ(steps, 1300); // 13 q_cyc of path
}

// Overshoot past a reversal (the servo reverses on the first step beyond +-q_cyc) and a start
// below zero stay inside the fraction's range and do not run backwards.
TEST(CyclicProgress, OvershootAndNegativeStartStayInRange) {
  EXPECT_EQ(cyclic_path_fraction(-0.2, 0, false, 5), 0.0);
  EXPECT_NEAR(cyclic_path_fraction(1.05, 1, true, 5), 1.0 / 21.0, 1e-15); // just reversed
  EXPECT_NEAR(cyclic_path_fraction(-1.05, 1, false, 5), 3.0 / 21.0, 1e-15);
  EXPECT_EQ(cyclic_path_fraction(1.2, 6, true, 5), 1.0);
}

} // namespace
} // namespace mhdem
