#pragma once
// The state of one run and its step. Knows nothing of files: results go to a ResultSink.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "contact/bond_store.hpp"
#include "contact/contact_modes.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/contact_store.hpp"
#include "contact/mh_bond_law.hpp"
#include "core/particle_set.hpp"
#include "core/walls.hpp"
#include "measure/energy.hpp"
#include "mhdem/particles_input.hpp"
#include "mhdem/results.hpp"
#include "mhdem/scene.hpp"
#include "scene/step_pipeline.hpp"
#include "sim/pore_fluid_coupling.hpp"
#include "sim/step_timings.hpp"

namespace mhdem {

struct CheckpointAccess; // sim/checkpoint_state.hpp: saves and restores the whole state

class Simulation {
public:
  Simulation(const Scene& scene, const InitialParticles& initial);

  ParticleSet particles;
  Walls walls;
  contact::ContactStore pairs;
  std::array<contact::WallContacts, kWallCount> wall_contacts;
  contact::BondStore bonds;
  // Cumulative energy terms; accounted only when the scene records energy (pipeline().energy).
  measure::EnergyLedger energy;
  // Wall time per part of the step; off unless enabled (mhdem run --timings).
  StepTimings timings;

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
  // What characteristic_time() gives disk i with a single contact, a disk of its own size or a
  // wall, when i is the smallest disk (its fallback takes i's radius for the smallest one);
  // protocol::contact_mode_limit divides the contact's stable step by it.
  double single_contact_time(std::size_t i, contact::ContactKind kind) const;

  // MH bonds (physics.md §1, §5.3): the strength law of the run, the pore pressure the bonds see,
  // and the loading-rate scale (simulated 1/s -> physical %/min in Eq. 8).
  const contact::BondStrengthLaw& bond_strength_law() const { return bond_law_; }
  void set_bond_strength_law(const contact::BondStrengthLaw& law) { bond_law_ = law; }
  // A macroscopic rate of 0 (stages without a loading rate) evaluates Eq. 8 at 1 %/min.
  void set_bond_rate_scale(double time_scale, double macroscopic_rate_per_s);
  double water_pressure() const { return water_pressure_; }

  // Pore fluid (effect pore_fluid, physics.md §6); nullptr without it.
  const PoreFluidCoupling* pore_fluid() const { return fluid_ ? &*fluid_ : nullptr; }
  void set_drained(bool drained);
  // The pore pressure the walls carry on top of the effective stress: the mean fluid pressure
  // with the pore_fluid effect, 0 without (then the walls measure the effective stress).
  double wall_pore_pressure() const { return fluid_ ? fluid_->mean_pressure() : 0.0; }
  // The stress the walls carry beyond sigma' in a drained state: p0, or 0 without pore fluid.
  double back_pressure_offset() const { return fluid_ ? fluid_->reference_pressure() : 0.0; }
  // Bonds every pair with gap <= max_gap, with the given per-bond constants (computed by the
  // caller from the pair geometry); the time step is re-derived with the bond springs.
  void add_bond(std::int32_t a, std::int32_t b, const contact::BondConstants& k);
  void finish_adding_bonds();

  void set_local_damping(double alpha) { local_damping_ = alpha; }
  void set_friction(double mu) { params_.friction = mu; }
  double skin() const { return skin_; }
  const contact::ContactParameters& contact_parameters() const { return params_; }
  const scene::StepPipeline& pipeline() const { return pipeline_; }
  void rebuild_neighbours();
  void lay_out_bonded_pairs();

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
  // The contact list of a snapshot alone (disk-disk pairs with force or a bond, then disk-wall).
  ContactSnapshot contact_snapshot() const;

private:
  friend struct CheckpointAccess;
  // With `solve_beside`, the team's last thread first runs its solve_update (the grid's serial
  // pressure solve) and then a smaller share of the pairs (beside_share_).
  void compute_forces(PoreFluidCoupling* solve_beside = nullptr);
  bool neighbours_stale() const;

  void apply_servo();
  void book_passes_beside_the_solve(double solve_seconds, int threads);
  void rebalance_passes_beside_the_solve(double solve_seconds, double passes_seconds, int threads);
  void handle_bond_breakage();
  void couple_fluid(bool solved_beside);
  void add_gravity();
  void refresh_bond_water_pressure();
  void account_energy(); // after the second half kick, with the full-step velocities

  double lz_ = 1.0;
  double density_ = 0.0; // particle density rho_s [kg/m^3]
  double dt_ = 0.0;
  double safety_ = 0.2;
  double skin_ = 0.0;
  double local_damping_ = 0.0;
  bool automatic_ = true;
  bool rolling_ = false;
  contact::ContactParameters params_;
  contact::BondStrengthLaw bond_law_;
  double water_pressure_ = 0.0;
  mutable double solid_area_ = -1.0;    // cache: sum of pi r^2
  mutable double mean_diameter_ = -1.0; // cache
  std::optional<PoreFluidCoupling> fluid_;
  bool gravity_on_ = false;
  std::array<double, 2> gravity_{};
  double fluid_time_ = 0.0;                 // time of the last fluid update
  std::vector<double> bond_water_pressure_; // grid mode: sigma_w per bond
  // compute_forces with the solve beside: the last thread's share of the pairs, adapted each
  // step so that the threads finish together (no effect on any result), and each thread's times
  // in the passes: start, end of the unbonded pass, end of the bonded pass [s since solve start].
  double beside_share_ = 0.0;
  std::vector<std::array<double, 3>> beside_marks_;
  scene::StepPipeline pipeline_;
  std::vector<double> x_at_build_, y_at_build_;
  std::array<double, kWallCount> wall_at_build_{};
  // Energy bookkeeping of the current step (pipeline_.energy only).
  std::array<double, kWallCount> wall_contact_force_{};
  // The spring part of each wall's contact force, this step's and the previous step's.
  std::array<double, kWallCount> wall_spring_force_{}, wall_spring_force_before_{};
  std::vector<double> fluid_fx_, fluid_fy_;                 // fluid force on each disk
  std::vector<double> damping_fx_, damping_fy_, damping_t_; // local damping force on each disk
  std::vector<measure::ContactWorkSums> work_blocks_;       // account_energy's partial sums
};

} // namespace mhdem
