// Single-particle settling in a quiescent fluid (physics.md §6.8a, paper Fig. 7): the set-up and
// the drag ODE are in tools/cases/settling_case.hpp (shared with `mhdem-validate settling`).
// The viscosity is chosen for a terminal Reynolds number of 0.1, 10 and 500.

#include <gtest/gtest.h>

#include <cmath>

#include "cases/settling_case.hpp"
#include "sim/simulation.hpp"

namespace mhdem {
namespace {

class Settling : public ::testing::TestWithParam<double> {};

TEST_P(Settling, VelocityFollowsTheDragOde) {
  const double reynolds = GetParam();
  const double mu = cases::settling_viscosity(reynolds);
  const cases::SettlingOde ode{mu};
  const double v_terminal = ode.terminal_speed();
  const double tau = cases::settling_inertial_time(v_terminal);

  Simulation sim(cases::settling_scene(mu), cases::settling_release());
  const double dt = sim.time_step();
  const double t_end = cases::settling_end_time(tau, v_terminal);
  int checked = 0;
  for (const double fraction : {0.25, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    const double t = fraction * tau;
    if (t > t_end) break;
    while (sim.time < t - 0.5 * dt) sim.step();
    const double v = sim.particles.vy[0], expected = ode.velocity(sim.time);
    // Issue acceptance: 2 %. Sources of the small remainder: n^-1.65 and Re n at n = 1 - 3e-4
    // (0.05 %), the first-order explicit drag over one step, and the fluid set moving.
    EXPECT_NEAR(v, expected, 0.02 * std::abs(expected)) << "t = " << sim.time << " s";
    ++checked;
  }
  EXPECT_GE(checked, 5);
  // Terminal velocity (the last check is at 5 tau, within 1e-3 of terminal in the ODE).
  std::printf("Re %.3g: mu %.4g Pa s, v_terminal %.5g m/s, DEM %.5g m/s at %.3g s\n", reynolds, mu,
              v_terminal, sim.particles.vy[0], sim.time);
  EXPECT_NEAR(-sim.particles.vy[0], v_terminal, 0.02 * v_terminal); // 5 tau: terminal to 1e-3
}

INSTANTIATE_TEST_SUITE_P(Reynolds, Settling, ::testing::Values(0.1, 10.0, 500.0));

} // namespace
} // namespace mhdem
