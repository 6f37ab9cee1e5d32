// Two disks colliding head-on with a normal dashpot and the Walton–Braun law: the energy ledger
// must close the discrete energy identity of velocity Verlet (docs/robustness.md, "Energy
// balance"). Without the kink term (energy_contact_kinks) the balance misses what the
// integrator takes at contact closing beyond what the spring stores, O((omega dt)^2).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

struct Collision {
  double e0 = 0.0, e1 = 0.0; // kinetic + elastic before and after [J]
  measure::EnergyLedger ledger;
};

// 5 mm disks at 0.5 m/s each, starting `gap` apart; run until they are apart again.
Collision collide(double safety, double gap) {
  Scene s = test::basic_scene(0.1);
  s.particle.friction = 0.0;
  s.particle.kn_over_kun = 0.95;
  s.effects.viscous_damping = true;
  s.damping.restitution = 0.5;
  s.outputs.record.energy = true;
  s.time_step.safety = safety;
  InitialParticles p = test::two_disks(5e-3, 5e-3, gap);
  p.vx = {0.5, -0.5};
  p.vy = {0.0, 0.0};
  p.omega = {0.0, 0.0};
  Simulation sim(s, p);
  Collision c;
  c.e0 = sim.kinetic_energy() + sim.elastic_energy();
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    sim.step();
    const double d = sim.particles.x[1] - sim.particles.x[0];
    touched = touched || d < 1e-2;
    if (touched && d > 1e-2 + 2e-5) break;
  }
  c.e1 = sim.kinetic_energy() + sim.elastic_energy();
  c.ledger = sim.energy;
  return c;
}

TEST(EnergyKinks, HeadOnDampedCollisionBalancesToRounding) {
  // 20 starting gaps (phases of the closing step within dt), default step (safety 0.2).
  double residual = 0.0, without_kinks[2] = {0.0, 0.0}, kinks = 0.0, e0 = 0.0;
  for (int n = 0; n < 20; ++n) {
    const double gap = 1e-4 * (1.0 + 0.0137 * n);
    for (int h = 0; h < 2; ++h) {
      const Collision c = collide(h == 0 ? 0.2 : 0.1, gap);
      const double loss = c.e0 - c.e1;
      without_kinks[h] += loss - (c.ledger.dissipated() - c.ledger.contact_kinks);
      if (h == 0) {
        residual += loss - c.ledger.dissipated();
        kinks += c.ledger.contact_kinks;
        e0 += c.e0;
      }
    }
  }
  std::printf("per E0: residual %.3g, kinks %.4g, without kinks %.4g (safety 0.2) %.4g (0.1)\n",
              residual / e0, kinks / e0, without_kinks[0] / e0, without_kinks[1] / e0);
  // Head-on, the normal does not turn and the overlap increment is exact: what is left is the
  // rounding of ~2000 steps of sums of ~1e-3 J terms (measured ~1e-14 of E0).
  EXPECT_LT(std::abs(residual), 1e-11 * e0);
  // The term itself: the closing step takes kn delta_1 g / 2 (g the gap left at the step before
  // contact, delta_1 the first overlap), the opening step gives back less (slower after the
  // dashpot): measured 0.73 % of E0 at safety 0.2; 0.5-1 % covers the phase sample.
  EXPECT_GT(kinks, 0.005 * e0);
  EXPECT_LT(kinks, 0.01 * e0);
  // The old books (no kink term) are off by it, second order in dt: a half step leaves a
  // quarter (the ratio 4 to within 10 %: 20 phases do not average the onset term exactly).
  EXPECT_NEAR(without_kinks[0] / without_kinks[1], 4.0, 0.4);
}

} // namespace
} // namespace mhdem
