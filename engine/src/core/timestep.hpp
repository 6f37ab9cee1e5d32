#pragma once
// Automatic time step (physics.md §11): the smallest over disks of sqrt(m / sum k_n) and
// sqrt(I / sum k_rot), where the sums run over the springs acting on the disk now.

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

} // namespace mhdem
