#pragma once
// The pore fluid of a run and its two-way coupling with the disks (physics.md §6): the lumped
// (one pressure) or gridded fluid, updated every `coupling_interval` steps, the pore pressure on
// the boundary chains (§6.6) and, in grid mode, the drag and pressure-gradient forces (§6.4–6.5).

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "contact/contact_store.hpp"
#include "core/particle_set.hpp"
#include "core/walls.hpp"
#include "fluid/boundary_pressure.hpp"
#include "fluid/grid_solver.hpp"
#include "fluid/lumped_undrained.hpp"
#include "mhdem/scene.hpp"

namespace mhdem {

struct CheckpointAccess; // sim/checkpoint_state.hpp

class PoreFluidCoupling {
public:
  PoreFluidCoupling(const Scene& scene, const ParticleSet& particles, const Walls& walls,
                    double solid_area);
  // A copy is an independent fluid (a Simulation copied to branch a test continues on its own).
  PoreFluidCoupling(const PoreFluidCoupling& other);
  PoreFluidCoupling& operator=(const PoreFluidCoupling&) = delete;
  PoreFluidCoupling(PoreFluidCoupling&&) = default;
  PoreFluidCoupling& operator=(PoreFluidCoupling&&) = default;

  FluidMode mode() const { return mode_; }
  int coupling_interval() const { return interval_; }
  double reference_pressure() const { return p0_; }

  void set_drained(bool drained);
  bool drained() const;

  // One coupling step: the fluid follows the disks and walls over `elapsed` seconds.
  // begin_update, solve_update and finish_update in turn.
  void update(const ParticleSet& particles, const Walls& walls,
              const std::array<contact::WallContacts, kWallCount>& wall_candidates,
              double solid_area, double mean_diameter, double elapsed);
  // update in three parts, so that the grid's serial work (solve_update: cell means and the
  // pressure solve; it reads the disks' positions, radii and velocities, which the contact passes
  // do not change, and writes the fluid's own state only) can run on one thread while the others
  // compute the contact forces. begin_update (the grid's porosity, on the thread team) reads the
  // disks and the walls; finish_update does the rest (the lumped update, the grid's forces on
  // the disks).
  void begin_update(const ParticleSet& particles, const Walls& walls, double elapsed);
  void solve_update(const ParticleSet& particles);
  void finish_update(const ParticleSet& particles, const Walls& walls,
                     const std::array<contact::WallContacts, kWallCount>& wall_candidates,
                     double solid_area, double mean_diameter);
  // Whether solve_update has work worth a thread of its own (the grid's pressure solve).
  bool has_serial_solve() const { return grid_ != nullptr; }
  // Adds the fluid forces of the last update to the disks (every step).
  void add_forces(ParticleSet& particles, const Walls& walls) const;
  // Whether add_forces changes any disk's force: the grid's drag and pressure gradient, or the
  // pore pressure pushing the disks along the walls; the lumped fluid with boundary mode walls
  // pushes only the walls.
  bool pushes_disks() const {
    return mode_ != FluidMode::none &&
           (!lumped_ || boundary_mode_ == BoundaryPressureMode::particles);
  }
  // Boundary mode walls: adds the pore pressure's push p L L_z to each wall's force (every step,
  // after the disk–wall contact forces), so the walls carry the total stress.
  void add_wall_pressure(Walls& walls) const;

  double mean_pressure() const;
  double min_pressure() const;
  double max_pressure() const;
  double fluid_mass() const;
  double bulk_modulus() const; // K_f at the mean pressure
  double pressure_at(double x, double y) const;
  const fluid::GridSolver* grid() const { return grid_.get(); }
  const fluid::BoundaryPressure& boundary() const { return boundary_; }

private:
  friend struct CheckpointAccess;
  FluidMode mode_;
  BoundaryPressureMode boundary_mode_;
  std::array<SideCondition, kWallCount> sides_{}; // grid mode
  double drained_side_pressure_ = 0.0;
  double p0_;
  double lz_;
  int interval_;
  double pending_elapsed_ = 0.0; // begin_update's, for solve_update
  material::SeawaterEos eos_;
  std::optional<fluid::LumpedUndrained> lumped_;
  std::unique_ptr<fluid::GridSolver> grid_;
  fluid::BoundaryPressure boundary_;
  std::vector<double> fx_, fy_; // grid mode: drag + pressure gradient per disk
};

} // namespace mhdem
