// Undrained isotropic loading of a bonded elastic sample in lumped mode (physics.md §6.7): the
// pore pressure takes the share B = 1/(1 + n K_skeleton/K_f) of a total stress increment
// (Skempton's B for incompressible grains, in 2D), with K_skeleton measured drained on the same
// sample; and the fluid mass stays constant through the undrained stage.

#include <gtest/gtest.h>

#include <cmath>

#include "core/particle_generator.hpp"
#include "material/seawater_eos.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

using test::MemorySink;

Scene fluid_scene() {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.25, 0.0, 0.25}; // 600 disks of 6-9 mm fill 43 % of it
  s.effects.rolling_resistance = true;
  s.effects.viscous_damping = true;
  s.effects.bonds = true;
  s.effects.pore_fluid = true;
  s.fluid.mode = FluidMode::lumped;
  s.particles.count = 600;
  s.outputs.series_every = 20;
  s.outputs.snapshot_at_stage_end = false;
  s.outputs.snapshot_at_start = false;
  return s;
}

Stage stage(const std::string& name, StageKind kind, double stress) {
  Stage c;
  c.name = name;
  c.kind = kind;
  c.stress = stress;
  c.local_damping = 0.7;
  c.end.unbalanced_force_ratio = 1e-5; // tight equilibrium: B is read from end states
  c.stress_tolerance = 0.001;
  c.max_steps = 4000000;
  return c;
}

MemorySink run_on(Simulation& sim, const Scene& base, std::vector<Stage> stages) {
  Scene s = base;
  s.stages = std::move(stages);
  MemorySink sink;
  sink.begin("", {}, series_channels(s));
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
  return sink;
}

struct EndState {
  double total = 0.0, pore = 0.0, area = 0.0;
};
EndState end_state(const Simulation& sim) {
  double total = 0.0;
  for (int w = 0; w < kWallCount; ++w) total += 0.25 * sim.wall_stress(w);
  return {total, sim.wall_pore_pressure(), sim.walls.area()};
}

TEST(UndrainedLumped, SkemptonBMatchesSkeletonAndFluidStiffness) {
  Scene scene = fluid_scene();
  scene.particles.d_min = 6e-3;
  scene.particles.d_max = 9e-3;
  Simulation sim(scene, generate_particles(scene.particles, scene.box, 11));
  Stage pack = stage("pack", StageKind::consolidate, 1.0e6);
  pack.friction = 0.1; // dense packing
  Stage bond;
  bond.name = "activate";
  bond.kind = StageKind::activate_bonds;
  run_on(sim, scene, {pack, bond, stage("settle", StageKind::consolidate, 1.0e6)});
  ASSERT_GT(sim.bonds.size(), 500u);
  const EndState start = end_state(sim);
  EXPECT_NEAR(start.pore, 10.0e6, 1.0); // drained: p = p0

  // Drained: the skeleton bulk modulus K = d sigma' / d eps_v (2D: eps_v = -dA/A).
  Simulation drained = sim;
  run_on(drained, scene, {stage("drained", StageKind::consolidate, 1.2e6)});
  const EndState d = end_state(drained);
  const double k_skeleton =
      ((d.total - d.pore) - (start.total - start.pore)) / ((start.area - d.area) / start.area);

  // Undrained: the same total increment.
  Simulation undrained = sim;
  Stage u = stage("undrained", StageKind::consolidate, 1.2e6);
  u.drainage = Stage::Drainage::undrained;
  const MemorySink sink = run_on(undrained, scene, {u});
  const EndState e = end_state(undrained);
  const double b_measured = (e.pore - start.pore) / (e.total - start.total);
  const double porosity = sim.porosity();
  const material::SeawaterEos eos(scene.fluid.eos);
  const double k_f = eos.bulk_modulus(0.5 * (start.pore + e.pore));
  const double b_expected = 1.0 / (1.0 + porosity * k_skeleton / k_f);
  std::printf("K_skeleton %.4g Pa, n %.4f, K_f %.4g Pa, B measured %.5f, expected %.5f\n",
              k_skeleton, porosity, k_f, b_measured, b_expected);
  EXPECT_NEAR(b_measured, b_expected, 0.03 * b_expected); // issue acceptance: 3 %

  // Fluid mass through the undrained stage (rows flagged undrained): constant to 1e-10.
  const auto mass = sink.series("fluid_mass"), flag = sink.series("undrained");
  double m0 = NAN;
  int rows = 0;
  for (std::size_t k = 0; k < mass.size(); ++k) {
    if (flag[k] != 1.0) continue;
    if (std::isnan(m0)) m0 = mass[k];
    EXPECT_NEAR(mass[k], m0, 1e-10 * m0) << "row " << k; // issue acceptance
    ++rows;
  }
  EXPECT_GT(rows, 10);
}

} // namespace
} // namespace mhdem
