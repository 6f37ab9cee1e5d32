#include "measure/contact_stress.hpp"

#include <cmath>

#include "sim/simulation.hpp"

namespace mhdem::measure {

StressTensor contact_stress(const Simulation& sim) {
  const ParticleSet& p = sim.particles;
  double sxx = 0.0, syy = 0.0, sxy = 0.0, syx = 0.0;
  const auto& c = sim.pairs;
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (c.normal_force[q] == 0.0 && c.shear_force_total[q] == 0.0) continue;
    const double lx = p.x[c.j[q]] - p.x[c.i[q]], ly = p.y[c.j[q]] - p.y[c.i[q]];
    // -f_i (x) l with f_i the force on i.
    sxx -= c.load[q].fx * lx;
    syy -= c.load[q].fy * ly;
    sxy -= c.load[q].fx * ly;
    syx -= c.load[q].fy * lx;
  }
  const auto& b = sim.bonds; // bond forces count (physics.md §8)
  for (std::size_t q = 0; q < b.size(); ++q) {
    const double lx = p.x[b.j[q]] - p.x[b.i[q]], ly = p.y[b.j[q]] - p.y[b.i[q]];
    sxx -= b.load[q].fx * lx;
    syy -= b.load[q].fy * ly;
    sxy -= b.load[q].fx * ly;
    syx -= b.load[q].fy * lx;
  }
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
  return {sxx / area, syy / area, 0.5 * (sxy + syx) / area};
}

} // namespace mhdem::measure
