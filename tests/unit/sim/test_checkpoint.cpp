// Checkpoints (issue 10 "interruptions lose nothing"): a bonded, undrained cyclic run (lumped and
// gridded fluid) taken straight and resumed from checkpoints in every stage kind gives bitwise
// the same series, snapshots, tables and summary.

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "core/particle_generator.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

using test::MemorySink;

Scene bonded_cyclic_scene(FluidMode mode) {
  Scene s = test::basic_scene();
  s.name = "checkpoint";
  s.box = {0.0, 0.08, 0.0, 0.16};
  s.particles.count = 120;
  s.effects.viscous_damping = true;
  s.effects.rolling_resistance = true;
  s.effects.bonds = true;
  s.effects.pore_fluid = true;
  s.fluid.mode = mode;
  s.fluid.pressure = 1.0e6;
  if (mode == FluidMode::grid) {
    s.fluid.grid.nx = 2;
    s.fluid.grid.ny = 4;
  }
  s.outputs.series_every = 37;
  s.outputs.snapshot_every = 450;
  s.outputs.record.energy = true;
  s.outputs.record.bond_rates = true;
  s.outputs.record.saturation = true;
  s.outputs.record.fabric = true;
  s.stages.clear();
  const Stage c = test::compress_stage(0.22);
  Stage a;
  a.name = "activate";
  a.kind = StageKind::activate_bonds;
  a.bonding.saturation = 0.25;
  Stage h;
  h.name = "hold";
  h.kind = StageKind::hold;
  h.local_damping = 0.5;
  h.end.duration = 1.0e-3;
  h.max_steps = 400000;
  Stage y;
  y.name = "cyclic";
  y.kind = StageKind::cyclic;
  y.strain_rate = 5.0; // q sweeps the +-q_cyc loop several times
  y.time_scale = 1.0;
  y.inertial_error = 1e9;
  y.inertial_warning = 1e9;
  y.amplitude = CyclicAmplitude::stress_ratio;
  y.stress_ratio = 0.005; // small enough that the runs complete cycles (/cycles rows)
  y.end.duration = 7.0e-3;
  y.max_steps = 4000000;
  s.stages = {c, a, h, y};
  RequestedSnapshot t;
  t.value = 2.0e-3;
  s.outputs.snapshot_at_times = {t};
  return s;
}

struct Checkpoint {
  std::int64_t step;
  std::string state, journal;
};

struct RunResult {
  MemorySink sink;
  std::vector<Checkpoint> checkpoints;
  std::int64_t steps = 0;
};

struct Interrupted {};

// Runs `scene` from its start, or from `from` on a fresh simulation and sink; `interrupt`: stop
// (throw Interrupted) right after the first checkpoint.
RunResult run(const Scene& scene, std::int64_t every, const Checkpoint* from = nullptr,
              bool interrupt = false) {
  Simulation sim(scene, generate_particles(scene.particles, scene.box, 7));
  RunResult r;
  r.sink.begin("", {}, series_channels(scene));
  JournalSink journal(r.sink, every > 0 || from);
  CheckpointControl ctl;
  ctl.every = every;
  ctl.write = [&](const std::string& state) {
    r.checkpoints.push_back({sim.step_count, state, journal.journal()});
    if (interrupt) throw Interrupted{};
  };
  if (from) {
    journal.replay(from->journal);
    ctl.resume = &from->state;
  }
  Progress quiet(false);
  try {
    run_stages(scene, sim, journal, quiet, ctl);
  } catch (const Interrupted&) {
  }
  r.steps = sim.step_count;
  return r;
}

std::string bytes_of(Snapshot s) {
  Archive a = Archive::saver();
  snapshot_state(a, s);
  return a.take();
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_identical(const MemorySink& a, const MemorySink& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    ASSERT_EQ(a.rows[r].size(), b.rows[r].size());
    for (std::size_t c = 0; c < a.rows[r].size(); ++c)
      ASSERT_TRUE(same_bits(a.rows[r][c], b.rows[r][c]))
          << "row " << r << " " << a.channels[c].name << ": " << a.rows[r][c] << " vs "
          << b.rows[r][c];
  }
  ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
  for (std::size_t k = 0; k < a.snapshots.size(); ++k)
    ASSERT_TRUE(bytes_of(a.snapshots[k]) == bytes_of(b.snapshots[k]))
        << "snapshot " << k << " (" << a.snapshots[k].label << ")";
  ASSERT_EQ(a.summary.size(), b.summary.size());
  for (const auto& [key, value] : a.summary) {
    ASSERT_TRUE(b.summary.count(key)) << key;
    EXPECT_TRUE(same_bits(value, b.summary.at(key))) << key;
  }
  ASSERT_EQ(a.tables.size(), b.tables.size());
  for (const auto& [name, columns] : a.tables) {
    ASSERT_TRUE(b.tables.count(name)) << name;
    const auto& other = b.tables.at(name);
    ASSERT_EQ(columns.size(), other.size()) << name;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      EXPECT_EQ(columns[c].name, other[c].name);
      ASSERT_EQ(columns[c].values.size(), other[c].values.size()) << name << "." << columns[c].name;
      for (std::size_t k = 0; k < columns[c].values.size(); ++k)
        EXPECT_TRUE(same_bits(columns[c].values[k], other[c].values[k]))
            << name << "." << columns[c].name << "[" << k << "]";
    }
  }
}

constexpr std::int64_t kEvery = 1000;

void check_resume(FluidMode mode) {
  const Scene scene = bonded_cyclic_scene(mode);
  const RunResult plain = run(scene, 0);
  const RunResult straight = run(scene, kEvery);
  // Taking checkpoints changes nothing.
  expect_identical(plain.sink, straight.sink);
  ASSERT_GE(straight.checkpoints.size(), 4u);
  ASSERT_TRUE(straight.sink.tables.count("cycles"));
  std::printf("%zu steps, %zu checkpoints, %zu snapshots, %zu cycle rows, %zu bond breaks\n",
              static_cast<std::size_t>(straight.steps), straight.checkpoints.size(),
              straight.sink.snapshots.size(), straight.sink.table("cycles", "cycle").size(),
              straight.sink.tables.at("bond_breaks").front().values.size());
  // Both runs complete cycles, so the /cycles table and the state kept at cycle boundaries (the
  // energy split) are compared across a resume. (The specimen enters the cyclic stage at
  // q = -2.6 MPa, lumped, or -1.8 MPa, grid: the first +q_cyc reversal comes after ~1 % strain,
  // at 3e-3 s in the grid run but not before 3e-3 s in the lumped one.)
  EXPECT_GT(straight.sink.table("cycles", "cycle").size(), 10u);
  // Resume from a checkpoint in the middle (compression) and the last one (cyclic).
  const std::size_t n = straight.checkpoints.size();
  for (const std::size_t k : {n / 2, n - 1}) {
    SCOPED_TRACE("resumed at step " + std::to_string(straight.checkpoints[k].step));
    const RunResult resumed = run(scene, kEvery, &straight.checkpoints[k]);
    expect_identical(straight.sink, resumed.sink);
    EXPECT_EQ(resumed.steps, straight.steps);
    // The resumed run's later checkpoints are the straight run's, byte for byte.
    ASSERT_EQ(resumed.checkpoints.size(), n - k - 1);
    for (std::size_t q = 0; q < resumed.checkpoints.size(); ++q) {
      EXPECT_TRUE(resumed.checkpoints[q].state == straight.checkpoints[k + 1 + q].state);
      EXPECT_TRUE(resumed.checkpoints[q].journal == straight.checkpoints[k + 1 + q].journal);
    }
  }
}

TEST(Checkpoint, LumpedBondedCyclicResumesBitwise) {
  check_resume(FluidMode::lumped);
}

TEST(Checkpoint, GridBondedCyclicResumesBitwise) {
  check_resume(FluidMode::grid);
}

TEST(Checkpoint, StateOfAnotherSceneIsRefused) {
  const Scene scene = bonded_cyclic_scene(FluidMode::lumped);
  const RunResult straight = run(scene, kEvery, nullptr, true);
  ASSERT_FALSE(straight.checkpoints.empty());
  Scene dry = scene;
  dry.effects.pore_fluid = false;
  EXPECT_THROW(run(dry, 0, &straight.checkpoints.front()), std::runtime_error);
  Checkpoint cut = straight.checkpoints.front();
  cut.state.resize(cut.state.size() / 2);
  EXPECT_THROW(run(scene, 0, &cut), std::runtime_error);
}

} // namespace
} // namespace mhdem
