#include "protocol/stable_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "contact/contact_modes.hpp"
#include "contact/unbonded_law.hpp"
#include "core/timestep.hpp"
#include "fluid/grid_solver.hpp"
#include "material/bond_geometry.hpp"
#include "mhdem/errors.hpp"

namespace mhdem::protocol {

namespace {

std::string describe(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

// Tangential springs act where some stage (or the scene) has friction, or a broken bond's mu^b.
bool any_pair_friction(const Scene& scene) {
  bool any = scene.particle.friction > 0.0 || (scene.effects.bonds && scene.mh.friction > 0.0);
  for (const Stage& st : scene.stages) any = any || st.friction > 0.0; // unset: NaN, false
  return any;
}

double largest_local_damping(const Scene& scene) {
  double alpha = 0.0;
  for (const Stage& st : scene.stages) alpha = std::max(alpha, st.local_damping);
  return alpha;
}

std::string describe_mode(const contact::ContactMode& m) {
  return std::string(m.name) + (m.kind == contact::ContactKind::disk_pair
                                    ? " mode of two touching disks"
                                    : " mode of a disk on a wall");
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

ContactModeLimit contact_mode_limit(const Scene& scene, const Simulation& sim) {
  ContactModeLimit limit;
  const ParticleSet& p = sim.particles;
  if (p.size() == 0) return limit;
  const std::size_t smallest =
      static_cast<std::size_t>(std::min_element(p.r.begin(), p.r.end()) - p.r.begin());
  const double mass = p.mass[smallest], inertia = 1.0 / p.inv_inertia[smallest];
  limit.radius = p.r[smallest];
  const contact::ContactParameters& k = sim.contact_parameters();
  const contact::ContactModeEffects effects{any_pair_friction(scene), k.wall_friction > 0.0,
                                            scene.effects.rolling_resistance,
                                            largest_local_damping(scene)};
  limit.local_damping = effects.local_damping;
  for (const contact::ContactMode& m :
       contact::single_contact_modes(k, mass, inertia, limit.radius, effects)) {
    const double step = damped_stable_step(m.omega2, m.gamma);
    const double safety = step / sim.single_contact_time(smallest, m.kind);
    if (step < limit.step) {
      limit.step = step;
      limit.step_mode = describe_mode(m);
    }
    if (safety < limit.safety) {
      limit.safety = safety;
      limit.safety_mode = describe_mode(m);
    }
  }
  return limit;
}

} // namespace mhdem::protocol
