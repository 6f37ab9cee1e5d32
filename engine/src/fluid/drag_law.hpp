#pragma once
// Fluid-particle drag: the Gidaspow switch between Ergun and Wen-Yu (physics.md §6.4), with the
// paper's Eqs. 14-17 corrected (errata 6, 7). beta is per unit mixture volume and per unit slip
// velocity, f_drag = beta (U - u_p) [N/m^3] acts on the particles; the fluid receives -f_drag.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mhdem/fluid_parameters.hpp"

namespace mhdem::fluid {

inline constexpr double kErgunMaxPorosity = 0.8;        // Ergun for n <= 0.8, Wen-Yu above
inline constexpr double kNewtonRegimeReynolds = 1000.0; // C_D = 0.44 above (Eq. 16)
inline constexpr double kWenYuExponent = -2.65;         // "-265" in the paper's Eq. 15

// Re = n rho d |U - u_p| / mu (paper Eq. 17).
inline double reynolds(double porosity, double density, double diameter, double slip,
                       double viscosity) {
  return porosity * density * diameter * std::abs(slip) / viscosity;
}

// C_D Re = 24 (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 Re above: finite at Re = 0, where C_D
// itself diverges (Stokes), so the Wen-Yu branch is evaluated through this product.
inline double drag_coefficient_times_reynolds(double re) {
  return re <= kNewtonRegimeReynolds ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re;
}

// C_D of paper Eq. 16 (Schiller-Naumann below Re = 1000, Newton's 0.44 above). Re > 0.
double drag_coefficient(double re);

// beta [Pa s/m^2] for porosity n, fluid density rho, viscosity mu, mean particle diameter d and
// slip |U - u_p|.
//   n <= 0.8 (Ergun):  150 (1-n)^2 mu/(n d^2) + 1.75 (1-n) rho |slip|/d
//   n >  0.8 (Wen-Yu): 0.75 C_D Re (1-n) n^-2.65 mu/d^2
// No solid (n >= 1) gives 0 whatever d is.
inline double interphase_coefficient(double porosity, double density, double viscosity,
                                     double diameter, double slip_magnitude) {
  const double solid = 1.0 - porosity;
  if (solid <= 0.0) return 0.0;
  const double d2 = diameter * diameter;
  if (porosity <= kErgunMaxPorosity)
    return 150.0 * solid * solid * viscosity / (porosity * d2) +
           1.75 * solid * density * slip_magnitude / diameter;
  const double re = reynolds(porosity, density, diameter, slip_magnitude, viscosity);
  return 0.75 * drag_coefficient_times_reynolds(re) * solid * std::pow(porosity, kWenYuExponent) *
         viscosity / d2;
}

// 2D disk-area porosity -> the 3D porosity of a packing with the same contact topology,
// n3 = 1 - (2/sqrt(pi sqrt 3)) (1 - n2)^1.5 (physics.md §6.3): 0.20 -> 0.387.
inline double equivalent_3d_porosity(double porosity_2d) {
  const double factor = 2.0 / std::sqrt(std::numbers::pi * std::numbers::sqrt3);
  const double solid = std::max(0.0, 1.0 - porosity_2d);
  return 1.0 - factor * solid * std::sqrt(solid);
}

inline double drag_porosity(PorosityMode mode, double porosity_2d) {
  return mode == PorosityMode::equivalent3d ? equivalent_3d_porosity(porosity_2d) : porosity_2d;
}

// One component of the drag on particle i, F_d,i = beta (U - u_p) V_p,i / (1 - n): the cell total
// f_drag V_cell shared in proportion to particle volume. `solid_porosity` must be the porosity
// whose solid fraction the particle volumes fill (raw 2D), so that the shares add up to the
// reaction the fluid receives.
inline double particle_drag(double beta, double slip_component, double particle_volume,
                            double solid_porosity) {
  const double solid = 1.0 - solid_porosity;
  return solid > 0.0 ? beta * slip_component * particle_volume / solid : 0.0;
}

// The drag coefficient per unit mixture volume when beta is evaluated at a drag porosity n_d other
// than the raw 2D porosity n (equivalent3d): the drag per unit solid volume is beta(n_d)/(1 - n_d)
// x slip [physics.md §6.4 with n_d], so the mixture coefficient is beta (1 - n)/(1 - n_d). With it
// the per-particle share particle_drag(., n) is beta(n_d) slip V_p/(1 - n_d): the single-particle
// limit n -> 1 is then the Eq. 16 drag whatever the porosity mode.
inline double mixture_drag_coefficient(double beta_at_drag_porosity, double drag_porosity_value,
                                       double raw_porosity) {
  const double solid_drag = 1.0 - drag_porosity_value;
  return solid_drag > 0.0 ? beta_at_drag_porosity * (1.0 - raw_porosity) / solid_drag : 0.0;
}

// The drag on a particle per unit particle volume and slip, F_d,i / (V_p (U - u_p)) =
// beta(n_d) / (1 - n_d) (particle_drag of mixture_drag_coefficient: the raw porosity cancels).
// In Ergun's range (n_d <= 0.8) it is `linear` + `quadratic` |slip|, both fixed by the cell, so a
// cell's disks share them; Wen-Yu's C_D Re is a power of the slip, so there `split` is false and
// each disk needs particle_drag_per_slip_at. 0 where the cell holds no solid (either porosity).
struct ParticleDragPerSlip {
  double linear;    // [Pa s/m^2]
  double quadratic; // [kg/m^4], times |slip|
  bool split;
};
inline ParticleDragPerSlip particle_drag_per_slip(double drag_porosity_value, double raw_porosity,
                                                  double density, double viscosity,
                                                  double diameter) {
  const double solid_drag = 1.0 - drag_porosity_value;
  if (!(solid_drag > 0.0) || !(raw_porosity < 1.0)) return {0.0, 0.0, true};
  if (drag_porosity_value > kErgunMaxPorosity) return {0.0, 0.0, false};
  return {150.0 * solid_drag * viscosity / (drag_porosity_value * diameter * diameter),
          1.75 * density / diameter, true};
}
// The same at a given slip magnitude, for any porosity (both branches).
inline double particle_drag_per_slip_at(double drag_porosity_value, double raw_porosity,
                                        double density, double viscosity, double diameter,
                                        double slip_magnitude) {
  const double solid_drag = 1.0 - drag_porosity_value;
  if (!(solid_drag > 0.0) || !(raw_porosity < 1.0)) return 0.0;
  return interphase_coefficient(drag_porosity_value, density, viscosity, diameter, slip_magnitude) /
         solid_drag;
}
} // namespace mhdem::fluid
