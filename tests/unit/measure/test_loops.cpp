#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/loops.hpp"

namespace mhdem::measure {
namespace {

// q = q_a sin(wt), eps = eps_a sin(wt - phi) (+ a drift): an ellipse with E_d = q_a/eps_a and
// lambda_d = A_L/(4 pi A_T) = (pi q_a eps_a sin phi)/(4 pi q_a eps_a / 2) = sin(phi)/2.
struct Loop {
  std::vector<double> t, q, eps, boundaries;
};

Loop synthetic(double qa, double ea, double phi, double drift_per_cycle, int cycles, int samples) {
  Loop l;
  const double w = 2.0 * std::numbers::pi;
  for (int k = 0; k < cycles * samples; ++k) {
    const double t = static_cast<double>(k) / samples;
    l.t.push_back(t);
    l.q.push_back(qa * std::sin(w * t));
    l.eps.push_back(ea * std::sin(w * t - phi) + drift_per_cycle * t);
  }
  for (int c = 0; c <= cycles; ++c) l.boundaries.push_back(c);
  return l;
}

TEST(Loops, EllipseGivesModulusAndDampingRatio) {
  for (double phi : {0.05, 0.2, 0.5}) {
    const Loop l = synthetic(2.0e6, 2.5e-3, phi, 0.0, 3, 400);
    const CycleTable t = analyse_cycles(l.t, l.q, l.eps, l.boundaries);
    ASSERT_EQ(t.cycle.size(), 3u);
    for (std::size_t c = 0; c < 3; ++c) {
      // 0.5 %: the tolerance; 400 samples per cycle put the polygon error near 1e-4.
      EXPECT_NEAR(t.modulus[c], 2.0e6 / 2.5e-3, 0.005 * 2.0e6 / 2.5e-3);
      EXPECT_NEAR(t.damping_ratio[c], std::sin(phi) / 2.0, 0.005 * std::sin(phi) / 2.0);
    }
  }
}

TEST(Loops, DriftingLoopsKeepModulusAndDampingRatio) {
  // A ratcheting specimen: the strain drifts by 0.4 % of its amplitude per cycle. The loop no
  // longer closes (the shoelace closes it with a short chord) and the strain range widens by the
  // drift, 0.2 % of it here: both measures stay within the 0.5 % of the closed forms.
  const double qa = 1.0e6, ea = 2.0e-3;
  for (double phi : {0.1, 0.3}) {
    const Loop l = synthetic(qa, ea, phi, 0.004 * ea, 4, 800);
    const CycleTable t = analyse_cycles(l.t, l.q, l.eps, l.boundaries);
    ASSERT_EQ(t.cycle.size(), 4u);
    for (std::size_t c = 0; c < t.cycle.size(); ++c) {
      EXPECT_NEAR(t.modulus[c], qa / ea, 0.005 * qa / ea);
      EXPECT_NEAR(t.damping_ratio[c], std::sin(phi) / 2.0, 0.005 * std::sin(phi) / 2.0);
      EXPECT_GT(t.eps_min[c], t.eps_min[0] - 1e-12); // the drift is visible in the table
    }
  }
}

} // namespace
} // namespace mhdem::measure
