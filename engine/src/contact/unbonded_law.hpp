#pragma once
// The unbonded (particle) contact law, physics.md §2: small pure functions on one contact.

#include <algorithm>
#include <cmath>

namespace mhdem::contact {

// §2.1 linear hysteretic normal spring (Walton–Braun). Updates delta_max; returns F_n^p >= 0.
inline double hysteretic_normal_force(double overlap, double& delta_max, double kn, double kun) {
  if (overlap >= delta_max) {
    delta_max = overlap;
    return kn * overlap;
  }
  const double delta0 = delta_max * (1.0 - kn / kun);
  return std::max(0.0, kun * (overlap - delta0));
}

// §2.2 incremental tangential spring with a Coulomb slider. Returns true when sliding.
inline bool tangential_force(double& fs, double slip_increment, double ks, double friction,
                             double fn) {
  fs -= ks * slip_increment;
  const double limit = friction * fn;
  if (std::abs(fs) > limit) {
    fs = std::copysign(limit, fs);
    return true;
  }
  return false;
}

// §2.3 rolling spring with the strip limit M_lim = F_n * beta * Rbar / 6. Returns true at the
// limit.
inline bool rolling_moment(double& moment, double rotation_increment, double km, double limit) {
  moment -= km * rotation_increment;
  if (std::abs(moment) > limit) {
    moment = std::copysign(limit, moment);
    return true;
  }
  return false;
}

inline double common_radius(double ri, double rj) {
  return 2.0 * ri * rj / (ri + rj);
}

// §2.3: K_m^p = K_n^p (beta R)^2 / 12.
inline double rolling_stiffness(double kn, double beta, double rbar) {
  const double b = beta * rbar;
  return kn * b * b / 12.0;
}
inline double rolling_limit(double fn, double beta, double rbar) {
  return fn * beta * rbar / 6.0;
}

} // namespace mhdem::contact
