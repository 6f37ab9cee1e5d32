// Single-particle settling (physics.md §6.8a): the set-up of tools/cases/settling_case.hpp, the
// one tests/validation/test_settling.cpp asserts on; this tool writes the curves the figure shows.
#include "cases/settling_case.hpp"
#include "sim/simulation.hpp"
#include "validate.hpp"

namespace mhdem::tools {

void write_settling(std::FILE* out, const std::vector<double>& reynolds_list) {
  std::fprintf(out, "reynolds,viscosity_Pa_s,tau_s,time_s,velocity_dem_m_s,velocity_ode_m_s,"
                    "terminal_ode_m_s\n");
  for (const double reynolds : reynolds_list) {
    const double mu = cases::settling_viscosity(reynolds);
    const cases::SettlingOde ode{mu};
    const double v_terminal = ode.terminal_speed();
    const double tau = cases::settling_inertial_time(v_terminal);
    Simulation sim(cases::settling_scene(mu), cases::settling_release());
    const double t_end = cases::settling_end_time(tau, v_terminal);
    const int samples = 60;
    double v_ode = 0.0, t_ode = 0.0; // the ODE marched alongside, sample to sample
    for (int k = 1; k <= samples; ++k) {
      const double t = t_end * k / samples;
      while (sim.time < t - 0.5 * sim.time_step()) sim.step();
      v_ode = ode.advance(v_ode, sim.time - t_ode, 400);
      t_ode = sim.time;
      std::fprintf(out, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", reynolds, mu, tau, sim.time,
                   -sim.particles.vy[0], -v_ode, v_terminal);
    }
  }
}

} // namespace mhdem::tools
