// Only the effects a scene declares run: the passes of scene::build_pipeline for every
// combination of effects, the state a Simulation allocates, and outputs that need an absent effect.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/scene_yaml.hpp"
#include "mhdem/errors.hpp"
#include "scene/step_pipeline.hpp"
#include "sim/simulation.hpp"
#include "support/test_scene.hpp"

namespace mhdem::scene {
namespace {

using Passes = std::vector<std::string>;

// The passes the effects imply, written out independently of build_pipeline.
Passes expected_passes(const Effects& e, bool energy) {
  Passes p{"integrate_first_half", "neighbour_update", "contact_forces"};
  if (e.rolling_resistance) p.push_back("rolling_resistance");
  if (e.viscous_damping) p.push_back("viscous_damping");
  if (e.bonds) p.push_back("bond_forces");
  p.push_back("gather_forces");
  p.push_back("wall_forces");
  if (e.bonds) p.push_back("bond_breakage");
  if (e.gravity) p.push_back("gravity");
  if (e.pore_fluid) p.push_back("pore_fluid");
  p.push_back("integrate_second_half");
  if (energy) p.push_back("energy_accounting");
  return p;
}

Effects effects_of(unsigned mask) {
  Effects e;
  e.rolling_resistance = mask & 1u;
  e.viscous_damping = mask & 2u;
  e.bonds = mask & 4u;
  e.pore_fluid = mask & 8u;
  e.gravity = mask & 16u;
  return e;
}

TEST(BuildPipeline, ContainsExactlyTheDeclaredPassesForEveryCombination) {
  for (unsigned mask = 0; mask < 32; ++mask)
    for (bool energy : {false, true}) {
      const Effects e = effects_of(mask);
      const StepPipeline p = build_pipeline(e, energy);
      EXPECT_EQ(p.passes, expected_passes(e, energy)) << "effects mask " << mask;
      EXPECT_EQ(p.energy, energy);
      EXPECT_NE(p.pair_kernel, nullptr);
      EXPECT_NE(p.gather_kernel, nullptr);
      EXPECT_NE(p.wall_kernel, nullptr);
      EXPECT_EQ(p.bond_kernel != nullptr, e.bonds) << "effects mask " << mask;
    }
}

TEST(BuildPipeline, EachForceCombinationHasItsOwnKernel) {
  // rolling x damping x bonds x energy select distinct pair kernels (no runtime flag inside).
  std::vector<PairKernel> seen;
  for (unsigned mask = 0; mask < 8; ++mask)
    for (bool energy : {false, true}) {
      const PairKernel k = build_pipeline(effects_of(mask), energy).pair_kernel;
      for (PairKernel other : seen) EXPECT_NE(k, other) << "effects mask " << mask;
      seen.push_back(k);
    }
  // Gravity and the pore fluid are passes of their own: the force kernels do not change.
  EXPECT_EQ(build_pipeline(effects_of(0)).pair_kernel,
            build_pipeline(effects_of(8 | 16)).pair_kernel);
}

Scene small_scene(bool bonds, bool fluid) {
  Scene s = test::basic_scene(0.05);
  s.effects.bonds = bonds;
  s.effects.pore_fluid = fluid;
  if (fluid) s.fluid.mode = FluidMode::lumped;
  return s;
}

InitialParticles row_of_disks() {
  InitialParticles p;
  for (int k = 0; k < 6; ++k) {
    p.x.push_back(-0.03 + 0.0101 * k);
    p.y.push_back(0.0);
    p.r.push_back(0.005);
  }
  return p;
}

template <class V> void expect_unallocated(const V& v, const char* name) {
  EXPECT_EQ(v.size(), 0u) << name;
  EXPECT_EQ(v.capacity(), 0u) << name;
}

TEST(DeclaredEffects, NoBondStateWithoutTheBondsEffect) {
  Simulation sim(small_scene(false, false), row_of_disks());
  sim.advance(20);
  const contact::BondStore& b = sim.bonds;
  EXPECT_EQ(b.size(), 0u);
  expect_unallocated(b.i, "i");
  expect_unallocated(b.j, "j");
  for (const auto* v :
       {&b.kn, &b.ks, &b.kr, &b.width, &b.inv_width, &b.mean_thickness, &b.min_thickness, &b.area,
        &b.shear_factor, &b.rolling_factor, &b.normal_displacement, &b.shear_force, &b.moment,
        &b.normal_force, &b.normal_strain_rate, &b.shear_strain_rate, &b.fn_damp, &b.fs_damp,
        &b.m_damp})
    expect_unallocated(*v, "bond state");
  expect_unallocated(b.load, "load");
  expect_unallocated(b.broke, "broke");
  expect_unallocated(b.needs_exact_check, "needs_exact_check");
  expect_unallocated(b.breaks, "breaks");
  EXPECT_EQ(sim.pipeline().bond_kernel, nullptr);
}

TEST(DeclaredEffects, NoFluidWithoutThePoreFluidEffect) {
  Simulation dry(small_scene(false, false), row_of_disks());
  dry.advance(20);
  EXPECT_EQ(dry.pore_fluid(), nullptr);
  EXPECT_EQ(dry.wall_pore_pressure(), 0.0);
  Simulation wet(small_scene(false, true), row_of_disks());
  ASSERT_NE(wet.pore_fluid(), nullptr);
  EXPECT_EQ(wet.pore_fluid()->grid(), nullptr); // lumped: no grid either
}

std::string config_error(const std::string& yaml) {
  const std::filesystem::path path =
      std::filesystem::path(MHDEM_SCENE_TEST_DIR) / "absent_effect.yaml";
  std::ofstream(path) << yaml;
  try {
    io::load_scene(path.string());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DeclaredEffects, OutputsNeedingAnAbsentEffectAreConfigErrors) {
  const std::string head = "name: t\nparticles: {source: generate, count: 50}\n"
                           "walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.1}\n"
                           "stages:\n  - {name: r, kind: relax, end: {duration: 1.0e-4}}\n";
  for (const char* name : {"bond_rates", "saturation"}) {
    const std::string msg = config_error(head + "outputs: {record: [" + name + "]}\n");
    EXPECT_NE(msg.find("outputs.record.0"), std::string::npos) << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << msg;           // the output
    EXPECT_NE(msg.find("bonds effect"), std::string::npos) << msg; // and the effect
  }
  // No output depends on pore_fluid (docs/configs.md, outputs): the APR cells and the pore
  // pressure series are defined without fluid, so these are accepted.
  EXPECT_EQ(config_error(head + "outputs: {record: [apr, energy], apr: {cells: [4, 4]}}\n"),
            "no error");
}

} // namespace
} // namespace mhdem::scene
