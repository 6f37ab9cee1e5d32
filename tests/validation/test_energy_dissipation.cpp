// Energy bookkeeping of record: [energy] (docs/model.md "Energy terms"): for a system whose only
// losses are the dashpots (frictionless disks and walls, no hysteresis, no local damping, walls
// fixed), the dissipated work equals the loss of kinetic + elastic energy.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <omp.h>

#include "core/particle_generator.hpp"
#include "core/thread_team.hpp"
#include "sim/simulation.hpp"
#include "support/test_scene.hpp"
#include "support/thread_settings.hpp"

namespace mhdem {
namespace {

Scene dashpot_scene() {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.1, 0.0, 0.1};
  s.particles.count = 120;
  s.particle.friction = 0.0;    // no Coulomb slip (and no tangential force at all)
  s.particle.kn_over_kun = 1.0; // no normal hysteresis
  s.wall.friction = 0.0;
  s.effects.viscous_damping = true;
  s.damping.restitution = 0.5;
  s.outputs.record.energy = true;
  // Half the default step (safety 0.2): the integrator's own O((omega dt)^2) energy error per
  // collision, 0.6 % of the loss at the default step, is then 4 x smaller (see the checks).
  s.time_step.safety = 0.1;
  return s;
}

InitialParticles moving_disks(const Scene& s) {
  InitialParticles p = generate_particles(s.particles, s.box, 7);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5); // [m/s]
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx.push_back(u(rng));
    p.vy.push_back(u(rng));
    p.omega.push_back(0.0);
  }
  return p;
}

TEST(EnergyValidation, DashpotWorkEqualsLossOfMechanicalEnergy) {
  const Scene s = dashpot_scene();
  Simulation sim(s, moving_disks(s));
  const double e0 = sim.kinetic_energy() + sim.elastic_energy();
  sim.advance(30000);
  const double e1 = sim.kinetic_energy() + sim.elastic_energy();
  const measure::EnergyLedger& e = sim.energy;
  const double loss = e0 - e1;
  std::printf("E0 %.6g J, E1 %.6g J, loss %.6g J, dashpots n %.6g t %.6g r %.6g, slip %.3g, "
              "boundary %.3g\n",
              e0, e1, loss, e.dashpot_normal, e.dashpot_tangential, e.dashpot_rolling, e.slip,
              e.boundary_work);
  ASSERT_GT(loss, 0.5 * e0); // many collisions at e = 0.5: most of the energy is gone
  EXPECT_EQ(e.slip, 0.0);
  EXPECT_EQ(e.local_damping, 0.0);
  EXPECT_EQ(e.boundary_work, 0.0); // walls fixed
  // The tolerance: 0.5 %. The work F_k . v_k dt is second order in dt, as is the energy
  // error of velocity Verlet itself; their sum is 0.64 % at the default step and ~0.16 % here.
  EXPECT_NEAR(e.dissipated(), loss, 0.005 * loss);
}

TEST(EnergyValidation, FrictionalDampedSystemBalancesWithSlipAndLocalDamping) {
  Scene s = dashpot_scene();
  s.particle.friction = 0.5;
  s.particle.kn_over_kun = 0.95;
  s.effects.rolling_resistance = true;
  Simulation sim(s, moving_disks(s));
  sim.set_local_damping(0.1);
  const double e0 = sim.kinetic_energy() + sim.elastic_energy();
  sim.advance(8000);
  const double loss = e0 - (sim.kinetic_energy() + sim.elastic_energy());
  const measure::EnergyLedger& e = sim.energy;
  std::printf("loss %.6g J: dashpots %.4g %.4g %.4g, local %.4g, slip %.4g, hysteresis %.4g\n",
              loss, e.dashpot_normal, e.dashpot_tangential, e.dashpot_rolling, e.local_damping,
              e.slip, e.normal_hysteresis);
  EXPECT_GT(e.slip, 0.0);
  EXPECT_GT(e.local_damping, 0.0);
  EXPECT_GT(e.normal_hysteresis, 0.0);
  // Every term is second order in dt; 1 % covers the extra first-order error of local damping
  // (its force flips with the sign of the half-step velocity, evaluated at the full step).
  EXPECT_NEAR(e.dissipated(), loss, 0.01 * loss);
}

TEST(EnergyValidation, ResultsDoNotDependOnTheThreadCount) {
  const Scene s = dashpot_scene();
  measure::EnergyLedger ledgers[2];
  const test::SavedThreadSettings saved;
  set_min_disks_per_thread(1); // a few disks: two threads only when every one may have one
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t == 0 ? 1 : 2);
    Simulation sim(s, moving_disks(s));
    EXPECT_EQ(thread_team(sim.particles.size()), t + 1); // the loops really run on t + 1 threads
    sim.advance(3000);
    ledgers[t] = sim.energy;
  }
  EXPECT_EQ(ledgers[0].dashpot_normal, ledgers[1].dashpot_normal); // bitwise
  EXPECT_EQ(ledgers[0].dashpot_tangential, ledgers[1].dashpot_tangential);
}

} // namespace
} // namespace mhdem
