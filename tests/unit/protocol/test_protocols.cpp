// Lab protocols on a 1500-disk UCM specimen of the paper's sand: generation, isotropic
// consolidation, monotonic and cyclic biaxial shear with a servo-controlled lateral stress.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/particle_generator.hpp"
#include "measure/contact_stress.hpp"
#include "mhdem/errors.hpp"
#include "protocol/ucm_generator.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/protocol_scene.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

using test::MemorySink;
using test::ucm_stage;

Stage consolidate_stage(double stress) {
  Stage c;
  c.name = "consolidate";
  c.kind = StageKind::consolidate;
  c.stress = stress;
  c.local_damping = 0.7;
  c.max_steps = 2000000;
  return c;
}

Scene specimen_scene(int count) {
  Scene s = test::basic_scene();
  s.effects.rolling_resistance = true;
  s.effects.viscous_damping = true;
  s.particles.count = count;
  s.outputs.series_every = 50;
  s.box = test::ucm_box(count);
  return s;
}

struct Specimen {
  Scene scene;
  std::unique_ptr<Simulation> sim;
  MemorySink sink;
};

// Runs the scene's stages on a fresh simulation.
std::unique_ptr<Specimen> run(Scene scene) {
  auto sp = std::make_unique<Specimen>();
  sp->scene = scene;
  sp->sim = std::make_unique<Simulation>(scene, generate_particles(scene.particles, scene.box, 3));
  sp->sink.begin("", {}, series_channels(scene));
  Progress quiet(false);
  run_stages(sp->scene, *sp->sim, sp->sink, quiet);
  return sp;
}

TEST(Ucm, HitsTargetVoidRatioAndHomogeneousLayers) {
  Scene s = specimen_scene(1500);
  s.stages = {ucm_stage()};
  const auto sp = run(s);
  const double e = sp->sink.summary.at("ucm_void_ratio");
  EXPECT_NEAR(e, 0.25, 0.005); // issue acceptance
  double mean = 0.0;
  for (int k = 1; k <= 5; ++k)
    mean += sp->sink.summary.at("ucm_layer_" + std::to_string(k) + "_void_ratio") / 5;
  for (int k = 1; k <= 5; ++k) {
    const double ek = sp->sink.summary.at("ucm_layer_" + std::to_string(k) + "_void_ratio");
    EXPECT_NEAR(ek, mean, 0.02 * mean) << "layer " << k; // issue acceptance: +-2 % of the mean
  }
}

// The generation reports its progress (the paper specimen's takes minutes): the share of the
// work done rises from near 0 to near 1 and never falls, with the steps.
TEST(Ucm, ReportsProgressThatRisesWithTheSteps) {
  Scene s = specimen_scene(100); // 5 layers of 20 disks: enough to see the layers' weights
  const Stage st = ucm_stage();
  Simulation sim(s, generate_particles(s.particles, s.box, 3));
  std::vector<std::pair<std::int64_t, double>> calls;
  const protocol::UcmReport report = protocol::generate_ucm(
      s, st, sim, [&](std::int64_t steps, double f) { calls.emplace_back(steps, f); });
  ASSERT_GT(calls.size(), 5u);          // a call every kUcmProgressEvery steps of each layer
  EXPECT_LT(calls.front().second, 0.1); // the first layer is a fifteenth of the work (5 layers)
  EXPECT_GT(calls.back().second, 0.9);  // the last layer's compaction is a third of it
  for (std::size_t k = 1; k < calls.size(); ++k) {
    EXPECT_GT(calls[k].first, calls[k - 1].first) << k;
    EXPECT_GE(calls[k].second, calls[k - 1].second) << k;
    EXPECT_LE(calls[k].second, 1.0) << k;
  }
  EXPECT_LE(calls.back().first, report.steps);
}

// A dense specimen consolidated to 1 MPa, shared by the shear tests (each copies it).
class Consolidated : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    Scene s = specimen_scene(1500);
    s.stages = {ucm_stage(), consolidate_stage(1.0e6)};
    specimen_ = run(s).release();
  }
  static void TearDownTestSuite() { delete specimen_; }

  // Runs one more stage on a copy of the consolidated specimen.
  static std::pair<Simulation, MemorySink> shear(const Stage& st) {
    Simulation sim = *specimen_->sim;
    Scene s = specimen_->scene;
    s.stages = {st};
    s.outputs.snapshot_at_start = false;
    MemorySink sink;
    sink.begin("", {}, series_channels(s));
    Progress quiet(false);
    run_stages(s, sim, sink, quiet);
    return {std::move(sim), std::move(sink)};
  }

  static Specimen* specimen_;
};
Specimen* Consolidated::specimen_ = nullptr;

Stage monotonic_stage() {
  Stage m;
  m.name = "monotonic";
  m.kind = StageKind::monotonic;
  m.strain_rate = 1.0 / 6000.0; // 1 %/min
  // Inertial number ~5e-5: quasi-static. At 2000 the lateral servo lags the fast dilation at
  // the peak by up to 1.2 % of sigma_3; at 1000 by 0.5 %.
  m.time_scale = 1000.0;
  m.end.axial_strain = 0.06;
  m.max_steps = 20000000;
  return m;
}

TEST_F(Consolidated, ReachesTargetStressAndContactStressMatchesWalls) {
  const Simulation& sim = *specimen_->sim;
  for (int w = 0; w < kWallCount; ++w)
    EXPECT_NEAR(sim.wall_stress(w), 1.0e6, 0.005e6) << w; // issue acceptance: 0.5 %
  const measure::StressTensor cs = measure::contact_stress(sim);
  const double sxx = 0.5 * (sim.wall_stress(kLeft) + sim.wall_stress(kRight));
  const double syy = 0.5 * (sim.wall_stress(kBottom) + sim.wall_stress(kTop));
  EXPECT_NEAR(cs.xx, sxx, 0.03 * sxx); // issue acceptance: 3 % at equilibrium
  EXPECT_NEAR(cs.yy, syy, 0.03 * syy);
  EXPECT_LT(std::abs(cs.xy), 0.03 * sxx);
}

TEST_F(Consolidated, MonotonicShowsPeakSofteningDilationAndHoldsSigma3) {
  const auto [sim, sink] = shear(monotonic_stage());
  const auto q = sink.series("q"), ev = sink.series("volumetric_strain"),
             ea = sink.series("axial_strain"), sxx = sink.series("stress_xx");
  const auto peak = std::max_element(q.begin(), q.end());
  const std::size_t k_peak = static_cast<std::size_t>(peak - q.begin());
  EXPECT_GT(*peak, 0.5e6);           // a dense frictional sample carries q
  EXPECT_LT(q.back(), 0.95 * *peak); // softening after the peak
  EXPECT_LT(ea[k_peak], 0.05);       // the peak comes before the end
  // Dilation: the volume first contracts a little (ev > 0, compression +), then grows past its
  // starting value.
  const double ev_max = *std::max_element(ev.begin(), ev.end());
  EXPECT_GT(ev_max, 0.0);
  EXPECT_LT(ev.back(), -1e-3);
  // q_f is tracked every step, the series every 50 steps: q_f is the true peak, at most the change
  // of q over one recording interval (< 0.5 % here) above the sampled one.
  EXPECT_GE(sink.summary.at("q_f"), *peak);
  EXPECT_LE(sink.summary.at("q_f"), 1.005 * *peak);
  // The inertial number of every row is I = (strain rate x time_scale) d_mean sqrt(rho_s / p'),
  // with the scene's particle density (it was 0 while the simulation's density was never set,
  // and so the stage's inertial_warning and inertial_error never fired). 1e-12: the same
  // expression on the same values but for the order of the products.
  const auto inertial = sink.series("inertial_number"), p_eff = sink.series("p_eff");
  const double simulated_rate = 1.0 / 6000.0 * 1000.0, d = sim.mean_diameter();
  ASSERT_EQ(specimen_->scene.particle.density, 2650.0);
  for (std::size_t k = 0; k < q.size(); ++k)
    if (ea[k] > 0.0 && p_eff[k] > 0.0) { // the stage's first row is its state before shearing
      const double expected = simulated_rate * d * std::sqrt(2650.0 / p_eff[k]);
      EXPECT_NEAR(inertial[k], expected, 1e-12 * expected) << "row " << k;
    }
  EXPECT_GT(inertial[1], 1e-5); // quasi-static but not 0: ~6e-5 at p' = 1 MPa
  EXPECT_LT(inertial[1], 1e-4);
  // Lateral servo: sigma_3 within 1 % of 1 MPa once shearing has started (first 1 % strain of
  // the servo's own transient excluded: the check is on the controlled state).
  for (std::size_t k = 0; k < q.size(); ++k)
    if (ea[k] > 0.001) {
      EXPECT_NEAR(sxx[k], 1.0e6, 0.01e6) << "row " << k;
    }
}

// A loading stage too fast to be quasi-static stops at its start with the stage and the number
// named: at time_scale 1e6 the inertial number is ~0.06 (1000 times the monotonic test's), past
// the stage's default inertial_error of 0.01. A 100-disk specimen: the check needs only p' > 0.
TEST(InertialNumber, TooFastALoadingStageIsRefused) {
  Scene s = specimen_scene(100);
  Stage m = monotonic_stage();
  m.time_scale = 1.0e6;
  s.stages = {ucm_stage(), consolidate_stage(1.0e6), m};
  try {
    run(s);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stage 'monotonic': inertial number"), std::string::npos) << what;
    EXPECT_NE(what.find("lower time_scale or strain_rate"), std::string::npos) << what;
  }
}

TEST_F(Consolidated, CyclicReversesAtAmplitudeAndHoldsSigma3) {
  Stage c = monotonic_stage();
  c.name = "cyclic";
  c.kind = StageKind::cyclic;
  c.end.axial_strain = kUnset;
  c.end.cycles = 3;
  c.amplitude = CyclicAmplitude::value;
  c.q_cyc = 0.4e6;
  const auto [sim, sink] = shear(c);
  const auto q = sink.series("q"), sxx = sink.series("stress_xx"), ea = sink.series("axial_strain");
  const auto& qmax = sink.table("cycles", "q_max");
  const auto& qmin = sink.table("cycles", "q_min");
  ASSERT_EQ(qmax.size(), 3u);
  // Reversal within one recording interval of +-q_cyc: q overshoots by at most the change of q
  // over one interval (series_every steps), estimated from the largest row-to-row change.
  double dq = 0.0;
  for (std::size_t k = 1; k < q.size(); ++k) dq = std::max(dq, std::abs(q[k] - q[k - 1]));
  for (std::size_t k = 0; k < qmax.size(); ++k) {
    EXPECT_GE(qmax[k], 0.4e6);
    EXPECT_LE(qmax[k], 0.4e6 + dq);
    EXPECT_LE(qmin[k], -0.4e6);
    EXPECT_GE(qmin[k], -0.4e6 - dq);
  }
  for (std::size_t k = 0; k < q.size(); ++k)
    if (std::abs(ea[k]) > 0.0) {
      EXPECT_NEAR(sxx[k], 1.0e6, 0.01e6) << "row " << k;
    }
  const auto& ed = sink.table("cycles", "E_d");
  const auto& ld = sink.table("cycles", "lambda_d");
  for (std::size_t k = 0; k < ed.size(); ++k) {
    EXPECT_GT(ed[k], 0.0);
    EXPECT_GT(ld[k], 0.0);
    EXPECT_LT(ld[k], 0.5);
  }
}

TEST(LooseSpecimen, ContractsUnderMonotonicCompression) {
  Scene s = specimen_scene(1500);
  Stage g = ucm_stage();
  g.ucm.void_ratio = 0.32; // loose: friction 0.5 while packing keeps it open
  g.friction = 0.5;
  Stage m = monotonic_stage();
  m.end.axial_strain = 0.04;
  s.stages = {g, consolidate_stage(1.0e6), m};
  const auto sp = run(s);
  const auto ev = sp->sink.series("volumetric_strain");
  EXPECT_GT(ev.back(), 1e-3); // net contraction (compression +) at the end
}

} // namespace
} // namespace mhdem
