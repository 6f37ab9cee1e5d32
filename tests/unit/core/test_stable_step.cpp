// The time-step guard against theory: velocity Verlet is stable for dt < dt_crit = 2 / omega_max.
// Two undamped linear systems run with the engine's integrator (Simulation::step) at 0.9 and 1.1
// dt_crit: the energy stays bounded below and blows up above. protocol::stable_step_limit, the
// limit the guard enforces, equals dt_crit where its bound is tight and never exceeds it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "protocol/bond_activation.hpp"
#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

constexpr double kR = 5e-3;       // disk radius [m]
constexpr double kK = 6e8;        // every normal spring [N/m]
constexpr double kOverlap = 1e-5; // initial overlap with each neighbour [m]

// A row of n disks touching each other and the two side walls with overlap kOverlap, linear
// springs (no hysteresis), no friction and no damping; shear springs softer than k_n / 2.
struct Row {
  Scene scene;
  InitialParticles disks;
};

Row row(int n) {
  Row r;
  r.scene = test::basic_scene();
  r.scene.particle.kn = kK;
  r.scene.particle.kn_over_kun = 1.0;
  r.scene.particle.ks = 0.25 * kK;
  r.scene.particle.friction = 0.0;
  r.scene.wall.kn = kK;
  r.scene.wall.friction = 0.0;
  const double pitch = 2.0 * kR - kOverlap;
  for (int k = 0; k < n; ++k) {
    r.disks.x.push_back(kR - kOverlap + k * pitch);
    r.disks.y.push_back(0.0);
    r.disks.r.push_back(kR);
  }
  r.scene.box = {0.0, r.disks.x.back() + kR - kOverlap, -10 * kR, 10 * kR};
  r.scene.time_step.automatic = false;
  return r;
}

// The row starts at its (prestressed) equilibrium with a velocity kick on the first disk; the
// result is the largest energy of the perturbation (total minus the static spring energy) over
// `steps`, relative to the kick's. The kick moves the disk ~1e-4 of the overlap, so the springs
// stay linear while the integration is stable.
double energy_growth(const Row& r, double dt, int steps) {
  Row run = r;
  run.scene.time_step.fixed = dt;
  run.disks.vx.assign(run.disks.x.size(), 0.0);
  run.disks.vx[0] = 1e-4;
  Simulation sim(run.scene, run.disks);
  sim.set_local_damping(0.0);
  const double e_static = sim.elastic_energy();
  const double e0 = sim.kinetic_energy();
  double peak = 0.0;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    const double e = sim.kinetic_energy() + sim.elastic_energy() - e_static;
    if (!std::isfinite(e)) return INFINITY;
    peak = std::max(peak, e);
    if (peak > 1e7 * e0) break; // blown up: the disks would leave the walls next
  }
  return peak / e0;
}

double mass() {
  return 2650.0 * M_PI * kR * kR * test::basic_scene().thickness;
}

// Stable: the measured energy of velocity Verlet oscillates around the conserved shadow energy,
// by up to 1 / (1 - (omega dt / 2)^2) = 5.3 at 0.9 dt_crit, and stays there. Unstable: it grows
// by (1.1 + sqrt(0.21))^2 ~ 5.9 per step at 1.1 dt_crit until the springs open.
TEST(StableStep, DiskBetweenTwoWallsStableBelowUnstableAboveTwoOverOmega) {
  const Row r = row(1);
  const double omega = std::sqrt(2.0 * kK / mass()); // two wall springs on one disk
  const double dt_crit = 2.0 / omega;
  Simulation sim(r.scene, r.disks);
  EXPECT_NEAR(protocol::stable_step_limit(r.scene, sim) / dt_crit, 1.0, 1e-9); // tight here
  EXPECT_LT(energy_growth(r, 0.9 * dt_crit, 2000), 6.0);
  EXPECT_GT(energy_growth(r, 1.1 * dt_crit, 200), 1e6);
}

TEST(StableStep, TwoDisksBetweenWallsStableBelowUnstableAboveTwoOverOmega) {
  const Row r = row(2);
  // wall-disk-disk-wall, equal springs: omega^2 = k/m and 3 k/m.
  const double dt_crit = 2.0 / std::sqrt(3.0 * kK / mass());
  Simulation sim(r.scene, r.disks);
  const double limit = protocol::stable_step_limit(r.scene, sim);
  EXPECT_LE(limit, dt_crit * (1.0 + 1e-12));
  EXPECT_GT(limit, 0.85 * dt_crit);
  EXPECT_LT(energy_growth(r, 0.9 * dt_crit, 2000), 6.0);
  EXPECT_GT(energy_growth(r, 1.1 * dt_crit, 200), 1e6);
}

TEST(StableStep, AutomaticStepIsAFractionOfTheLimit) {
  // The automatic step is safety x t_c (t_c = min sqrt(m / sum k)); with the default safety 0.2
  // it lies well inside the limit for the default material (K_s = 2/3 K_n, rotation included).
  Row r = row(3);
  r.scene.time_step.automatic = true;
  r.scene.particle = ParticleMaterial{};
  r.scene.wall = WallMaterial{};
  Simulation sim(r.scene, r.disks);
  const double ratio = sim.time_step() / protocol::stable_step_limit(r.scene, sim);
  EXPECT_GT(ratio, 0.1);
  EXPECT_LT(ratio, 0.3);
}

} // namespace
} // namespace mhdem
