#pragma once
// Single-particle settling in a quiescent fluid (physics.md §6.8a, paper Fig. 7): one disk
// released from rest in a closed box of fluid (grid mode, gravity), against the ODE
//   m dv/dt = -(m - rho_f V) g + 0.75 C_D(Re) rho_f V v|v| / d,   Re = rho_f d |v| / mu,
// which is Eq. 16's C_D with the Wen–Yu drag of §6.4 at n -> 1 (0.75 C_D rho V v^2/d equals
// 1/2 C_D rho A v^2 with A = 1.5 V/d, the projected area of a sphere of that volume).
// One set-up for tests/validation/test_settling.cpp (which asserts) and `mhdem-validate
// settling` (which writes the curves of the figure).

#include "mhdem/particles_input.hpp"
#include "mhdem/scene.hpp"

namespace mhdem::cases {

inline constexpr double kSettlingDiameter = 2e-3;       // [m]
inline constexpr double kSettlingSolidDensity = 2650.0; // [kg/m^3]
inline constexpr double kSettlingFluidDensity = 1000.0; // [kg/m^3]
inline constexpr double kSettlingGravity = 9.81;        // [m/s^2]

struct SettlingOde {
  double viscosity; // mu [Pa s]
  double acceleration(double v) const;
  // RK4 over `duration` in `substeps` equal steps, from velocity v.
  double advance(double v, double duration, int substeps) const;
  double velocity(double t, int substeps = 20000) const { return advance(0.0, t, substeps); }
  // Falling speed (> 0): 2 s is terminal for every viscosity used here.
  double terminal_speed() const { return -velocity(2.0); }
};

// mu for a terminal Reynolds number: at terminal speed C_D v^2 = (4/3)(rho_s/rho_f - 1) g d.
double settling_viscosity(double terminal_reynolds);
// The inertial time scale v_terminal / (g (1 - rho_f/rho_s)).
double settling_inertial_time(double terminal_speed);
// 5 tau, or earlier so that the disk stays 5 cm above the base.
double settling_end_time(double inertial_time, double terminal_speed);

// A 0.1 x 0.5 m box, 1 x 5 cells (0.1 m: the disk takes 3e-4 of its cell, n ~ 1).
Scene settling_scene(double viscosity);
// The disk at rest near the top of the box.
InitialParticles settling_release();

} // namespace mhdem::cases
