#include "cases/settling_case.hpp"

#include <algorithm>
#include <cmath>

#include "fluid/drag_law.hpp"

namespace mhdem::cases {

double SettlingOde::acceleration(double v) const {
  const double re = kSettlingFluidDensity * kSettlingDiameter * std::abs(v) / viscosity;
  // the C_D Re mu v / (rho_s d^2) form stays finite at v = 0
  const double drag = 0.75 * fluid::drag_coefficient_times_reynolds(re) * viscosity * v /
                      (kSettlingSolidDensity * kSettlingDiameter * kSettlingDiameter);
  return -kSettlingGravity * (1.0 - kSettlingFluidDensity / kSettlingSolidDensity) - drag;
}

double SettlingOde::advance(double v, double duration, int substeps) const {
  const double h = duration / substeps;
  for (int k = 0; k < substeps; ++k) {
    const double a1 = acceleration(v), a2 = acceleration(v + 0.5 * h * a1),
                 a3 = acceleration(v + 0.5 * h * a2), a4 = acceleration(v + h * a3);
    v += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  return v;
}

double settling_viscosity(double terminal_reynolds) {
  const double k = 4.0 / 3.0 * (kSettlingSolidDensity / kSettlingFluidDensity - 1.0) *
                   kSettlingGravity * kSettlingDiameter;
  const double v = std::sqrt(k / fluid::drag_coefficient(terminal_reynolds));
  return kSettlingFluidDensity * kSettlingDiameter * v / terminal_reynolds;
}

double settling_inertial_time(double terminal_speed) {
  return terminal_speed /
         (kSettlingGravity * (1.0 - kSettlingFluidDensity / kSettlingSolidDensity));
}

double settling_end_time(double inertial_time, double terminal_speed) {
  return std::min(5.0 * inertial_time, 0.9 * 0.35 / terminal_speed);
}

Scene settling_scene(double viscosity) {
  Scene s;
  s.name = "settling";
  s.box = {0.0, 0.1, 0.0, 0.5};
  Stage st;
  st.name = "run";
  st.kind = StageKind::relax;
  st.end.duration = 1.0;
  s.stages.push_back(st);
  s.effects.gravity = true;
  s.effects.pore_fluid = true;
  s.gravity = {0.0, -kSettlingGravity};
  s.fluid.mode = FluidMode::grid;
  s.fluid.grid.nx = 1;
  s.fluid.grid.ny = 5;
  s.fluid.grid.viscosity = viscosity;
  s.fluid.coupling_interval = 1;
  return s;
}

InitialParticles settling_release() {
  InitialParticles p;
  p.x = {0.05};
  p.y = {0.45};
  p.r = {0.5 * kSettlingDiameter};
  return p;
}

} // namespace mhdem::cases
