// The time-step guards against theory: velocity Verlet is stable for dt < dt_crit = 2 / omega_max
// without damping, 2 (sqrt(1 + z^2) - z) / omega with a dashpot, 2 / (omega sqrt(1 + alpha)) under
// local damping. Linear systems run with the engine's integrator (Simulation::step) just below
// and above dt_crit: the energy stays bounded below and blows up above.
// protocol::stable_step_limit (undamped) equals dt_crit where its bound is tight and never
// exceeds it; protocol::contact_mode_limit gives the damped single-contact modes' step.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "contact/contact_modes.hpp"
#include "core/timestep.hpp"
#include "protocol/stable_step.hpp"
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

Row row(int n, double overlap = kOverlap) {
  Row r;
  r.scene = test::basic_scene();
  r.scene.particle.kn = kK;
  r.scene.particle.kn_over_kun = 1.0;
  r.scene.particle.ks = 0.25 * kK;
  r.scene.particle.friction = 0.0;
  r.scene.wall.kn = kK;
  r.scene.wall.friction = 0.0;
  const double pitch = 2.0 * kR - overlap;
  for (int k = 0; k < n; ++k) {
    r.disks.x.push_back(kR - overlap + k * pitch);
    r.disks.y.push_back(0.0);
    r.disks.r.push_back(kR);
  }
  r.scene.box = {0.0, r.disks.x.back() + kR - overlap, -10 * kR, 10 * kR};
  r.scene.time_step.automatic = false;
  return r;
}

// The row starts at its (prestressed) equilibrium with a velocity kick on the first disk; the
// result is the largest energy of the perturbation (total minus the static spring energy) over
// `steps`, relative to the kick's. The kick moves the disk ~1e-4 of the overlap, so the springs
// stay linear while the integration is stable.
double energy_growth(const Row& r, double dt, int steps, double local_damping = 0.0) {
  Row run = r;
  run.scene.time_step.fixed = dt;
  if (run.disks.vx.empty() && run.disks.vy.empty()) {
    run.disks.vx.assign(run.disks.x.size(), 0.0);
    run.disks.vx[0] = 1e-4;
  }
  Simulation sim(run.scene, run.disks);
  sim.set_local_damping(local_damping);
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

// The same with the contact dashpots (restitution 0.5, calibrated on this linear law with the
// no-attraction clip: damping ratio 0.255). The mode's dashpot, read at the half-step velocity,
// lowers the limit to 2 (sqrt(1 + z^2) - z) / omega (core/timestep.hpp), here with the mode's
// z = sqrt(2) 0.255.
Row damped(Row r) {
  r.scene.effects.viscous_damping = true;
  r.scene.damping = Damping{};
  return r;
}

TEST(StableStep, DampedDiskBetweenTwoWallsStableBelowUnstableAboveTheDampedStep) {
  const Row r = damped(row(1));
  Simulation sim(r.scene, r.disks);
  const double zeta = sim.contact_parameters().damping_ratio;
  // The bisection of contact/restitution.cpp for K_n/K_un = 1 (docs/model.md's table has 0.248
  // for 0.95; Eq. 25 without the clip would give 0.215): 3 digits.
  ASSERT_NEAR(zeta, 0.255, 0.001);
  const double m = mass(), dashpot = zeta * 2.0 * std::sqrt(m * kK); // each wall's
  const double omega = std::sqrt(2.0 * kK / m), gamma = 2.0 * dashpot / m;
  const double dt_crit = damped_stable_step(omega * omega, gamma);
  const double z = gamma / (2.0 * omega);
  EXPECT_NEAR(dt_crit * omega, 2.0 * (std::sqrt(1.0 + z * z) - z), 1e-12); // the closed form
  EXPECT_NEAR(dt_crit * omega, 1.404, 0.001); // 30 % below the undamped 2
  // The amplification matrix's spectral radius: 0.69 a step at 0.95 dt_crit, 1.29 at 1.05, and
  // 3.10 at 0.95 of the undamped 2 / omega: the undamped limit is no limit with dashpots.
  // Stable: at most the undamped shadow-energy factor 1 / (1 - (omega dt / 2)^2) = 1.80 of the
  // kick.
  EXPECT_LT(energy_growth(r, 0.95 * dt_crit, 2000), 2.0);
  EXPECT_GT(energy_growth(r, 1.05 * dt_crit, 400), 1e6);
  EXPECT_GT(energy_growth(r, 0.95 * 2.0 / omega, 400), 1e6);
}

// Two disks between frictionless walls, sticking to each other (mu = 1, K_s = K_n), kicked in
// the slip mode's shape M^-1 (0, 1, r, r) (y velocities +-V, both spins 2 V / r; the normal modes
// along x stay at rest). Slip moves translation and rotation together, 1/m_slip = 2/m + 2 r^2/I
// = 6/m, and the shear dashpot c_s = 2 z sqrt(m_eff K_s) gives it the damping ratio sqrt(3) z =
// 0.44. The prestress is small (overlap 1e-8 m, f_n = 6 N): the pair squeezed between the walls
// buckles sideways (rolling without slip against a negative stiffness f_n / d) at a rate
// sqrt(2 f_n / (m d)) = 76 1/s, a factor below 5 over the run; the kick is small accordingly
// (its shear force, ~5e-4 N, far below mu f_n while the step is stable).
TEST(StableStep, SlipModeOfTwoTouchingDisksStableBelowUnstableAboveTheDampedStep) {
  Row r = damped(row(2, 1e-8));
  r.scene.particle.ks = kK;
  r.scene.particle.friction = 1.0;
  constexpr double kV = 1e-7; // [m/s]
  r.disks.vx = {0.0, 0.0};
  r.disks.vy = {kV, -kV};
  r.disks.omega = {2.0 * kV / kR, 2.0 * kV / kR};
  Simulation sim(r.scene, r.disks);
  const contact::ContactParameters& k = sim.contact_parameters();
  const double m = mass(), inertia = 1.0 / sim.particles.inv_inertia[0];
  const contact::ContactModeEffects effects{true, false, false};
  const std::vector<contact::ContactMode> modes =
      contact::single_contact_modes(k, m, inertia, kR, effects);
  const auto slip = std::find_if(modes.begin(), modes.end(), [](const contact::ContactMode& c) {
    return std::string(c.name) == "slip" && c.kind == contact::ContactKind::disk_pair;
  });
  ASSERT_NE(slip, modes.end());
  const double shear_dashpot = k.damping_ratio * 2.0 * std::sqrt(0.5 * m * kK);
  EXPECT_NEAR(slip->omega2 / (6.0 * kK / m), 1.0, 1e-12);
  EXPECT_NEAR(slip->gamma / (6.0 * shear_dashpot / m), 1.0, 1e-12);
  const double dt_crit = damped_stable_step(slip->omega2, slip->gamma);
  // The row's own normal modes (x) are stable up to 0.82 sqrt(m / k) with their dashpots; the
  // slip mode's limit is 0.53 sqrt(m / k), so it alone decides below 1.5 dt_crit.
  EXPECT_NEAR(dt_crit / std::sqrt(m / kK), 0.532, 0.001);
  // Spectral radius 0.75 a step at 0.95 dt_crit (at most 1.62 of the kick, the shadow-energy
  // factor), 1.25 at 1.05.
  EXPECT_LT(energy_growth(r, 0.95 * dt_crit, 2000), 2.0);
  EXPECT_GT(energy_growth(r, 1.05 * dt_crit, 400), 1e6);
  // Without the dashpots the engine follows the undamped slip limit 2 / sqrt(6 K_s / m) = 2/sqrt(3)
  // t_c: bounded at 0.95 (the shadow-energy factor 1 / (1 - 0.95^2) = 10.3), unstable at 1.05;
  // the Rayleigh bound of stable_step_limit stays below it.
  Row undamped = r;
  undamped.scene.effects.viscous_damping = false;
  const double dt_undamped = 2.0 / std::sqrt(6.0 * kK / m);
  EXPECT_LT(energy_growth(undamped, 0.95 * dt_undamped, 2000), 11.0);
  EXPECT_GT(energy_growth(undamped, 1.05 * dt_undamped, 400), 1e6);
  const Simulation undamped_sim(undamped.scene, undamped.disks);
  EXPECT_LE(protocol::stable_step_limit(undamped.scene, undamped_sim), dt_undamped);
  // The guard at load: the smallest disk's single-contact modes give this step, and a safety of
  // the step over the t_c of a disk with one contact (sqrt(I / (K_s r^2)) here: 0.752).
  const protocol::ContactModeLimit limit = protocol::contact_mode_limit(r.scene, sim);
  EXPECT_NEAR(limit.step / dt_crit, 1.0, 1e-12);
  EXPECT_EQ(limit.safety_mode, "slip mode of two touching disks");
  EXPECT_NEAR(limit.safety, dt_crit / std::sqrt(inertia / (kK * kR * kR)), 1e-12);
  EXPECT_NEAR(limit.safety, 0.752, 0.001);
}

// Local damping (F <- F - alpha |F| sign(v), the specimen's stages use alpha = 0.7) makes the
// force (1 + alpha) times stronger in the half of each oscillation where it opposes the motion,
// and that half decides: the limit is 2 / (omega sqrt(1 + alpha)), with dashpots the damped
// step of (1 + alpha) K and (1 + alpha) c (contact/contact_modes.hpp).
TEST(StableStep, LocalDampingLowersTheLimitToThatOfOnePlusAlphaTimesTheForces) {
  constexpr double kAlpha = 0.7;
  const Row springs = row(1);
  const double m = mass(), omega = std::sqrt(2.0 * kK / m);
  const double dt_springs = 2.0 / (omega * std::sqrt(1.0 + kAlpha)); // 0.767 of 2 / omega
  // Stable: the measured energy stays within the stiffened system's shadow-energy factor,
  // 1 / (1 - 0.95^2) = 10.3, of the kick's (and decays: local damping takes a share each swing).
  EXPECT_LT(energy_growth(springs, 0.95 * dt_springs, 2000, kAlpha), 11.0);
  EXPECT_GT(energy_growth(springs, 1.05 * dt_springs, 400, kAlpha), 1e6);
  EXPECT_GT(energy_growth(springs, 0.9 * 2.0 / omega, 400, kAlpha), 1e6); // undamped: stable

  const Row r = damped(row(1));
  const Simulation sim(r.scene, r.disks);
  const double dashpot = sim.contact_parameters().damping_ratio * 2.0 * std::sqrt(m * kK);
  const double dt_both =
      damped_stable_step((1.0 + kAlpha) * omega * omega, (1.0 + kAlpha) * 2.0 * dashpot / m);
  EXPECT_LT(energy_growth(r, 0.95 * dt_both, 2000, kAlpha), 11.0);
  EXPECT_GT(energy_growth(r, 1.05 * dt_both, 400, kAlpha), 1e6);
}

// The study's material (K_s = 2/3 K_n, K_n/K_un = 0.95, rolling beta 0.5, restitution 0.5):
// safety above 0.77 would make sticking pairs of disks unstable; the profiles' 0.4 is half of it,
// and undamped scenes keep the whole documented range (0, 1].
TEST(StableStep, SafetyLimitOfTheStudysMaterial) {
  Row r = damped(row(2));
  r.scene.particle = ParticleMaterial{};
  r.scene.wall = WallMaterial{};
  r.scene.effects.rolling_resistance = true;
  const Simulation with_dashpots(r.scene, r.disks);
  const protocol::ContactModeLimit limit = protocol::contact_mode_limit(r.scene, with_dashpots);
  EXPECT_EQ(limit.safety_mode, "slip mode of two touching disks");
  // Hand computation with r_s = 0.2476 (the bisection for K_n/K_un = 0.95): 0.7730.
  EXPECT_NEAR(limit.safety, 0.773, 0.0005);
  // With the specimen stages' local damping 0.7: 0.527 (the profiles use 0.4).
  r.scene.stages.front().local_damping = 0.7;
  const Simulation with_local(r.scene, r.disks);
  EXPECT_NEAR(protocol::contact_mode_limit(r.scene, with_local).safety, 0.527, 0.001);
  r.scene.stages.front().local_damping = 0.0;
  r.scene.effects.viscous_damping = false;
  const Simulation without(r.scene, r.disks);
  EXPECT_GT(protocol::contact_mode_limit(r.scene, without).safety, 1.0);
}

} // namespace
} // namespace mhdem
