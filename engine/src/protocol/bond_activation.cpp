#include "protocol/bond_activation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "contact/unbonded_law.hpp"
#include "core/cell_grid.hpp"
#include "fluid/grid_solver.hpp"
#include "material/bond_geometry.hpp"
#include "material/bond_resistance.hpp"
#include "material/mh_modulus.hpp"
#include "material/mh_saturation.hpp"
#include "mhdem/errors.hpp"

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

std::string describe(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

} // namespace

// Per disk i, 2 E_pot = q^T K q <= sum_i (T_i |u_i|^2 + R_i theta_i^2) term by term:
//   k_n (du.n)^2 + k_s (du.t + r_i th_i + r_j th_j)^2
//     <= 2 max(k_n, 2 k_s) (|u_i|^2 + |u_j|^2) + 4 k_s (r_i^2 th_i^2 + r_j^2 th_j^2),
//   k_r (th_i - th_j)^2 <= 2 k_r (th_i^2 + th_j^2),
// a wall: k_n (u.n)^2 + k_s (u.t + r th)^2 <= max(k_n, 2 k_s) |u|^2 + 2 k_s r^2 th^2; the fluid
// spring k |u|^2. Hence omega_max^2 <= max_i max(T_i / m_i, R_i / I_i). Exact for a disk between
// two walls and for a chain wall-disk-disk-wall without shear springs (k_s <= k_n / 2).
double stable_step_limit(const Scene& scene, const Simulation& sim) {
  const ParticleSet& p = sim.particles;
  const contact::ContactParameters& k = sim.contact_parameters();
  const std::size_t n = p.size();
  std::vector<double> t(n, 0.0), rot(n, 0.0);
  const bool rolling = scene.effects.rolling_resistance;
  const double kn_pair = std::max(k.kn, k.kun);
  const auto add_pair = [&](std::int32_t i, std::int32_t j, double kn, double ks, double kr) {
    const double kt = 2.0 * std::max(kn, 2.0 * ks);
    t[i] += kt;
    t[j] += kt;
    rot[i] += 4.0 * ks * p.r[i] * p.r[i] + 2.0 * kr;
    rot[j] += 4.0 * ks * p.r[j] * p.r[j] + 2.0 * kr;
  };
  const auto pair_kr = [&](std::int32_t i, std::int32_t j) {
    return rolling ? contact::rolling_stiffness(k.kn, k.rolling_beta,
                                                material::common_radius(p.r[i], p.r[j]))
                   : 0.0;
  };
  const contact::ContactStore& pairs = sim.pairs;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::int32_t i = pairs.i[q], j = pairs.j[q];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], rs = p.r[i] + p.r[j];
    if (dx * dx + dy * dy < rs * rs) add_pair(i, j, kn_pair, k.ks, pair_kr(i, j));
  }
  const contact::BondStore& b = sim.bonds;
  for (std::size_t q = 0; q < b.size(); ++q) add_pair(b.i[q], b.j[q], b.kn[q], b.ks[q], b.kr[q]);
  const double wall_ks = k.wall_friction > 0.0 ? k.wall_ks : 0.0;
  for (int w = 0; w < kWallCount; ++w)
    for (const std::int32_t i : sim.wall_contacts[w].particle) {
      const double centre = kWallIsVertical[w] ? p.x[i] : p.y[i];
      if (p.r[i] - kWallInwardSign[w] * (centre - sim.walls.position[w]) <= 0.0) continue;
      t[i] += std::max(k.wall_kn, 2.0 * wall_ks);
      rot[i] += 2.0 * wall_ks * p.r[i] * p.r[i];
    }
  // The gridded fluid's spring on a disk (as in Simulation::characteristic_time).
  if (const PoreFluidCoupling* f = sim.pore_fluid(); f && f->grid()) {
    const double cell_w = sim.walls.width() / f->grid()->nx();
    const double cell_h = sim.walls.height() / f->grid()->ny();
    const double k_f = f->bulk_modulus() / std::max(sim.porosity(), 0.05);
    for (std::size_t i = 0; i < n; ++i)
      t[i] += k_f * std::numbers::pi * p.r[i] * p.r[i] * 2.0 * p.r[i] /
              (cell_w * cell_h * std::min(cell_w, cell_h));
  }
  double omega2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double ti = t[i], ri = rot[i];
    if (ti == 0.0) { // a free disk may meet another one any step
      ti = 2.0 * std::max(kn_pair, 2.0 * k.ks);
      ri = 4.0 * k.ks * p.r[i] * p.r[i];
    }
    omega2 = std::max({omega2, ti * p.inv_mass[i], ri * p.inv_inertia[i]});
  }
  return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

void check_time_step(const Scene& scene, const Simulation& sim, const std::string& when) {
  const double limit = stable_step_limit(scene, sim);
  const double dt = sim.time_step();
  if (dt <= limit) return;
  // The same one-line form as every config error (FILE: key: expected ..., got ...).
  std::string msg = scene.source_file;
  if (scene.time_step.automatic)
    msg.append(": time_step.safety: expected <= ")
        .append(describe(scene.time_step.safety * limit / dt))
        .append(" (the automatic step ")
        .append(describe(dt))
        .append(" s would exceed the stable limit 2/omega_max = ")
        .append(describe(limit))
        .append(" s ")
        .append(when)
        .append("), got ")
        .append(describe(scene.time_step.safety));
  else
    msg.append(": time_step.value: expected <= ")
        .append(describe(limit))
        .append(" s (the stable limit 2/omega_max of velocity Verlet ")
        .append(when)
        .append("), got ")
        .append(describe(dt));
  throw ConfigError(msg);
}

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
