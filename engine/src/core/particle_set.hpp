#pragma once
// Disks as structure of arrays. Index = storage slot; id = the disk's input order, used in outputs.

#include <cstdint>
#include <numbers>
#include <vector>

namespace mhdem {

struct ParticleSet {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, omega; // [m], [m/s], [rad/s]
  std::vector<double> fx, fy, torque;      // current resultant [N], [N*m]
  std::vector<double> r, mass, inv_mass, inv_inertia;

  std::size_t size() const { return r.size(); }

  void resize(std::size_t n) {
    for (auto* v :
         {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &r, &mass, &inv_mass, &inv_inertia})
      v->assign(n, 0.0);
    id.assign(n, 0);
  }

  // Disk of density rho and out-of-plane thickness lz: m = rho*pi*r^2*lz, I = m*r^2/2.
  void set_mass_properties(std::size_t p, double rho, double lz) {
    mass[p] = rho * std::numbers::pi * r[p] * r[p] * lz;
    inv_mass[p] = 1.0 / mass[p];
    inv_inertia[p] = 2.0 / (mass[p] * r[p] * r[p]);
  }
};

} // namespace mhdem
