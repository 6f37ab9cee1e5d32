// The energy ledger must close velocity Verlet's discrete energy identity (docs/robustness.md,
// "Energy balance"): two disks colliding head-on (the integrator's work at the kinks of the
// normal law, energy_contact_kinks) and a disk squeezed by a servo-controlled wall (the wall's
// spring work over its move, the trapezoid of the two end forces). And recording it must not
// change the run: the energy kernels compute the same forces as the plain ones.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/particle_generator.hpp"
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

TEST(EnergyAccounting, HeadOnDampedCollisionBalancesToRounding) {
  // 10 starting gaps (phases of the closing step within dt), default step (safety 0.2).
  double residual = 0.0, without_kinks[2] = {0.0, 0.0}, kinks = 0.0, e0 = 0.0;
  for (int n = 0; n < 10; ++n) {
    const double gap = 1e-4 * (1.0 + 0.0274 * n);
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
  // dashpot): measured 0.66 % of E0 at safety 0.2; 0.5-1 % covers the phase sample.
  EXPECT_GT(kinks, 0.005 * e0);
  EXPECT_LT(kinks, 0.01 * e0);
  // The old books (no kink term) are off by it, second order in dt: a half step leaves a
  // quarter (measured 3.63: 10 phases do not average the closing phase exactly, hence +-15 %).
  EXPECT_NEAR(without_kinks[0] / without_kinks[1], 4.0, 0.6);
}

// One disk between the fixed bottom wall and the servo-controlled top wall, both overlapping it
// by 10 um (6000 N), the servo's target twice that; normal dashpots on. The servo's speed follows
// the force it measured, so the force and the speed change together every step.
TEST(EnergyAccounting, ServoWallWorkBalancesTheDisksEnergy) {
  Scene s = test::basic_scene(0.1);
  s.box = {-0.1, 0.1, -4.99e-3, 4.99e-3};
  s.particle.friction = 0.0;
  s.wall.friction = 0.0;
  s.effects.viscous_damping = true;
  s.damping.restitution = 0.5;
  s.outputs.record.energy = true;
  InitialParticles p;
  p.x = {0.0};
  p.y = {0.0};
  p.r = {5e-3};
  p.vx = p.vy = p.omega = {0.0};
  Simulation sim(s, p);
  sim.servo.active[kTop] = true;
  sim.servo.target[kTop] = 2.0 * 6000.0 / (0.2 * sim.thickness()); // [Pa] on the 0.2 m wall
  const double e0 = sim.kinetic_energy() + sim.elastic_energy();
  double wall_power_at_force = 0.0; // the former booking, F_k (wall speed) dt
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    for (int w = 0; w < kWallCount; ++w)
      wall_power_at_force +=
          sim.walls.force[w] * sim.walls.velocity[w] * kWallInwardSign[w] * sim.time_step();
  }
  const measure::EnergyLedger& e = sim.energy;
  const double stored = sim.kinetic_energy() + sim.elastic_energy() - e0;
  const double residual = e.boundary_work - stored - e.dissipated();
  const double former = wall_power_at_force - stored - e.dissipated();
  std::printf("boundary work %.6g J, stored %.6g J, dissipated %.6g J, residual %.3g J, with the "
              "former booking %.3g J\n",
              e.boundary_work, stored, e.dissipated(), residual, former);
  ASSERT_GT(e.boundary_work, 0.0); // the wall pushed the disk in: work done on it
  // Exact identity (no kinks: both contacts stay closed; a wall's normal does not turn): left is
  // the rounding of 4000 steps and the half of the last step's spring force x speed not yet
  // booked (by its end, the wall is nearly at rest): 1e-6 of the work.
  EXPECT_LT(std::abs(residual), 1e-6 * e.boundary_work);
  // The former booking missed -(1/2) sum F_k (v_k+1/2 - v_k-1/2) dt, the servo's speed changing
  // with the force: measured 0.21 % of the work here (3.8e-4 J; low_confinement: 1.8 %).
  EXPECT_GT(std::abs(former), 100.0 * std::abs(residual));
}

// 300 disks compressed by the walls (dashpots, rolling resistance, local damping) for 5000 steps,
// several neighbour rebuilds: positions, velocities, spins and wall forces with and without
// the ledger.
struct Compressed {
  std::vector<double> state;
  measure::EnergyLedger ledger;
};
Compressed compressed(bool record_energy) {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.12, 0.0, 0.24};
  s.particles.count = 300;
  s.effects.viscous_damping = true;
  s.effects.rolling_resistance = true;
  s.outputs.record.energy = record_energy;
  Simulation sim(s, generate_particles(s.particles, s.box, 4));
  sim.walls.velocity = test::compress_stage(0.2).wall_velocity;
  sim.set_local_damping(0.7);
  sim.advance(5000);
  Compressed c;
  for (const auto* v : {&sim.particles.x, &sim.particles.y, &sim.particles.vx, &sim.particles.vy,
                        &sim.particles.omega})
    c.state.insert(c.state.end(), v->begin(), v->end());
  c.state.insert(c.state.end(), sim.walls.force.begin(), sim.walls.force.end());
  c.ledger = sim.energy;
  return c;
}

TEST(EnergyAccounting, RecordingTheLedgerLeavesTheRunBitwiseUnchanged) {
  const Compressed plain = compressed(false), recorded = compressed(true);
  ASSERT_EQ(plain.state.size(), recorded.state.size());
  for (std::size_t k = 0; k < plain.state.size(); ++k)
    ASSERT_EQ(plain.state[k], recorded.state[k]) << k; // bitwise: no tolerance
  // The ledger was kept (the energy kernels ran), and only then.
  EXPECT_GT(recorded.ledger.dashpot_normal, 0.0);
  EXPECT_GT(recorded.ledger.slip, 0.0);
  EXPECT_GT(recorded.ledger.local_damping, 0.0);
  EXPECT_EQ(plain.ledger.dissipated(), 0.0);
}

} // namespace
} // namespace mhdem
