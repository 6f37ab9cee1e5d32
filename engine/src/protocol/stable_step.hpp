#pragma once
// The time-step guards (docs/robustness.md, "Time-step guard"): velocity Verlet's stable limit
// for the springs acting now, and for the damped modes of a single contact.

#include <limits>
#include <string>

#include "mhdem/scene.hpp"
#include "sim/simulation.hpp"

namespace mhdem::protocol {

// The stable limit of the step for the springs acting now (bonds, disk and wall contacts, the
// gridded fluid's K_f / n spring): dt_crit = 2 / omega_max of velocity Verlet, with omega_max from
// a per-disk bound of the Rayleigh quotient. A disk without a spring counts as having one disk
// contact. Never above the true dt_crit of the undamped system.
double stable_step_limit(const Scene& scene, const Simulation& sim);

// Throws ConfigError (exit 2) when the step of the run exceeds that limit once the bonds act:
// a fixed step (key time_step.value) or the automatic one (time_step.safety).
void check_time_step(const Scene& scene, const Simulation& sim, const std::string& when);

// The dashpots lower velocity Verlet's limit (core/timestep.hpp: damped_stable_step), and the
// automatic step's t_c does not see the slip mode's coupling of translation and rotation
// (contact/contact_modes.hpp). The single-contact modes of the scene's smallest disk with their
// dashpots, exact for two free touching disks: the largest stable step, and the largest
// time_step.safety, the step over the t_c that characteristic_time gives a disk with just that
// contact (the ratio does not depend on the disk's size or mass), with the stages' strongest
// local damping. A bound: in a packing the global t_c is set by the most-contacted disks, so the
// step is smaller than this pair's t_c would give (the smoke specimen settles up to safety 0.65
// where this gives 0.53, docs/robustness.md).
struct ContactModeLimit {
  double step = std::numeric_limits<double>::infinity();   // [s]
  double safety = std::numeric_limits<double>::infinity(); // [1]
  std::string step_mode, safety_mode;                      // e.g. "slip of two touching disks"
  double radius = 0.0;                                     // of the smallest disk [m]
  double local_damping = 0.0; // the largest alpha of the stages (contact_modes.hpp)
};
ContactModeLimit contact_mode_limit(const Scene& scene, const Simulation& sim);

} // namespace mhdem::protocol
