// The outputs.record recorders through the stage runner: absent recorders run no code and add no
// data; bond strain rates and S_MH of known bonded states.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "measure/recorders.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

using test::MemorySink;

constexpr double kR = 3.5e-3; // disk radius [m]

// A hexagonal lattice of equal disks overlapping by 1e-6 of the spacing, in a box that touches it.
InitialParticles hex_lattice(int cols, int rows, Box& box) {
  InitialParticles p;
  const double s = 2.0 * kR * (1.0 - 1e-6);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      p.x.push_back(kR + col * s + (row % 2) * 0.5 * s);
      p.y.push_back(kR + row * s * std::sqrt(3.0) / 2.0);
      p.r.push_back(kR);
    }
  box = {0.0, *std::max_element(p.x.begin(), p.x.end()) + kR, 0.0,
         *std::max_element(p.y.begin(), p.y.end()) + kR};
  return p;
}

Stage hold_stage(double duration) {
  Stage h;
  h.name = "hold";
  h.kind = StageKind::hold;
  h.end.duration = duration;
  return h;
}

Scene lattice_scene(Box box) {
  Scene s = test::basic_scene();
  s.box = box;
  s.effects.viscous_damping = true;
  s.outputs.series_every = 10;
  s.stages = {hold_stage(2e-4)};
  return s;
}

MemorySink run_on(Simulation& sim, const Scene& s, RunStats* stats = nullptr) {
  MemorySink sink;
  sink.begin("", {}, series_channels(s));
  Progress quiet(false);
  const RunStats r = run_stages(s, sim, sink, quiet);
  if (stats) *stats = r;
  return sink;
}

bool has_channel(const MemorySink& sink, const std::string& name) {
  return std::any_of(sink.channels.begin(), sink.channels.end(),
                     [&](const SeriesChannel& c) { return c.name == name; });
}

TEST(Recorders, AbsentRecordersRunNoCodeAndAddNoData) {
  Box box;
  const InitialParticles p = hex_lattice(8, 8, box);
  const Scene s = lattice_scene(box);
  Simulation sim(s, p);
  RunStats stats;
  const MemorySink sink = run_on(sim, s, &stats);
  EXPECT_EQ(stats.recorder_invocations, 0); // no recorder call at all, not just no output
  for (const char* name : {"saturation_mh", "bonds", "bond_normal_strain_rate", "fabric_anisotropy",
                           "energy_dashpot_normal", "boundary_work"})
    EXPECT_FALSE(has_channel(sink, name)) << name;
  EXPECT_TRUE(has_channel(sink, "pore_pressure")); // the pore-pressure channels stay
  ASSERT_FALSE(sink.snapshots.empty());
  for (const Snapshot& snap : sink.snapshots) {
    EXPECT_FALSE(snap.force_chains || snap.fabric || snap.apr) << snap.label;
  }
  const auto& passes = sim.pipeline().passes;
  EXPECT_EQ(std::find(passes.begin(), passes.end(), "energy_accounting"), passes.end());
  EXPECT_EQ(sim.energy.dashpot_normal, 0.0); // the plain kernels leave the ledger untouched
}

TEST(Recorders, RequestedRecordersFillSeriesAndSnapshots) {
  Box box;
  const InitialParticles p = hex_lattice(8, 8, box);
  Scene s = lattice_scene(box);
  s.outputs.record.force_chains = s.outputs.record.fabric = s.outputs.record.apr = true;
  s.outputs.record.energy = true;
  s.outputs.apr_cells = {3, 4};
  Simulation sim(s, p);
  RunStats stats;
  const MemorySink sink = run_on(sim, s, &stats);
  EXPECT_GT(stats.recorder_invocations, 0);
  for (const char* name : {"fabric_anisotropy", "fabric_direction_force", "energy_slip",
                           "boundary_work", "fluid_work"})
    EXPECT_TRUE(has_channel(sink, name)) << name;
  const Snapshot& last = sink.snapshots.back();
  ASSERT_TRUE(last.force_chains && last.fabric && last.apr);
  std::size_t disk_contacts = 0, carrying = 0;
  for (std::size_t k = 0; k < last.contacts.i.size(); ++k) {
    disk_contacts += last.contacts.j[k] >= 0;
    carrying += last.contacts.fn[k] != 0.0;
  }
  double counted = 0.0;
  for (double c : last.fabric->all.counts) counted += c;
  EXPECT_EQ(counted, static_cast<double>(disk_contacts)); // the rose counts every contact once
  EXPECT_EQ(last.force_chains->i.size(), carrying);
  EXPECT_EQ(last.apr->rate.size(), 12u);
  // The lattice: hexagonal directions, isotropic to within its boundary share (8 rows).
  EXPECT_LT(last.fabric->all.anisotropy, 2.0 / 8.0);
}

TEST(Recorders, BondStrainRateOfAPairSeparatedAtAPrescribedSpeed) {
  Scene s = test::basic_scene(0.1);
  s.effects.bonds = true;
  InitialParticles p = test::two_disks(kR, kR, 0.0);
  const double speed = 0.02; // [m/s], the disks separate along x
  p.vx = {-0.5 * speed, 0.5 * speed};
  p.vy = {0.0, 0.0};
  p.omega = {0.0, 0.0};
  Simulation sim(s, p);
  contact::BondConstants k;
  k.kn = k.ks = 1.0; // soft: the separation speed stays what was prescribed
  k.kr = 1e-6;
  k.width = 1e-3;
  k.mean_thickness = 4e-4; // t [m]
  k.area = 4e-7;
  k.shear_factor = k.rolling_factor = 1e9; // strong: no break
  sim.add_bond(0, 1, k);
  sim.finish_adding_bonds();
  sim.step(); // the bond pass sees the half-step velocities: the prescribed ones (no force yet)
  Outputs out;
  out.record.bond_rates = true;
  measure::RecorderSet rec(out);
  std::vector<double> row;
  rec.append_series(sim, 0.0, row);
  ASSERT_EQ(row.size(), 2u);
  // speed / t = 0.02 / 4e-4 = 50 1/s; the soft bond changes the speed by F dt / m ~ 1e-12.
  EXPECT_NEAR(row[0], speed / k.mean_thickness, 1e-9);
  EXPECT_NEAR(row[1], 0.0, 1e-9); // no shear motion
}

TEST(Recorders, SaturationFromIntactBondsMatchesTheTargetThenFallsAsBondsBreak) {
  Box box;
  const InitialParticles p = hex_lattice(10, 10, box);
  Scene s = lattice_scene(box);
  s.effects.bonds = true;
  s.outputs.record.saturation = true;
  s.outputs.snapshot_at_start = false;
  Stage a;
  a.name = "activate";
  a.kind = StageKind::activate_bonds;
  a.bonding.saturation = 0.1;
  a.bonding.max_gap = 1e-6;
  s.stages = {a};
  Simulation sim(s, p);
  const MemorySink act = run_on(sim, s);
  ASSERT_EQ(act.summary.at("bond_width_ratio_clamped"), 0.0);
  ASSERT_GT(act.summary.at("bond_count"), 200.0);
  // Eq. 28 recomputed from the intact bonds right after activation (the series row of the
  // activation stage) equals the target: the width ratio round-trips to ~1e-12 (mh_saturation.hpp).
  const std::vector<double> sat = act.series("saturation_mh");
  EXPECT_NEAR(sat.back(), 0.1, 1e-9);

  // Blow the lattice apart: bonds break in tension, S_MH of the intact ones falls.
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  for (std::size_t i = 0; i < sim.particles.size(); ++i) {
    sim.particles.vx[i] = 200.0 * (sim.particles.x[i] - cx);
    sim.particles.vy[i] = 200.0 * (sim.particles.y[i] - cy);
  }
  s.stages = {hold_stage(2e-4)};
  const MemorySink blown = run_on(sim, s);
  const std::vector<double> after = blown.series("saturation_mh");
  const std::vector<double> broken = blown.series("bonds_broken_tension");
  ASSERT_GT(broken.back(), 0.0);
  EXPECT_LT(after.back(), 0.1);
  for (std::size_t k = 1; k < after.size(); ++k) EXPECT_LE(after[k], after[k - 1] + 1e-3 * 0.1);
}

} // namespace
} // namespace mhdem
