#include "material/seawater_eos.hpp"

#include <cmath>
#include <numbers>

namespace mhdem::material {

namespace {

double tait_a_star_bar(double salinity, double t_c) {
  return (2670.0 + 6.89656 * salinity) + (19.39 - 0.0703178 * salinity) * t_c - 0.223 * t_c * t_c;
}

} // namespace

SeawaterEos::SeawaterEos(const SeawaterParameters& parameters)
    : parameters_(parameters)
    , a_star_bar_(tait_a_star_bar(parameters.salinity, parameters.temperature_C))
    , c_prime_(kTaitC * (1.0 - parameters.salinity * 1e-3))
    , a_star_plus_p0_bar_(a_star_bar_ + parameters.reference_pressure / kPascalPerBar) {}

double SeawaterEos::density(double pressure_pa) const {
  const double p_bar = pressure_pa / kPascalPerBar;
  const double x = c_prime_ * std::log10((a_star_bar_ + p_bar) / a_star_plus_p0_bar_);
  return parameters_.reference_density / (1.0 - x);
}

double SeawaterEos::pressure(double density) const {
  const double x = 1.0 - parameters_.reference_density / density;
  return (a_star_plus_p0_bar_ * std::pow(10.0, x / c_prime_) - a_star_bar_) * kPascalPerBar;
}

double SeawaterEos::bulk_modulus(double pressure_pa) const {
  return state(pressure_pa).bulk_modulus;
}

SeawaterEos::State SeawaterEos::state(double pressure_pa) const {
  const double rho = density(pressure_pa);
  const double a_plus_p_pa = a_star_bar_ * kPascalPerBar + pressure_pa;
  const double rho0_over_rho = parameters_.reference_density / rho;
  return {rho, std::numbers::ln10 * a_plus_p_pa / c_prime_ * rho0_over_rho};
}

double SeawaterEos::sound_speed(double pressure_pa) const {
  return std::sqrt(bulk_modulus(pressure_pa) / density(pressure_pa));
}

} // namespace mhdem::material
