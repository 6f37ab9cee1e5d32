#include "measure/contact_stress.hpp"

#include <cmath>

#include "sim/simulation.hpp"

namespace mhdem::measure {

namespace {

// Sum of -f_i (x) l over disk-disk contacts, with f_i the force on i and l the branch vector
// from i to j (the tensor is not yet symmetrised).
struct BranchSums {
  double xx = 0.0, yy = 0.0, xy = 0.0, yx = 0.0;
  void add(const ParticleSet& p, std::int32_t i, std::int32_t j, const contact::PairLoad& f) {
    const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
    xx -= f.fx * lx;
    yy -= f.fy * ly;
    xy -= f.fx * ly;
    yx -= f.fy * lx;
  }
};

} // namespace

StressTensor contact_stress(const Simulation& sim) {
  const ParticleSet& p = sim.particles;
  BranchSums s;
  const auto& c = sim.pairs;
  // A bonded pair's load holds its bond part (physics.md §8: bond forces count), also while
  // its disks are apart.
  for (std::size_t q = 0; q < c.size(); ++q)
    if (q < c.bonded_count || c.normal_force[q] != 0.0 || c.shear_force_total[q] != 0.0)
      s.add(p, c.i[q], c.j[q], c.load[q]);
  double sxx = s.xx, syy = s.yy;
  for (int w = 0; w < kWallCount; ++w) {
    const auto& wc = sim.wall_contacts[w];
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      if (wc.normal_force[q] == 0.0) continue;
      const std::int32_t i = wc.particle[q];
      // Arm from the centre to the contact point on the wall; normal part only (walls carry
      // shear only with wall friction).
      const double arm = std::abs((kWallIsVertical[w] ? p.x[i] : p.y[i]) - sim.walls.position[w]);
      if (kWallIsVertical[w])
        sxx += wc.normal_force[q] * arm;
      else
        syy += wc.normal_force[q] * arm;
    }
  }
  const double area = sim.walls.area() * sim.thickness();
  return {sxx / area, syy / area, 0.5 * (s.xy + s.yx) / area};
}

} // namespace mhdem::measure
