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
  // overlap - delta_0 as one fused multiply-add, written out: left to the compiler, it is fused
  // or not depending on the other uses of delta_0 in the caller, and the energy bookkeeping's
  // own evaluations of this law would then round the force differently.
  return std::max(0.0, kun * std::fma(-delta_max, 1.0 - kn / kun, overlap));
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

// Work dissipated in one step by a limit that clamps an incremental spring (Coulomb slider,
// rolling limit): the mean force (old + clamped)/2 times the slip (trial - clamped)/k. Zero when
// the limit did not act (clamped = trial) or the limit is zero (old = clamped = 0).
inline double slip_work(double old, double trial, double clamped, double stiffness) {
  return 0.5 * (old + clamped) * (trial - clamped) / stiffness;
}

// §2.1 energy lost when a Walton–Braun contact is loaded beyond its largest overlap: loading
// along K_n stores K_n^2/K_un of the work, so (1 - K_n/K_un) K_n (d^2 - d_max^2)/2 is lost.
inline double hysteresis_loss(double delta_max_before, double overlap, double kn, double kun) {
  if (overlap <= delta_max_before) return 0.0;
  // The difference of squares as one written-out FMA: left to the compiler, it is contracted
  // one way or the other depending on the code around it (the vectorised pair pass and the
  // scalar law then rounded it differently).
  const double squares = std::fma(overlap, overlap, -(delta_max_before * delta_max_before));
  return 0.5 * kn * (1.0 - kn / kun) * squares;
}

// Energy stored in a Walton–Braun spring at overlap delta whose largest overlap so far is
// delta_max: K_un (delta - delta_0)^2 / 2 above delta_0 = max(delta_max, delta)(1 - K_n/K_un)
// (Simulation::elastic_energy, the same expression).
inline double hysteretic_normal_energy(double overlap, double delta_max, double kn, double kun) {
  if (overlap <= 0.0) return 0.0;
  const double delta0 = std::max(delta_max, overlap) * (1.0 - kn / kun);
  const double stretch = std::max(0.0, overlap - delta0);
  return 0.5 * kun * stretch * stretch;
}

// The force of the normal law at overlap delta for a largest overlap delta_max_before (0 apart).
inline double normal_force_at(double delta, double delta_max_before, double kn, double kun) {
  double dmax = delta_max_before;
  const double f = hysteretic_normal_force(delta, dmax, kn, kun);
  return delta <= 0.0 ? 0.0 : f;
}

// Whether a step from overlap `old` (force f_old) to `overlap` (force f_new) straddles a kink of
// the normal law: the force leaving or reaching zero, or a reload past delta_max_before.
// normal_kink_work is 0 exactly when this is false (its own test); the vectorised pair pass
// evaluates only this and leaves the work to a scalar pass over the pairs it holds for.
inline bool straddles_normal_kink(double old, double overlap, double f_old, double f_new,
                                  double delta_max_before) {
  const bool reloads = (old < delta_max_before) & (overlap > delta_max_before);
  return ((f_old > 0.0) != (f_new > 0.0)) | reloads;
}

// Velocity Verlet applies a contact force only at the step ends, so over a step from overlap
// delta_old = overlap - increment to `overlap` it does the trapezoid work
// (F(delta_old) + F(overlap)) increment / 2 on the normal spring. On a linear branch of the
// law that is exactly the stored-energy change plus hysteresis_loss. Over a step that
// straddles a kink (the force leaving or reaching zero at delta = 0 or delta_0: the contact
// closing or opening; reloading past delta_max) it is not: returns the difference, the energy
// the integrator takes from the disks (> 0, closing) or gives them (< 0, opening) beyond what
// the spring stores and the hysteresis loses; 0 on a step that straddles no kink.
// delta_max_before: the largest overlap before this step. Walls: kn = kun, delta_max 0.
inline double normal_kink_work(double overlap, double increment, double delta_max_before, double kn,
                               double kun) {
  const double old = overlap - increment;
  const double f_old = normal_force_at(old, delta_max_before, kn, kun);
  const double f_new = normal_force_at(overlap, delta_max_before, kn, kun);
  if (!straddles_normal_kink(old, overlap, f_old, f_new, delta_max_before)) return 0.0;
  const double stored_change = hysteretic_normal_energy(overlap, delta_max_before, kn, kun) -
                               hysteretic_normal_energy(old, delta_max_before, kn, kun);
  const double lost = overlap > 0.0 ? hysteresis_loss(delta_max_before, overlap, kn, kun) : 0.0;
  return 0.5 * (f_old + f_new) * increment - stored_change - lost;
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
