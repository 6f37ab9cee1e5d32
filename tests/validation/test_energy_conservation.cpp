// An undamped elastic box (K_un = K_n, no friction, no dashpots): velocity Verlet must show no
// secular energy drift, and its energy fluctuation must be second order in the time step.
// The box is a jammed frictionless packing (compressed, then relaxed to rest) set vibrating
// with small random velocities, so contacts persist and the dynamics is smooth; a gas of
// colliding disks would add contact-onset errors of irregular order that hide the scaling.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "core/particle_generator.hpp"
#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

Scene elastic_box() {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.16, 0.0, 0.16};
  s.particle.kn_over_kun = 1.0;
  s.particle.friction = 0.0;
  return s;
}

// A jammed packing of 500 disks at rest, then given random velocities of 0.01 m/s.
InitialParticles vibrating_packing(Scene& s) {
  ParticleSource src;
  src.count = 500;
  src.d_min = 4e-3;
  src.d_max = 6e-3;
  Simulation prep(s, generate_particles(src, s.box, 5));
  prep.set_local_damping(0.7);
  prep.walls.velocity = {0.5, -0.5, 0.5, -0.5};
  while (prep.porosity() > 0.17) prep.step();
  prep.walls.velocity = {};
  for (int k = 0; k < 400 && prep.unbalanced_force_ratio() > 1e-9; ++k) prep.advance(500);
  EXPECT_LT(prep.unbalanced_force_ratio(), 1e-9); // at rest: only the added velocities vibrate
  const Snapshot snap = prep.snapshot("", "");
  s.box = {prep.walls.position[kLeft], prep.walls.position[kRight], prep.walls.position[kBottom],
           prep.walls.position[kTop]};
  InitialParticles p;
  p.x = snap.particles.x;
  p.y = snap.particles.y;
  p.r = snap.particles.r;
  // Rattlers (disks with fewer than 3 contacts) stay at rest: set moving, they would collide
  // with their cage and add contact-onset events to the smooth vibration being measured.
  std::vector<int> contacts(p.size(), 0);
  for (std::size_t c = 0; c < snap.contacts.i.size(); ++c) {
    ++contacts[static_cast<std::size_t>(snap.contacts.i[c])];
    if (snap.contacts.j[c] >= 0) ++contacts[static_cast<std::size_t>(snap.contacts.j[c])];
  }
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 0.01);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double scale = contacts[k] >= 3 ? 1.0 : 0.0;
    p.vx.push_back(scale * g(rng));
    p.vy.push_back(scale * g(rng));
    p.omega.push_back(0.0);
  }
  return p;
}

struct EnergyTrace {
  std::vector<double> total, kinetic;
  std::int64_t contacts_first = 0, contacts_last = 0;
  static double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
    return std::accumulate(v.begin() + from, v.begin() + to, 0.0) / static_cast<double>(to - from);
  }
  // The vibrational energy (2 x mean kinetic energy): the scale against which errors are judged;
  // the static elastic energy of the prestressed packing is 5 orders larger and would hide them.
  double scale() const { return 2.0 * mean(kinetic, 0, kinetic.size()); }
  double rms_fluctuation() const {
    const double m = mean(total, 0, total.size());
    double s = 0.0;
    for (double v : total) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(total.size()));
  }
};

EnergyTrace run(const Scene& s, const InitialParticles& init, double dt, std::int64_t steps) {
  Scene scene = s;
  scene.time_step.automatic = false;
  scene.time_step.fixed = dt;
  Simulation sim(scene, init);
  EnergyTrace t;
  t.contacts_first = sim.contact_count();
  const int samples = 2000;
  for (int k = 0; k < samples; ++k) {
    sim.advance(steps / samples);
    t.total.push_back(sim.kinetic_energy() + sim.elastic_energy());
    t.kinetic.push_back(sim.kinetic_energy());
  }
  t.contacts_last = sim.contact_count();
  return t;
}

TEST(ElasticBox, NoSecularDriftAndSecondOrderFluctuation) {
  Scene s = elastic_box();
  const InitialParticles init = vibrating_packing(s);
  // 0.1 of the single-contact characteristic time sqrt(m/k) of the smallest disk.
  const double dt = 0.1 * std::sqrt(2650.0 * 3.14159 * 4e-6 / 6e8);
  const EnergyTrace coarse = run(s, init, dt, 100000);
  EXPECT_NEAR(static_cast<double>(coarse.contacts_last), static_cast<double>(coarse.contacts_first),
              5.0); // the contact network persists (a few rattlers may touch)
  const double drift = std::abs(EnergyTrace::mean(coarse.total, 1800, 2000) -
                                EnergyTrace::mean(coarse.total, 0, 200)) /
                       coarse.scale();
  RecordProperty("relative_drift", std::to_string(drift));
  EXPECT_LT(drift, 1e-3); // issue acceptance: last 10 % within 1e-3 of the first 10 %

  const EnergyTrace fine = run(s, init, 0.5 * dt, 200000);
  const double ratio = coarse.rms_fluctuation() / fine.rms_fluctuation();
  RecordProperty("fluctuation_ratio", std::to_string(ratio));
  // Second order: 4 for a halved step (measured 3.95-4.16 when written, 3.60 with the engine of
  // commits 405e586 to 6e4ef88); the band allows for the slightly different sampling phases of
  // the two runs.
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

} // namespace
} // namespace mhdem
