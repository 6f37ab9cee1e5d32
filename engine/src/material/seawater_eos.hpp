#pragma once
// Li's (1967) Tait-Gibson state equation for sea water, paper Eq. 12 as corrected in physics.md
// §6.2 and errata 5: inside the formula P and A* are in bar, t_C in °C, S in per mille, log10.
// The API is SI (Pa, kg/m^3).

#include "mhdem/fluid_parameters.hpp"

namespace mhdem::material {

class SeawaterEos {
public:
  static constexpr double kTaitC = 0.315;      // C of Eq. 12 [-]
  static constexpr double kPascalPerBar = 1e5; // the formula's pressure unit

  explicit SeawaterEos(const SeawaterParameters& parameters = {});

  // rho(p): (rho - rho0)/rho = C' log10((A* + P)/(A* + P0)). Defined for p > -A* (about -306 MPa
  // at 10 °C, S = 35: the fluid would have to sustain that much tension).
  double density(double pressure_pa) const;
  // The exact inverse: P = (A* + P0) 10^(X/C') - A*, X = (rho - rho0)/rho.
  double pressure(double density) const;
  // K = rho dp/drho = ln(10) (A* + P)/C' x rho0/rho, the exact derivative of the closed form [Pa].
  double bulk_modulus(double pressure_pa) const;
  // density(p) and bulk_modulus(p) from one logarithm (the gridded fluid's Newton needs both in
  // every cell at every iteration); the same values to the bit.
  struct State {
    double density;      // [kg/m^3]
    double bulk_modulus; // [Pa]
  };
  State state(double pressure_pa) const;
  // c = sqrt(K/rho) [m/s].
  double sound_speed(double pressure_pa) const;

  // A* = (2670 + 6.89656 S) + (19.39 - 0.0703178 S) t_C - 0.223 t_C^2 [bar].
  double a_star_bar() const { return a_star_bar_; }
  // C' = C (1 - S/1000): the water mass fraction times C.
  double c_prime() const { return c_prime_; }
  const SeawaterParameters& parameters() const { return parameters_; }

private:
  SeawaterParameters parameters_;
  double a_star_bar_;
  double c_prime_;
  double a_star_plus_p0_bar_; // A* + P0, the scale of the logarithm
};

} // namespace mhdem::material
