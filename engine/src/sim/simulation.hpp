#pragma once
// The state of one run and its step. Knows nothing of files: results go to a ResultSink.

#include <array>
#include <cstdint>
#include <string>

#include "contact/contact_parameters.hpp"
#include "contact/contact_store.hpp"
#include "core/particle_set.hpp"
#include "core/walls.hpp"
#include "mhdem/particles_input.hpp"
#include "mhdem/results.hpp"
#include "mhdem/scene.hpp"
#include "scene/step_pipeline.hpp"

namespace mhdem {

class Simulation {
public:
  Simulation(const Scene& scene, const InitialParticles& initial);

  ParticleSet particles;
  Walls walls;
  contact::ContactStore pairs;
  std::array<contact::WallContacts, kWallCount> wall_contacts;

  // Stress-controlled walls (physics.md §7.2): v = G (sigma_target - sigma) inward,
  // G = alpha A_w / (K_n^w N_c,w dt), |v| <= max_velocity. Other walls keep their velocity.
  struct WallServo {
    std::array<bool, kWallCount> active{};
    std::array<double, kWallCount> target{}; // total normal stress [Pa], compression +
    double alpha = 0.5;
    double max_velocity = 0.05;
    // Integral action (shear stages): removes the steady lag v/G of a wall that must keep moving
    // (a dilating sample); gain per step as a fraction of the proportional term.
    std::array<bool, kWallCount> integral_active{};
    std::array<double, kWallCount> integral_velocity{};
    double integral_gain = 0.0;
  } servo;

  double time = 0.0;
  std::int64_t step_count = 0;
  std::int64_t rebuild_count = 0;

  void step();
  void advance(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) step();
  }

  double time_step() const { return dt_; }
  // A fixed step; also turns off the automatic re-derivation at neighbour rebuilds.
  void set_time_step(double dt) {
    dt_ = dt;
    automatic_ = false;
  }
  // safety x the characteristic time of the springs acting now (physics.md §11).
  double automatic_time_step() const;
  void refresh_automatic_time_step() { dt_ = automatic_time_step(); }
  double characteristic_time() const;

  void set_local_damping(double alpha) { local_damping_ = alpha; }
  void set_friction(double mu) { params_.friction = mu; }
  double skin() const { return skin_; }
  const contact::ContactParameters& contact_parameters() const { return params_; }
  const scene::StepPipeline& pipeline() const { return pipeline_; }
  void rebuild_neighbours();

  // Measurements.
  double kinetic_energy() const;
  double elastic_energy() const; // recoverable energy stored in contact and wall springs
  double solid_area() const;
  double porosity() const { return 1.0 - solid_area() / walls.area(); }
  double unbalanced_force_ratio() const;
  std::int64_t contact_count() const; // disk–disk pairs carrying force
  std::int64_t wall_contact_count() const;
  double thickness() const { return lz_; }
  // Normal stress on a wall: force / (wall length x L_z) [Pa], compression +.
  double wall_stress(int w) const;
  double mean_diameter() const;
  double density() const { return density_; }

  Snapshot snapshot(const std::string& label, const std::string& stage) const;

private:
  void compute_forces();
  bool neighbours_stale() const;

  void apply_servo();

  double lz_ = 1.0;
  double density_ = 0.0;
  double dt_ = 0.0;
  double safety_ = 0.2;
  double skin_ = 0.0;
  double local_damping_ = 0.0;
  bool automatic_ = true;
  bool rolling_ = false;
  contact::ContactParameters params_;
  scene::StepPipeline pipeline_;
  std::vector<double> x_at_build_, y_at_build_;
  std::array<double, kWallCount> wall_at_build_{};
};

} // namespace mhdem
