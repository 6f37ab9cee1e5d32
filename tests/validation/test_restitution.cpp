// Two-disk normal impact: the measured coefficient of restitution equals the configured e.
// The loading/unloading hysteresis (K_n/K_un = 0.95) is on: with calibration "exact" the dashpot
// ratio r_n is chosen for the whole normal law (hysteresis, dashpot, no-attraction clip), so the
// test checks that the DEM step reproduces e, not only the dashpot.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

double measured_restitution(double e, RestitutionCalibration calibration) {
  Scene s = test::basic_scene();
  s.effects.viscous_damping = true;
  s.damping.restitution = e;
  s.damping.calibration = calibration;
  s.time_step.safety = 0.02; // about 100 steps per contact: discretisation error << 1 %
  InitialParticles init = test::two_disks(3.9e-3, 3.0e-3, 1e-5);
  const double v = 0.1;
  init.vx = {v, -v};
  init.vy = {0.0, 0.0};
  init.omega = {0.0, 0.0};
  Simulation sim(s, init);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    const bool touching = sim.pairs.normal_force[0] > 0.0;
    touched = touched || touching;
    if (touched && !touching) break;
  }
  EXPECT_TRUE(touched);
  const double approach = 2.0 * v;
  const double separation = sim.particles.vx[1] - sim.particles.vx[0];
  // Slots may be reordered spatially: take the separation speed regardless of slot order.
  return std::abs(separation) / approach;
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, ImpactReproducesConfiguredCoefficient) {
  const double e = GetParam();
  EXPECT_NEAR(measured_restitution(e, RestitutionCalibration::exact), e, 0.01 * e); // issue: 1 %
}

INSTANTIATE_TEST_SUITE_P(ThreeValues, Restitution, ::testing::Values(0.3, 0.5, 0.9));

TEST(RestitutionEq25, PaperFormulaOverestimatesBecauseOfClipAndHysteresis) {
  // Documented deviation (docs/model.md): Eq. 25 ignores the no-attraction clip, so the measured
  // e is higher than requested (0.3 -> about 0.39).
  const double e = measured_restitution(0.3, RestitutionCalibration::paper_eq25);
  EXPECT_GT(e, 0.35);
  EXPECT_LT(e, 0.43);
}

} // namespace
} // namespace mhdem
