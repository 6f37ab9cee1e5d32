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
