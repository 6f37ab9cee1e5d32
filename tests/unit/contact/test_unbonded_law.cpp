#include <gtest/gtest.h>

#include <cmath>

#include "contact/restitution.hpp"
#include "contact/unbonded_law.hpp"

namespace mhdem::contact {
namespace {

TEST(HystereticNormal, LoadingFollowsKnAndUnloadingFollowsKun) {
  const double kn = 6e8, kun = kn / 0.95;
  double dmax = 0.0;
  EXPECT_DOUBLE_EQ(hysteretic_normal_force(1e-5, dmax, kn, kun), kn * 1e-5);
  EXPECT_DOUBLE_EQ(dmax, 1e-5);
  // Unloading to 0.5e-5: F = kun (delta - delta0), delta0 = dmax (1 - kn/kun) = 0.05e-5.
  const double f = hysteretic_normal_force(0.5e-5, dmax, kn, kun);
  EXPECT_NEAR(f, kun * (0.5e-5 - 0.05e-5), 1e-9 * f); // 1e-9: rounding of the two products
  EXPECT_DOUBLE_EQ(dmax, 1e-5);
  // Below delta0 the spring carries nothing (no tension).
  EXPECT_EQ(hysteretic_normal_force(0.04e-5, dmax, kn, kun), 0.0);
}

// Velocity Verlet does the trapezoid work (F_old + F_new) increment / 2 on a spring over a step;
// normal_kink_work is what that leaves after the stored-energy change and the hysteresis loss.
TEST(NormalKinkWork, ClosingTakesHalfTheForceTimesTheGapOpeningGivesItBack) {
  const double kn = 6e8, kun = kn / 0.95;
  // Closing from a gap of 2 um to an overlap of 3 um in one step: trapezoid kn 3e-6 x 5e-6 / 2
  // against the kn (3e-6)^2 / 2 stored + lost, so kn 3e-6 x 2e-6 / 2 = 1.8e-3 J is taken.
  // 1e-12 relative: the rounding of the few products and differences of nearly equal terms.
  EXPECT_NEAR(normal_kink_work(3e-6, 5e-6, 0.0, kn, kun), 1.8e-3, 1.8e-15);
  // Opening past delta_0 = 1e-5 x 0.05 = 5e-7 of a contact loaded to 1e-5: from 1e-6 to -1e-6
  // the spring gives the trapezoid kun (1e-6 - 5e-7) x 2e-6 / 2 but stored only
  // kun (5e-7)^2 / 2, so the disks gain kun 5e-7 x (-1e-6 - 5e-7) / 2 (< 0 in the ledger).
  const double opening = 0.5 * kun * 5e-7 * (-1e-6 - 5e-7);
  EXPECT_NEAR(normal_kink_work(-1e-6, -2e-6, 1e-5, kn, kun), opening, 1e-12 * -opening);
  // Reloading past delta_max = 1e-5 from 9e-6 to 1.1e-5: the force bends from kun to kn at
  // delta_max, so the trapezoid differs from the exact integral of the law (the stored change
  // plus the loss), by about -(kun - kn)(1e-6)^2 / 4 = -7.9e-6 J. 1e-9 relative: the rounding
  // of terms ~0.06 J that cancel to it.
  const double d0 = 1e-5 * (1.0 - kn / kun);
  const double f_old = kun * (9e-6 - d0), f_new = kn * 1.1e-5;
  const double exact = 0.5 * kun * ((1e-5 - d0) * (1e-5 - d0) - (9e-6 - d0) * (9e-6 - d0)) +
                       0.5 * kn * (1.1e-5 * 1.1e-5 - 1e-10);
  const double reload = 0.5 * (f_old + f_new) * 2e-6 - exact;
  EXPECT_NEAR(normal_kink_work(1.1e-5, 2e-6, 1e-5, kn, kun), reload, 1e-9 * std::abs(reload));
  // No kink inside the step (loading, unloading, apart): nothing.
  EXPECT_EQ(normal_kink_work(2e-6, 1e-6, 1e-6, kn, kun), 0.0);  // loading along kn
  EXPECT_EQ(normal_kink_work(4e-6, -1e-6, 1e-5, kn, kun), 0.0); // unloading along kun
  EXPECT_EQ(normal_kink_work(-1e-6, -1e-6, 0.0, kn, kun), 0.0); // apart
}

TEST(Coulomb, SlidesAtExactlyMuTimesNormalForce) {
  double fs = 0.0;
  const double fn = 1234.5, mu = 0.5;
  EXPECT_FALSE(tangential_force(fs, 1e-7, 4e8, mu, fn)); // 40 N < 617 N: elastic
  EXPECT_DOUBLE_EQ(fs, -40.0);
  EXPECT_TRUE(tangential_force(fs, 1e-4, 4e8, mu, fn));
  EXPECT_EQ(fs, -mu * fn); // exact: the slider sets the limit value itself
  EXPECT_TRUE(tangential_force(fs, -1e-3, 4e8, mu, fn));
  EXPECT_EQ(fs, mu * fn);
}

TEST(Rolling, MomentSaturatesAtStripLimit) {
  const double kn = 6e8, beta = 0.5, rbar = 3.9e-3, fn = 8000.0;
  const double km = rolling_stiffness(kn, beta, rbar);
  EXPECT_NEAR(km, 190.1, 0.1); // physics.md §2.3 quotes K_m^p ~ 190 N m/rad for R = 3.9 mm
  const double limit = rolling_limit(fn, beta, rbar);
  EXPECT_DOUBLE_EQ(limit, fn * beta * rbar / 6.0);
  double m = 0.0;
  EXPECT_FALSE(rolling_moment(m, 1e-3, km, limit));
  EXPECT_DOUBLE_EQ(m, -km * 1e-3);
  EXPECT_TRUE(rolling_moment(m, 1.0, km, limit));
  EXPECT_EQ(m, -limit);
}

TEST(Restitution, Eq25MatchesPhysicsReferenceValues) {
  // physics.md §3: e = 0.5 -> 0.215, 0.7 -> 0.113, 0.3 -> 0.358 (three digits quoted).
  EXPECT_NEAR(damping_ratio_eq25(0.5), 0.215, 5e-4);
  EXPECT_NEAR(damping_ratio_eq25(0.7), 0.113, 5e-4);
  EXPECT_NEAR(damping_ratio_eq25(0.3), 0.358, 5e-4);
}

TEST(Restitution, HysteresisAloneGivesSqrtOfStiffnessRatio) {
  // physics.md §2.1: e = sqrt(kn/kun). 1e-4: the integrator's resolution of the impact.
  EXPECT_NEAR(restitution_of_law(0.0, 0.95), std::sqrt(0.95), 1e-4);
}

TEST(Restitution, ExactCalibrationRoundTrips) {
  for (double e : {0.3, 0.5, 0.9}) {
    const double rn = damping_ratio_exact(e, 0.95);
    EXPECT_NEAR(restitution_of_law(rn, 0.95), e, 1e-6) << e; // bisection tolerance
  }
  EXPECT_THROW(damping_ratio_exact(0.99, 0.95), std::invalid_argument); // above sqrt(0.95)
}

} // namespace
} // namespace mhdem::contact
