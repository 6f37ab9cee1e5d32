#pragma once
// Strength of pure methane hydrate and its Mohr–Coulomb split into the bond's compressive and
// tensile stress limits (physics.md §1.5, §1.7, §4.2, §4.3; paper Eqs. 7–9).
// Every function here runs per bond per step (sigma_w and the strain rate change every step):
// inline, no allocation, no throw. check_strength_parameters() validates once, up front.

#include <algorithm>
#include <cmath>

#include "material/mh_modulus.hpp"
#include "mhdem/mh_parameters.hpp"

namespace mhdem::material {

// §4.2 linear placeholder [ASSUMPTION]: q* [Pa] at 1 %/min.
inline double linear_peak_strength(double water_pressure, double temperature_k, double density,
                                   const LinearPeakStrength& c, double water_density) {
  return c.q_ref + c.k_sigma * (water_pressure - c.sigma_ref) + c.k_t * (temperature_k - c.t_ref) +
         c.k_rho * (density - c.rho_ref) / water_density;
}

// §4.2 Eq.-22-style form, for the real coefficients of ref [42] once known: q* [Pa] at 1 %/min.
inline double paper_form_peak_strength(double water_pressure, double temperature_k, double density,
                                       const PaperFormPeakStrength& c, double atmospheric_pressure,
                                       double water_density) {
  return atmospheric_pressure * (c.a1 * water_pressure / atmospheric_pressure +
                                 c.a2 * temperature_ratio(temperature_k, c.temperature) +
                                 c.a3 * density / water_density + c.a4);
}

// q*_max(T, sigma_w, rho) [Pa] of the chosen form, at the MH temperature and density of `mh`.
inline double peak_strength(double water_pressure, const MhBondParameters& mh) {
  if (mh.strength_form == PeakStrengthForm::linear)
    return linear_peak_strength(water_pressure, mh.temperature, mh.density, mh.linear_strength,
                                mh.water_density_4c);
  return paper_form_peak_strength(water_pressure, mh.temperature, mh.density, mh.paper_strength,
                                  mh.atmospheric_pressure, mh.water_density_4c);
}

// N_phi = (1 + sin phi)/(1 - sin phi), read off the sigma_w-slope of q* as the slope of the
// triaxial MC line q = q0 + (N_phi - 1) sigma_3 [ASSUMPTION, §1.5].
inline double mohr_coulomb_n_phi(const MhBondParameters& mh) {
  return 1.0 + (mh.strength_form == PeakStrengthForm::linear ? mh.linear_strength.k_sigma
                                                             : mh.paper_strength.a1);
}

// Eq. 9's a at temperature_k. With sign_fix, a = +|a| above T* so that strength rises with rate
// at 283 K as the paper's text says (errata 16).
inline double rate_slope(const RateCoefficient& c, double temperature_k) {
  return c.sign_fix && temperature_k > c.t_star ? std::abs(c.a) : c.a;
}

// Eq. 9, xi [Pa per decade of strain rate] = a sigma_w (T_K/T* + b).
inline double rate_coefficient(double water_pressure, double temperature_k,
                               const RateCoefficient& c) {
  return rate_slope(c, temperature_k) * water_pressure * (temperature_k / c.t_star + c.b);
}

// c with the sign fix applied for temperature_k (a as rate_coefficient takes it, sign_fix off):
// the same xi at that temperature, with no choice left for a loop over bonds to make.
inline RateCoefficient with_sign_fix_applied(RateCoefficient c, double temperature_k) {
  c.a = rate_slope(c, temperature_k);
  c.sign_fix = false;
  return c;
}

// 1/s -> %/min: x 100 % x 60 s/min. Eq. 8 needs %/min so that q_max = q* at 1 %/min (errata 15).
inline constexpr double percent_per_minute_per_inverse_second = 6000.0;
inline constexpr double percent_per_minute(double rate_per_second) {
  return rate_per_second * percent_per_minute_per_inverse_second;
}

// Eq. 8 with the §1.7 clamps [ASSUMPTION]: q_max = q* + xi log10(max(rate, min_rate)), at least
// min_strength_fraction q*. A non-positive q* (outside the placeholder's range) gives 0: the bond
// then has no strength and breaks at its first check.
inline double rate_dependent_strength(double peak_strength, double xi, double rate_percent_per_min,
                                      const RateCoefficient& c) {
  const double q = peak_strength + xi * std::log10(std::max(rate_percent_per_min, c.min_rate));
  return std::max({q, c.min_strength_fraction * peak_strength, 0.0});
}

// Stress limits of a bond [Pa] (§1.5, paper Eq. 7): q_max,c = sigma_c - sigma_w and
// q_max,t = sigma_w - sigma_t, both positive.
struct StrengthLimits {
  double compression = 0.0; // q_max,c
  double tension = 0.0;     // q_max,t
};

// MC circles through sigma_3 = sigma_w (compression) and sigma_1 = sigma_w (tension) of the line
// q = q0 + (N_phi - 1) sigma_3 give q_max,c = q_max and q_max,t = q_max / N_phi.
inline StrengthLimits mohr_coulomb_split(double rate_dependent_strength, double n_phi) {
  return {rate_dependent_strength, rate_dependent_strength / n_phi};
}

// The whole chain of §1.8 for one bond: q*, xi, q_max at the bond strain rate, MC split.
// rate_percent_per_min is the physical rate (a time-scaled run divides by its scale first).
inline StrengthLimits bond_strength_limits(double water_pressure, double rate_percent_per_min,
                                           const MhBondParameters& mh) {
  const double q_star = peak_strength(water_pressure, mh);
  const double xi = rate_coefficient(water_pressure, mh.temperature, mh.rate);
  return mohr_coulomb_split(rate_dependent_strength(q_star, xi, rate_percent_per_min, mh.rate),
                            mohr_coulomb_n_phi(mh));
}

// Throws std::invalid_argument naming the first parameter outside the domain the formulas above
// need (N_phi >= 1, i.e. phi >= 0; T* > 0; min_rate > 0; min_strength_fraction in [0, 1];
// p_a, rho_w > 0). Call once when a run is set up, never per step.
void check_strength_parameters(const MhBondParameters& mh);

} // namespace mhdem::material
