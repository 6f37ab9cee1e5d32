#include "protocol/bond_activation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "contact/unbonded_law.hpp"
#include "core/cell_grid.hpp"
#include "material/bond_geometry.hpp"
#include "material/bond_resistance.hpp"
#include "material/mh_modulus.hpp"
#include "material/mh_saturation.hpp"
#include "mhdem/errors.hpp"
#include "protocol/stable_step.hpp"

namespace mhdem::protocol {

namespace {

struct Candidates {
  std::vector<std::int32_t> i, j;
  std::vector<double> common_radius, min_thickness;
};

// Disk pairs with gap <= g_max (physics.md §5.3). No disk–wall bonds.
Candidates bondable_pairs(const Simulation& sim, const BondActivation& act) {
  const ParticleSet& p = sim.particles;
  // A search radius a little above g_max so that pairs at exactly g_max are found.
  const NeighbourPairs np = find_neighbour_pairs(p, std::max(act.max_gap * 1.001, 1e-12));
  Candidates c;
  for (std::size_t k = 0; k < np.i.size(); ++k) {
    const std::int32_t a = np.i[k], b = np.j[k];
    const double gap = std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]) - p.r[a] - p.r[b];
    if (gap > act.max_gap) continue;
    c.i.push_back(a);
    c.j.push_back(b);
    c.common_radius.push_back(material::common_radius(p.r[a], p.r[b]));
    c.min_thickness.push_back(material::initial_min_thickness(gap, act.min_thickness_floor));
  }
  return c;
}

} // namespace

BondActivationReport activate_bonds(const Scene& scene, const Stage& stage, Simulation& sim) {
  const BondActivation& act = stage.bonding;
  const MhBondParameters& mh = scene.mh;
  if (sim.bonds.activated > 0)
    throw RunError("stage '" + stage.name + "': the bonds were activated already");
  // A bond must stay in the neighbour list (its pair carries the particle part and, once broken,
  // the mu^b flag), so it may span at most the skin.
  if (act.max_gap >= 0.5 * sim.skin())
    throw RunError("stage '" + stage.name + "': bonding.max_gap = " + std::to_string(act.max_gap) +
                   " m must be below half the neighbour skin (" + std::to_string(0.5 * sim.skin()) +
                   " m); raise neighbour.skin");
  const Candidates c = bondable_pairs(sim, act);
  if (c.i.empty())
    throw RunError("stage '" + stage.name + "': no disk pair has a gap <= max_gap = " +
                   std::to_string(act.max_gap) + " m, so no bond can be made");
  const double porosity = sim.porosity();
  const material::PoreSpace pores{sim.walls.area(), porosity / (1.0 - porosity)};
  material::WidthRatioSolution beta;
  try {
    beta = material::solve_width_ratio(c.common_radius, c.min_thickness, pores, act,
                                       mh.max_width_ratio);
  } catch (const std::invalid_argument& e) {
    throw RunError("stage '" + stage.name + "': " + e.what());
  }
  if (beta.clamped)
    std::fprintf(stderr,
                 "mhdem: warning: stage '%s': S_MH = %.4g needs a bond width ratio above "
                 "max_width_ratio = %.3g; bonds made at the maximum give S_MH = %.4g\n",
                 stage.name.c_str(), act.saturation, mh.max_width_ratio, beta.saturation);

  // Stiffness from E at the pore pressure of activation (§1.4), fixed for the rest of the run.
  const double modulus = material::young_modulus(sim.water_pressure(), mh);
  BondActivationReport report;
  report.young_modulus = modulus;
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    material::BondGeometry g;
    material::BondStiffness s;
    try {
      g = material::bond_geometry(c.common_radius[k], beta.width_ratio, c.min_thickness[k]);
      s = material::bond_stiffness(g, modulus, scene.thickness);
    } catch (const std::invalid_argument& e) {
      throw RunError("stage '" + stage.name + "': " + e.what());
    }
    sim.add_bond(c.i[k], c.j[k], contact::bond_constants(g, s, mh.rolling_length));
    report.mean_width += g.width;
    report.mean_thickness += g.mean_thickness;
    report.mean_normal_stiffness += s.normal;
  }
  sim.finish_adding_bonds();
  check_time_step(scene, sim,
                  "once stage '" + stage.name + "' has made " + std::to_string(c.i.size()) +
                      " bonds");
  const double n = static_cast<double>(c.i.size());
  report.bonds = static_cast<std::int64_t>(c.i.size());
  report.width_ratio = beta.width_ratio;
  report.clamped = beta.clamped;
  report.target_saturation = act.saturation;
  report.achieved_saturation = beta.saturation;
  report.mean_width /= n;
  report.mean_thickness /= n;
  report.mean_normal_stiffness /= n;
  return report;
}

} // namespace mhdem::protocol
