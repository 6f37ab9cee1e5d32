#include "contact/restitution.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "contact/unbonded_law.hpp"

namespace mhdem::contact {

double damping_ratio_eq25(double restitution) {
  const double le = std::log(restitution);
  return -le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
}

// Dimensionless impact: unit effective mass and loading stiffness, unit approach speed. Velocity
// Verlet with 2e5 steps per natural period resolves e to about 1e-5.
double restitution_of_law(double damping_ratio, double kn_over_kun) {
  const double kun = 1.0 / kn_over_kun;
  const double c = 2.0 * damping_ratio;
  const double dt = 2.0 * std::numbers::pi / 2.0e5;
  double x = 0.0, v = 1.0, delta_max = 0.0;
  auto force = [&](double xx, double vv) {
    double dmax = delta_max;
    const double spring = hysteretic_normal_force(xx, dmax, 1.0, kun);
    return std::max(0.0, spring + c * vv);
  };
  double a = 0.0;
  for (int i = 0; i < 4000000; ++i) {
    v += 0.5 * dt * a;
    x += dt * v;
    delta_max = std::max(delta_max, x);
    a = -force(x, v);
    v += 0.5 * dt * a;
    if (v < 0.0 && a == 0.0) return -v; // force gone while separating: free flight from here
    if (x <= 0.0) return -v;
  }
  return 0.0; // over-damped: never separates
}

double damping_ratio_exact(double restitution, double kn_over_kun) {
  const double e_max = restitution_of_law(0.0, kn_over_kun);
  if (restitution > e_max + 1e-12)
    throw std::invalid_argument(
        "restitution " + std::to_string(restitution) +
        " exceeds the hysteresis limit sqrt(kn/kun) = " + std::to_string(e_max));
  if (restitution >= e_max) return 0.0;
  double lo = 0.0, hi = 1.0; // restitution_of_law falls monotonically with the damping ratio
  while (restitution_of_law(hi, kn_over_kun) > restitution && hi < 64.0) hi *= 2.0;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_law(mid, kn_over_kun) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double damping_ratio(const Damping& damping, double kn_over_kun) {
  return damping.calibration == RestitutionCalibration::paper_eq25
             ? damping_ratio_eq25(damping.restitution)
             : damping_ratio_exact(damping.restitution, kn_over_kun);
}

} // namespace mhdem::contact
