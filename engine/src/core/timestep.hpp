#pragma once
// Automatic time step (physics.md §11): the smallest over disks of sqrt(m / sum k_n) and
// sqrt(I / sum k_rot), where the sums run over the springs acting on the disk now.

#include <cmath>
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

// The stable step of velocity Verlet on one damped mode x'' = -omega2 x - gamma x', its dashpot
// read at the half-step velocity as sim/simulation.cpp does (gamma = 2 zeta omega): the step
// maps (x_n, dt v_{n-1/2}) by a matrix of trace 2 - omega2 dt^2 - gamma dt and determinant
// 1 - gamma dt, whose eigenvalues stay inside the unit circle (Jury) for
// omega2 dt^2 + 2 gamma dt < 4, i.e. dt < 2 (sqrt(1 + zeta^2) - zeta) / omega: 2 / omega without
// damping, 18 % less at zeta = 0.2, 38 % less at zeta = 0.5.
inline double damped_stable_step(double omega2, double gamma) {
  return 4.0 / (gamma + std::sqrt(gamma * gamma + 4.0 * omega2));
}

} // namespace mhdem
