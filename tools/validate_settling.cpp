// Single-particle settling (physics.md §6.8a), copied from tests/validation/test_settling.cpp:
// one 2 mm disk released from rest in a closed 0.1 x 0.5 m box of fluid (grid mode, 1 x 5 cells,
// gravity), against the RK4 solution of the drag ODE with the engine's own C_D(Re).
#include <algorithm>
#include <cmath>

#include "fluid/drag_law.hpp"
#include "sim/simulation.hpp"
#include "validate.hpp"

namespace mhdem::tools {
namespace {

constexpr double kDiameter = 2e-3, kSolid = 2650.0, kFluid = 1000.0, kG = 9.81;

struct Ode {
  double mu;
  double acceleration(double v) const {
    const double re = kFluid * kDiameter * std::abs(v) / mu;
    const double drag = 0.75 * fluid::drag_coefficient_times_reynolds(re) * mu * v /
                        (kSolid * kDiameter * kDiameter);
    return -kG * (1.0 - kFluid / kSolid) - drag;
  }
  double velocity(double t, int n = 20000) const {
    double v = 0.0;
    const double h = t / n;
    for (int k = 0; k < n; ++k) {
      const double a1 = acceleration(v), a2 = acceleration(v + 0.5 * h * a1),
                   a3 = acceleration(v + 0.5 * h * a2), a4 = acceleration(v + h * a3);
      v += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    return v;
  }
};

double viscosity_for(double reynolds) {
  const double k = 4.0 / 3.0 * (kSolid / kFluid - 1.0) * kG * kDiameter;
  const double v = std::sqrt(k / fluid::drag_coefficient(reynolds));
  return kFluid * kDiameter * v / reynolds;
}

Scene settling_scene(double mu) {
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
  s.gravity = {0.0, -kG};
  s.fluid.mode = FluidMode::grid;
  s.fluid.grid.nx = 1;
  s.fluid.grid.ny = 5;
  s.fluid.grid.viscosity = mu;
  s.fluid.coupling_interval = 1;
  return s;
}

} // namespace

void write_settling(std::FILE* out, const std::vector<double>& reynolds_list) {
  std::fprintf(out, "reynolds,viscosity_Pa_s,tau_s,time_s,velocity_dem_m_s,velocity_ode_m_s,"
                    "terminal_ode_m_s\n");
  for (const double reynolds : reynolds_list) {
    const double mu = viscosity_for(reynolds);
    const Ode ode{mu};
    const double v_terminal = -ode.velocity(2.0);
    const double tau = v_terminal / (kG * (1.0 - kFluid / kSolid));
    InitialParticles p;
    p.x = {0.05};
    p.y = {0.45};
    p.r = {0.5 * kDiameter};
    Simulation sim(settling_scene(mu), p);
    const double t_end = std::min(5.0 * tau, 0.9 * 0.35 / v_terminal);
    const int samples = 60;
    double v_ode = 0.0, t_ode = 0.0; // the ODE marched alongside, sample to sample
    for (int k = 1; k <= samples; ++k) {
      const double t = t_end * k / samples;
      while (sim.time < t - 0.5 * sim.time_step()) sim.step();
      // advance the ODE from t_ode to sim.time with RK4 (fine steps)
      const Ode& o = ode;
      const int n = 400;
      const double h = (sim.time - t_ode) / n;
      for (int s = 0; s < n; ++s) {
        const double a1 = o.acceleration(v_ode), a2 = o.acceleration(v_ode + 0.5 * h * a1),
                     a3 = o.acceleration(v_ode + 0.5 * h * a2), a4 = o.acceleration(v_ode + h * a3);
        v_ode += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
      }
      t_ode = sim.time;
      std::fprintf(out, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", reynolds, mu, tau, sim.time,
                   -sim.particles.vy[0], -v_ode, v_terminal);
    }
  }
}

} // namespace mhdem::tools
