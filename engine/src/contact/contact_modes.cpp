#include "contact/contact_modes.hpp"

#include <cmath>

#include "contact/pair_dashpots.hpp"
#include "contact/unbonded_law.hpp"

namespace mhdem::contact {

std::vector<ContactMode> single_contact_modes(const ContactParameters& k, double mass,
                                              double inertia, double radius,
                                              const ContactModeEffects& effects) {
  std::vector<ContactMode> modes;
  const PairDashpots c = pair_dashpots(mass, mass, radius, k);
  const double inv_normal_mass = 2.0 / mass; // 1/m_i + 1/m_j
  modes.push_back(
      {"normal", ContactKind::disk_pair, k.kun * inv_normal_mass, c.normal * inv_normal_mass});
  if (effects.pair_friction) {
    const double inv_slip_mass = 2.0 / mass + 2.0 * radius * radius / inertia;
    modes.push_back(
        {"slip", ContactKind::disk_pair, k.ks * inv_slip_mass, c.shear * inv_slip_mass});
  }
  if (effects.rolling) {
    const double inv_rolling_inertia = 2.0 / inertia; // 1/I_i + 1/I_j
    modes.push_back({"rolling", ContactKind::disk_pair,
                     rolling_stiffness(k.kn, k.rolling_beta, radius) * inv_rolling_inertia,
                     c.rolling * inv_rolling_inertia});
  }
  // A wall is immovable: the disk's own mass; its dashpots are 2 r sqrt(m K) (pair_forces.hpp).
  const double wall_normal_dashpot = k.damping_ratio * 2.0 * std::sqrt(mass * k.wall_kn);
  modes.push_back({"normal", ContactKind::disk_wall, k.wall_kn / mass, wall_normal_dashpot / mass});
  if (effects.wall_friction) {
    const double inv_slip_mass = 1.0 / mass + radius * radius / inertia;
    const double wall_shear_dashpot = k.damping_ratio * 2.0 * std::sqrt(mass * k.wall_ks);
    modes.push_back({"slip", ContactKind::disk_wall, k.wall_ks * inv_slip_mass,
                     wall_shear_dashpot * inv_slip_mass});
  }
  const double stiffening = 1.0 + effects.local_damping;
  for (ContactMode& m : modes) {
    m.omega2 *= stiffening;
    m.gamma *= stiffening;
  }
  return modes;
}

} // namespace mhdem::contact
