#pragma once
// Automatic time step (physics.md §11): the smallest over disks of sqrt(m / sum k_n) and
// sqrt(I / sum k_rot), where the sums run over the springs acting on the disk now.

#include <numbers>
#include <vector>

#include "core/particle_set.hpp"

namespace mhdem {

struct DiskStiffness {
  std::vector<double> translational; // sum of normal (and tangential) spring stiffnesses [N/m]
  std::vector<double> rotational;    // sum of k_s r^2 + k_r [N*m/rad]
};

// Disks with no spring count as having one contact of the stiffest kind (fallback_k, fallback_kr).
double characteristic_time(const ParticleSet& particles, const DiskStiffness& stiffness,
                           double fallback_k, double fallback_krot);

// The stable limit of velocity Verlet, dt_crit = 2 / omega_max, with omega_max bounded from the
// characteristic time t_c = min_i sqrt(m_i / sum_i k): the Rayleigh quotient of the stiffness
// matrix gives omega_max^2 <= 2 max_i (sum_i k) / m_i (each spring k (u_j - u_i)^2 <= 2 k (u_i^2 +
// u_j^2)), so dt_crit >= sqrt(2) t_c. The bound is reached by a disk between two walls and by two
// disks on one spring; a chain wall-disk-disk-wall sits 13 % below its dt_crit. A fixed step above
// this limit is a config error; the automatic step is safety x t_c = safety / sqrt(2) of it
// (default safety 0.2: 0.14 of the limit).
inline double stable_step_limit(double characteristic_time) {
  return std::numbers::sqrt2 * characteristic_time;
}

} // namespace mhdem
