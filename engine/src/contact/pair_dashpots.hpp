#pragma once
// Physics.md §3: the dashpot coefficients of a disk pair, shared by the pair constants and the
// bonds (a bond carries its contact's dashpots while the disks are apart), one set of
// expressions so that both round alike.

#include <cmath>

#include "contact/contact_parameters.hpp"

namespace mhdem::contact {

struct PairDashpots {
  double normal = 0.0;  // c_n = 2 r_n sqrt(m_eff K_n) [N*s/m]
  double shear = 0.0;   // c_s = 2 r_s sqrt(m_eff K_s) [N*s/m]
  double rolling = 0.0; // c_m = (beta R̄)^2 c_n / 12 [N*m*s/rad]
};

// mi, mj: the disks' masses; rbar: their common radius (common_radius).
inline PairDashpots pair_dashpots(double mi, double mj, double rbar, const ContactParameters& k) {
  const double meff = mi * mj / (mi + mj);
  PairDashpots c;
  c.normal = k.damping_ratio * 2.0 * std::sqrt(meff * k.kn);
  c.shear = k.damping_ratio * 2.0 * std::sqrt(meff * k.ks);
  const double b = rbar * k.rolling_beta;
  c.rolling = b * b * c.normal / 12.0;
  return c;
}

} // namespace mhdem::contact
