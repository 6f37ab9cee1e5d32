#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <map>

#include "core/particle_generator.hpp"
#include "core/thread_team.hpp"
#include "mhdem/errors.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/test_scene.hpp"
#include "support/thread_settings.hpp"

namespace mhdem {
namespace {

using test::MemorySink;

Scene compress_scene() {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.12, 0.0, 0.24};
  s.particles.count = 300;
  s.effects.viscous_damping = true;
  s.effects.rolling_resistance = true;
  s.stages.clear();
  const Stage c = test::compress_stage(0.2);
  Stage r;
  r.name = "relax";
  r.kind = StageKind::relax;
  r.local_damping = 0.7;
  r.end.unbalanced_force_ratio = 1e-2;
  r.max_steps = 400000;
  s.stages = {c, r};
  return s;
}

TEST(StageRunner, CompressesToTargetPorosityThenRelaxes) {
  const Scene s = compress_scene();
  Simulation sim(s, generate_particles(s.particles, s.box, 4));
  MemorySink sink;
  sink.begin("", {}, series_channels(s));
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
  EXPECT_LE(sim.porosity(), 0.2);
  EXPECT_GT(sim.porosity(), 0.15); // stopped within one check interval of the target
  EXPECT_LE(sim.unbalanced_force_ratio(), 1e-2);
  EXPECT_GT(sim.contact_count(), 300);  // a jammed packing: coordination above 2
  ASSERT_EQ(sink.snapshots.size(), 3u); // start, end of each stage
  EXPECT_EQ(sink.snapshots[1].stage, "compress");
  // Wall stress in the series matches the wall forces it was computed from.
  const std::size_t last = sink.rows.size() - 1;
  const double h = sink.column(last, "wall_top") - sink.column(last, "wall_bottom");
  EXPECT_DOUBLE_EQ(sink.column(last, "stress_xx"),
                   (sink.column(last, "force_left") + sink.column(last, "force_right")) / (2 * h));
}

TEST(StageRunner, StepBudgetExhaustedIsALoudError) {
  Scene s = compress_scene();
  s.stages.resize(1);
  s.stages[0].max_steps = 100;
  Simulation sim(s, generate_particles(s.particles, s.box, 4));
  MemorySink sink;
  Progress quiet(false);
  try {
    run_stages(s, sim, sink, quiet);
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("max_steps = 100"), std::string::npos);
  }
}

} // namespace
} // namespace mhdem

namespace mhdem {
namespace {

std::vector<double> state_after_compression(int threads) {
  omp_set_num_threads(threads);
  const Scene s = compress_scene();
  Simulation sim(s, generate_particles(s.particles, s.box, 4));
  EXPECT_EQ(thread_team(sim.particles.size()), threads); // the loops really run on `threads`
  sim.walls.velocity = s.stages[0].wall_velocity;
  sim.set_local_damping(0.7);
  sim.advance(5000); // several neighbour rebuilds and thousands of contacts
  std::vector<double> out = sim.particles.x;
  out.insert(out.end(), sim.particles.vy.begin(), sim.particles.vy.end());
  out.insert(out.end(), sim.particles.omega.begin(), sim.particles.omega.end());
  out.insert(out.end(), sim.walls.force.begin(), sim.walls.force.end());
  return out;
}

TEST(Determinism, BitwiseIdenticalForOneAndTwoThreads) {
  // The scene's disks are too few for two threads by default (thread_team): both are used here.
  const test::SavedThreadSettings saved;
  set_min_disks_per_thread(1);
  const std::vector<double> one = state_after_compression(1);
  const std::vector<double> two = state_after_compression(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << k; // bitwise
}

} // namespace
} // namespace mhdem
