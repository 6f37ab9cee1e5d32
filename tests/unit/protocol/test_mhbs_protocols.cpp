// The MH bond model on a 1500-disk UCM specimen (issue 4 integration acceptance): bonds
// activated at sigma' = 0.2 MPa and S_MH = 25 %, consolidated to sigma'_c = 1 MPa at the 10 MPa
// back pressure (drained), sheared monotonically drained: the bonded sample is stronger than the
// sand. Cycles at q_cyc = 5/6 q_f,sand: the bonded sample stays elastic. The cycles run undrained
// (the study's test): drained ("dry"), q = -q_cyc = -1.3 MPa at sigma'_3 = 1 MPa would need an
// axial effective stress of -0.3 MPa, a tension that walls cannot apply.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/particle_generator.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/protocol_scene.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

using test::MemorySink;
using test::ucm_stage;

constexpr double kCalibratedQRef = 15.0e6;    // [Pa], docs/calibration.md
constexpr double kCalibratedT0Floor = 5.0e-4; // [m], docs/calibration.md (E_d rising with S_MH)

Scene specimen_scene(int count) {
  Scene s = test::basic_scene();
  s.effects.rolling_resistance = true;
  s.effects.viscous_damping = true;
  s.effects.bonds = true;
  s.effects.pore_fluid = true;
  s.fluid.mode = FluidMode::lumped;
  // The study's calibration (docs/calibration.md): strength rising with rate at 283 K, rates below
  // the reference 1 %/min taken at 1 %/min, and q* = kCalibratedQRef at the reference state.
  s.mh.rate.sign_fix = true;
  s.mh.rate.min_rate = 1.0;
  s.mh.linear_strength.q_ref = kCalibratedQRef;
  s.particles.count = count;
  s.outputs.series_every = 50;
  s.outputs.snapshot_at_stage_end = false;
  s.box = test::ucm_box(count);
  return s;
}

Stage consolidate_stage(const std::string& name, double stress) {
  Stage c;
  c.name = name;
  c.kind = StageKind::consolidate;
  c.stress = stress;
  c.local_damping = 0.7;
  c.max_steps = 4000000;
  return c;
}

Stage activate_stage() {
  Stage a;
  a.name = "activate";
  a.kind = StageKind::activate_bonds;
  a.bonding.saturation = 0.25;
  a.bonding.min_thickness_floor = kCalibratedT0Floor;
  return a;
}

Stage monotonic_stage() {
  Stage m;
  m.name = "monotonic";
  m.kind = StageKind::monotonic;
  m.strain_rate = 1.0 / 6000.0; // 1 %/min
  m.time_scale = 1000.0;        // inertial number ~5e-5 (see test_protocols.cpp)
  m.end.axial_strain = 0.05;
  m.end.past_peak = true;
  m.max_steps = 40000000;
  return m;
}

MemorySink run_on(Simulation& sim, const Scene& base, std::vector<Stage> stages) {
  Scene s = base;
  s.stages = std::move(stages);
  s.outputs.snapshot_at_start = false;
  MemorySink sink;
  sink.begin("", {}, series_channels(s));
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
  return sink;
}

TEST(MhbsIntegration, BondedSampleIsStrongerAndStaysElasticAtFiveSixthsOfSandStrength) {
  const Scene scene = specimen_scene(1500);
  Simulation specimen(scene, generate_particles(scene.particles, scene.box, 3));
  run_on(specimen, scene, {ucm_stage(), consolidate_stage("isotropic_0.2", 0.2e6)});

  // Pure sand: consolidate to 1 MPa and shear to the peak.
  Simulation sand = specimen;
  run_on(sand, scene, {consolidate_stage("isotropic_1", 1.0e6)});
  const MemorySink sand_mono = run_on(sand, scene, {monotonic_stage()});
  const double q_f_sand = sand_mono.summary.at("q_f");

  // MHBS: bonds at 0.2 MPa, then the same consolidation.
  Simulation mhbs = specimen;
  const MemorySink bonding =
      run_on(mhbs, scene, {activate_stage(), consolidate_stage("isotropic_1", 1.0e6)});
  const double bonds = bonding.summary.at("bond_count");
  EXPECT_NEAR(bonding.summary.at("saturation_mh_achieved"), 0.25, 1e-9); // Eq. 28 round trip
  ASSERT_GT(bonds, 2000.0); // ~Z/2 per disk: every touching pair of 1500 dense disks
  const double broken_in_consolidation = bonds - static_cast<double>(mhbs.bonds.size());

  Simulation mhbs_mono = mhbs;
  const MemorySink mono = run_on(mhbs_mono, scene, {monotonic_stage()});
  const double q_f_mhbs = mono.summary.at("q_f");
  std::printf("q_f sand %.4g Pa, q_f MHBS %.4g Pa, bonds %.0f (broken in consolidation %.0f)\n",
              q_f_sand, q_f_mhbs, bonds, broken_in_consolidation);
  EXPECT_GT(q_f_mhbs, q_f_sand); // issue acceptance: the bonded peak exceeds the sand peak

  // Cycles at q_cyc = 5/6 q_f,sand: closed loops for 3 cycles, < 1 % of the bonds broken.
  Stage c = monotonic_stage();
  c.name = "cyclic";
  c.kind = StageKind::cyclic;
  c.end.axial_strain = kUnset;
  c.end.past_peak = false;
  c.end.cycles = 3;
  c.amplitude = CyclicAmplitude::value;
  c.q_cyc = 5.0 / 6.0 * q_f_sand;
  const std::size_t intact_before = mhbs.bonds.size();
  const MemorySink cyc = run_on(mhbs, scene, {c});
  const auto& eps_max = cyc.table("cycles", "eps_max");
  const auto& eps_min = cyc.table("cycles", "eps_min");
  ASSERT_EQ(eps_max.size(), 3u); // three complete cycles, no liquefaction stop
  EXPECT_TRUE(std::isnan(cyc.summary.at("liquefaction_cycle")));
  const double broken = static_cast<double>(intact_before - mhbs.bonds.size());
  std::printf("cyclic: broken %.0f of %zu bonds\n", broken, intact_before);
  EXPECT_LT(broken, 0.01 * static_cast<double>(intact_before)); // issue acceptance: < 1 %
  // Closed loops: the strain range of each cycle repeats, and the loop does not drift by more
  // than a tenth of its own width from one cycle to the next (ratcheting would shift it).
  for (std::size_t k = 1; k < eps_max.size(); ++k) {
    const double width = eps_max[k] - eps_min[k];
    EXPECT_NEAR(eps_max[k], eps_max[k - 1], 0.1 * width) << "cycle " << k + 1;
    EXPECT_NEAR(eps_min[k], eps_min[k - 1], 0.1 * width) << "cycle " << k + 1;
  }
}

} // namespace
} // namespace mhdem
