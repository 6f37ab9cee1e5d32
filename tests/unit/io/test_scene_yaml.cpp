// io::load_scene / io::emit_resolved_yaml: values, defaults, overrides, errors, round trip.
//
// Doubles are compared exactly (EXPECT_EQ or bitwise): the loader parses decimal text with
// correctly rounded conversion, so the expected literal and the loaded value are the same double.

#include <gtest/gtest.h>

#include "support/scratch_files.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/scene_yaml.hpp"
#include "mhdem/errors.hpp"
#include "mhdem/scene.hpp"

namespace fs = std::filesystem;
using mhdem::ConfigError;
using mhdem::Scene;
using mhdem::io::load_scene;

namespace {

using mhdem::test::config_error;
using mhdem::test::write_file;
fs::path scratch_dir() {
  return mhdem::test::scratch_dir("mhdem_test_io_yaml_");
}

const std::string kTestDir = MHDEM_IO_TEST_DIR;
const std::string kGoodScene = kTestDir + "/good_scene.yaml";
const std::string kMinimalScene = kTestDir + "/data_yaml/minimal_scene.yaml";
const std::string kCsvScene = kTestDir + "/data_yaml/csv_scene.yaml";
const std::string kStagesScene = kTestDir + "/data_yaml/stages_scene.yaml";

// stages_scene.yaml copied into `dir`, next to the monotonic.h5 its q_f_from names.
std::string stages_scene_in(const fs::path& dir) {
  write_file(dir / "monotonic.h5", "only its existence is checked by the loader");
  std::ifstream in(kStagesScene, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return write_file(dir / "stages_scene.yaml", text.str());
}

// A scene of one generate stage with the given ucm block and particles (no walls).
std::string ucm_scene_in(const fs::path& dir, const std::string& particles,
                         const std::string& ucm) {
  return write_file(dir / "ucm.yaml", "name: ucm\nparticles: " + particles +
                                          "\nstages:\n  - {name: gen, kind: generate, ucm: " + ucm +
                                          "}\n");
}

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// Every field of two scenes, doubles compared bitwise (so NaN == NaN), source_file excepted.
void expect_same_scene(const Scene& a, const Scene& b) {
#define MHDEM_EXPECT_SAME_DOUBLE(field) EXPECT_EQ(bits(a.field), bits(b.field)) << #field
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  MHDEM_EXPECT_SAME_DOUBLE(thickness);
  MHDEM_EXPECT_SAME_DOUBLE(particle.density);
  MHDEM_EXPECT_SAME_DOUBLE(particle.kn);
  MHDEM_EXPECT_SAME_DOUBLE(particle.ks);
  MHDEM_EXPECT_SAME_DOUBLE(particle.kn_over_kun);
  MHDEM_EXPECT_SAME_DOUBLE(particle.friction);
  MHDEM_EXPECT_SAME_DOUBLE(particle.rolling_beta);
  MHDEM_EXPECT_SAME_DOUBLE(wall.kn);
  MHDEM_EXPECT_SAME_DOUBLE(wall.ks);
  MHDEM_EXPECT_SAME_DOUBLE(wall.friction);
  MHDEM_EXPECT_SAME_DOUBLE(damping.restitution);
  EXPECT_EQ(a.damping.calibration, b.damping.calibration);
  EXPECT_EQ(a.particles.kind, b.particles.kind);
  EXPECT_EQ(a.particles.count, b.particles.count);
  MHDEM_EXPECT_SAME_DOUBLE(particles.d_min);
  MHDEM_EXPECT_SAME_DOUBLE(particles.d_max);
  MHDEM_EXPECT_SAME_DOUBLE(particles.packing_fraction);
  EXPECT_EQ(a.particles.file, b.particles.file);
  EXPECT_EQ(a.particles.snapshot, b.particles.snapshot);
  MHDEM_EXPECT_SAME_DOUBLE(box.x_min);
  MHDEM_EXPECT_SAME_DOUBLE(box.x_max);
  MHDEM_EXPECT_SAME_DOUBLE(box.y_min);
  MHDEM_EXPECT_SAME_DOUBLE(box.y_max);
  EXPECT_EQ(a.effects.contacts, b.effects.contacts);
  EXPECT_EQ(a.effects.rolling_resistance, b.effects.rolling_resistance);
  EXPECT_EQ(a.effects.viscous_damping, b.effects.viscous_damping);
  EXPECT_EQ(a.effects.bonds, b.effects.bonds);
  EXPECT_EQ(a.effects.pore_fluid, b.effects.pore_fluid);
  EXPECT_EQ(a.effects.gravity, b.effects.gravity);
  MHDEM_EXPECT_SAME_DOUBLE(gravity[0]);
  MHDEM_EXPECT_SAME_DOUBLE(gravity[1]);
  MHDEM_EXPECT_SAME_DOUBLE(mh.temperature);
  MHDEM_EXPECT_SAME_DOUBLE(mh.density);
  MHDEM_EXPECT_SAME_DOUBLE(mh.atmospheric_pressure);
  MHDEM_EXPECT_SAME_DOUBLE(mh.water_density_4c);
  EXPECT_EQ(a.mh.modulus_temperature, b.mh.modulus_temperature);
  EXPECT_EQ(a.mh.strength_form, b.mh.strength_form);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.q_ref);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.sigma_ref);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.t_ref);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.rho_ref);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.k_sigma);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.k_t);
  MHDEM_EXPECT_SAME_DOUBLE(mh.linear_strength.k_rho);
  MHDEM_EXPECT_SAME_DOUBLE(mh.paper_strength.a1);
  MHDEM_EXPECT_SAME_DOUBLE(mh.paper_strength.a2);
  MHDEM_EXPECT_SAME_DOUBLE(mh.paper_strength.a3);
  MHDEM_EXPECT_SAME_DOUBLE(mh.paper_strength.a4);
  EXPECT_EQ(a.mh.paper_strength.temperature, b.mh.paper_strength.temperature);
  MHDEM_EXPECT_SAME_DOUBLE(mh.rate.a);
  MHDEM_EXPECT_SAME_DOUBLE(mh.rate.b);
  MHDEM_EXPECT_SAME_DOUBLE(mh.rate.t_star);
  EXPECT_EQ(a.mh.rate.sign_fix, b.mh.rate.sign_fix);
  MHDEM_EXPECT_SAME_DOUBLE(mh.rate.min_rate);
  MHDEM_EXPECT_SAME_DOUBLE(mh.rate.min_strength_fraction);
  EXPECT_EQ(a.mh.rate_measure, b.mh.rate_measure);
  EXPECT_EQ(a.mh.rolling_length, b.mh.rolling_length);
  MHDEM_EXPECT_SAME_DOUBLE(mh.friction);
  MHDEM_EXPECT_SAME_DOUBLE(mh.residual_coefficient);
  MHDEM_EXPECT_SAME_DOUBLE(mh.max_width_ratio);
  EXPECT_EQ(a.fluid.mode, b.fluid.mode);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.pressure);
  EXPECT_EQ(a.fluid.coupling_interval, b.fluid.coupling_interval);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.eos.salinity);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.eos.temperature_C);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.eos.reference_density);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.eos.reference_pressure);
  EXPECT_EQ(a.fluid.grid.nx, b.fluid.grid.nx);
  EXPECT_EQ(a.fluid.grid.ny, b.fluid.grid.ny);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.grid.viscosity);
  EXPECT_EQ(a.fluid.grid.drag_porosity, b.fluid.grid.drag_porosity);
  EXPECT_EQ(a.fluid.grid.sides, b.fluid.grid.sides);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.grid.drained_pressure);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.grid.gravity[0]);
  MHDEM_EXPECT_SAME_DOUBLE(fluid.grid.gravity[1]);
  EXPECT_EQ(a.time_step.automatic, b.time_step.automatic);
  MHDEM_EXPECT_SAME_DOUBLE(time_step.safety);
  MHDEM_EXPECT_SAME_DOUBLE(time_step.fixed);
  MHDEM_EXPECT_SAME_DOUBLE(neighbour.skin);
  MHDEM_EXPECT_SAME_DOUBLE(servo.alpha);
  MHDEM_EXPECT_SAME_DOUBLE(servo.integral_gain);
  MHDEM_EXPECT_SAME_DOUBLE(servo.max_velocity);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    SCOPED_TRACE("stage " + std::to_string(i));
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].local_damping);
    EXPECT_EQ(a.stages[i].name, b.stages[i].name);
    EXPECT_EQ(a.stages[i].kind, b.stages[i].kind);
    for (int w = 0; w < mhdem::kWallCount; ++w)
      MHDEM_EXPECT_SAME_DOUBLE(stages[i].wall_velocity[w]);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].friction);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].end.duration);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].end.porosity);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].end.unbalanced_force_ratio);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].end.min_duration);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].end.axial_strain);
    EXPECT_EQ(a.stages[i].end.past_peak, b.stages[i].end.past_peak);
    EXPECT_EQ(a.stages[i].end.cycles, b.stages[i].end.cycles);
    EXPECT_EQ(a.stages[i].end.liquefaction, b.stages[i].end.liquefaction);
    EXPECT_EQ(a.stages[i].max_steps, b.stages[i].max_steps);
    EXPECT_EQ(a.stages[i].ucm.layers, b.stages[i].ucm.layers);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.undercompaction);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.exponent);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.void_ratio);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.aspect_ratio);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.compaction_speed);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].ucm.layer_unbalanced_force_ratio);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].stress);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].stress_tolerance);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].strain_rate);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].time_scale);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].inertial_warning);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].inertial_error);
    EXPECT_EQ(a.stages[i].amplitude, b.stages[i].amplitude);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].q_cyc);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].q_cyc_fraction);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].q_f);
    EXPECT_EQ(a.stages[i].q_f_from, b.stages[i].q_f_from);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].stress_ratio);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].liquefaction_strain);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].liquefaction_p_ratio);
    EXPECT_EQ(a.stages[i].drainage, b.stages[i].drainage);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].bonding.saturation);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].bonding.threshold_saturation);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].bonding.min_thickness_floor);
    MHDEM_EXPECT_SAME_DOUBLE(stages[i].bonding.max_gap);
  }
  EXPECT_EQ(a.outputs.series_every, b.outputs.series_every);
  EXPECT_EQ(a.outputs.snapshot_every, b.outputs.snapshot_every);
  EXPECT_EQ(a.outputs.snapshot_at_stage_end, b.outputs.snapshot_at_stage_end);
  EXPECT_EQ(a.outputs.snapshot_at_start, b.outputs.snapshot_at_start);
#undef MHDEM_EXPECT_SAME_DOUBLE
}

// emit_resolved_yaml -> file -> load_scene gives the same Scene.
void expect_round_trip(const Scene& scene, const fs::path& dir) {
  const std::string text = mhdem::io::emit_resolved_yaml(scene);
  const std::string path = write_file(dir / "resolved.yaml", text);
  SCOPED_TRACE(text);
  const Scene again = load_scene(path).scene;
  EXPECT_EQ(again.source_file, path);
  expect_same_scene(scene, again);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Values

TEST(SceneYaml, GoodSceneHasEveryValue) {
  const auto loaded = load_scene(kGoodScene);
  const Scene& s = loaded.scene;
  EXPECT_EQ(s.source_file, kGoodScene);
  EXPECT_EQ(s.name, "good demo");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.thickness, 0.01);
  EXPECT_EQ(s.particle.density, 2500.0);
  EXPECT_EQ(s.particle.kn, 5.0e8);
  EXPECT_EQ(s.particle.ks, 3.5e8);
  EXPECT_EQ(s.particle.kn_over_kun, 0.9);
  EXPECT_EQ(s.particle.friction, 0.4);
  EXPECT_EQ(s.particle.rolling_beta, 0.3);
  EXPECT_EQ(s.wall.kn, 7.0e8);
  EXPECT_EQ(s.wall.ks, 2.0e8);
  EXPECT_EQ(s.wall.friction, 0.1);
  EXPECT_EQ(s.damping.restitution, 0.6);
  EXPECT_EQ(s.damping.calibration, mhdem::RestitutionCalibration::paper_eq25);
  EXPECT_EQ(s.particles.kind, mhdem::ParticleSourceKind::generate);
  EXPECT_EQ(s.particles.count, 500);
  EXPECT_EQ(s.particles.d_min, 5.0e-3);
  EXPECT_EQ(s.particles.d_max, 8.0e-3);
  EXPECT_EQ(s.particles.packing_fraction, 0.45);
  EXPECT_EQ(s.particles.file, "");
  EXPECT_EQ(s.box.x_min, -0.1);
  EXPECT_EQ(s.box.x_max, 0.1);
  EXPECT_EQ(s.box.y_min, 0.0);
  EXPECT_EQ(s.box.y_max, 0.4);
  EXPECT_TRUE(s.effects.contacts);
  EXPECT_TRUE(s.effects.rolling_resistance);
  EXPECT_TRUE(s.effects.viscous_damping);
  EXPECT_FALSE(s.time_step.automatic);
  EXPECT_EQ(s.time_step.safety, 0.3);
  EXPECT_EQ(s.time_step.fixed, 1.0e-6);
  EXPECT_EQ(s.neighbour.skin, 1.5e-3);

  ASSERT_EQ(s.stages.size(), 2u);
  const mhdem::Stage& c = s.stages[0];
  EXPECT_EQ(c.name, "compress");
  EXPECT_EQ(c.kind, mhdem::StageKind::move_walls);
  EXPECT_EQ(c.wall_velocity[mhdem::kLeft], 0.5);
  EXPECT_EQ(c.wall_velocity[mhdem::kRight], -0.5);
  EXPECT_EQ(c.wall_velocity[mhdem::kBottom], 0.25);
  EXPECT_EQ(c.wall_velocity[mhdem::kTop], -0.25);
  EXPECT_EQ(c.local_damping, 0.7);
  EXPECT_EQ(c.friction, 0.1);
  EXPECT_EQ(c.end.duration, 0.01);
  EXPECT_EQ(c.end.porosity, 0.2);
  EXPECT_TRUE(std::isnan(c.end.unbalanced_force_ratio));
  EXPECT_EQ(c.end.min_duration, 0.001);
  EXPECT_EQ(c.max_steps, 200000);
  const mhdem::Stage& r = s.stages[1];
  EXPECT_EQ(r.name, "settle");
  EXPECT_EQ(r.kind, mhdem::StageKind::relax);
  for (double v : r.wall_velocity) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(r.local_damping, 0.0);
  EXPECT_TRUE(std::isnan(r.friction));
  EXPECT_EQ(r.end.duration, 0.5);
  EXPECT_TRUE(std::isnan(r.end.porosity));
  EXPECT_EQ(r.end.unbalanced_force_ratio, 1.0e-3);
  EXPECT_EQ(r.end.min_duration, 0.0);
  EXPECT_EQ(r.max_steps, 300000);

  EXPECT_EQ(s.outputs.series_every, 50);
  EXPECT_EQ(s.outputs.snapshot_every, 1000);
  EXPECT_FALSE(s.outputs.snapshot_at_stage_end);
  EXPECT_FALSE(s.outputs.snapshot_at_start);
}

TEST(SceneYaml, RecordsTheLineOfEveryKey) {
  const auto loaded = load_scene(kGoodScene);
  // Lines of good_scene.yaml (1-based).
  EXPECT_EQ(loaded.lines.at("name"), 2);
  EXPECT_EQ(loaded.lines.at("materials"), 5);
  EXPECT_EQ(loaded.lines.at("materials.particle.kn"), 6);
  EXPECT_EQ(loaded.lines.at("particles.count"), 11);
  EXPECT_EQ(loaded.lines.at("effects.2"), 15);
  EXPECT_EQ(loaded.lines.at("stages.0"), 19);
  EXPECT_EQ(loaded.lines.at("stages.1.end.duration"), 31);
}

TEST(SceneYaml, FailUsesTheNearestAncestorLine) {
  const auto loaded = load_scene(kGoodScene);
  // stages.1.end.porosity is absent: its nearest recorded ancestor is stages.1.end (line 29).
  EXPECT_EQ(config_error([&] { loaded.fail("stages.1.end.porosity", "a thing", "nothing"); }),
            kGoodScene + ":29: stages.1.end.porosity: expected a thing, got nothing");
  EXPECT_EQ(config_error([&] { loaded.fail("particles.count", "fewer", "500"); }),
            kGoodScene + ":11: particles.count: expected fewer, got 500");
  // No ancestor at all: the document's first key.
  EXPECT_EQ(config_error([&] { loaded.fail("nothing.here", "x", "y"); }),
            kGoodScene + ":2: nothing.here: expected x, got y");
}

TEST(SceneYaml, DefaultsForAbsentKeys) {
  const Scene s = load_scene(kMinimalScene).scene;
  const Scene d; // the struct defaults
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.thickness, d.thickness);
  EXPECT_EQ(s.particle.density, d.particle.density);
  EXPECT_EQ(s.particle.kn, d.particle.kn);
  EXPECT_EQ(s.particle.ks, d.particle.ks);
  EXPECT_EQ(s.particle.kn_over_kun, d.particle.kn_over_kun);
  EXPECT_EQ(s.particle.friction, d.particle.friction);
  EXPECT_EQ(s.particle.rolling_beta, d.particle.rolling_beta);
  EXPECT_EQ(s.wall.kn, d.wall.kn);
  EXPECT_EQ(s.wall.ks, d.wall.ks);
  EXPECT_EQ(s.wall.friction, d.wall.friction);
  EXPECT_EQ(s.damping.restitution, 0.5);
  EXPECT_EQ(s.damping.calibration, mhdem::RestitutionCalibration::exact);
  EXPECT_EQ(s.particles.count, 100);
  EXPECT_EQ(s.particles.d_min, 6.0e-3);
  EXPECT_EQ(s.particles.d_max, 9.0e-3);
  EXPECT_EQ(s.particles.packing_fraction, 0.5);
  EXPECT_TRUE(s.effects.contacts);
  EXPECT_FALSE(s.effects.rolling_resistance);
  EXPECT_FALSE(s.effects.viscous_damping);
  EXPECT_TRUE(s.time_step.automatic);
  EXPECT_EQ(s.time_step.safety, 0.2);
  EXPECT_TRUE(std::isnan(s.time_step.fixed));
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.stages[0].kind, mhdem::StageKind::relax);
  EXPECT_EQ(s.stages[0].local_damping, 0.0);
  EXPECT_TRUE(std::isnan(s.stages[0].friction));
  EXPECT_TRUE(std::isnan(s.stages[0].end.duration));
  EXPECT_EQ(s.stages[0].end.unbalanced_force_ratio, 1.0e-3);
  EXPECT_EQ(s.stages[0].end.min_duration, 0.0);
  EXPECT_EQ(s.stages[0].max_steps, 1000000);
  EXPECT_EQ(s.servo.alpha, d.servo.alpha);
  EXPECT_EQ(s.servo.max_velocity, d.servo.max_velocity);
  EXPECT_EQ(s.outputs.series_every, 100);
  EXPECT_EQ(s.outputs.snapshot_every, 0);
  EXPECT_TRUE(s.outputs.snapshot_at_stage_end);
  EXPECT_TRUE(s.outputs.snapshot_at_start);
}

TEST(SceneYaml, SkinDefaultsToAFifthOfTheSmallestDiameterForGenerate) {
  // 0.2 * 6.0e-3, computed the same way as the loader (one multiplication, exact comparison).
  EXPECT_EQ(load_scene(kMinimalScene).scene.neighbour.skin, 0.2 * 6.0e-3);
  EXPECT_EQ(load_scene(kMinimalScene, {"particles.diameter={min: 1.0e-3, max: 2.0e-3}"})
                .scene.neighbour.skin,
            0.2 * 1.0e-3);
  // Given explicitly: kept.
  EXPECT_EQ(load_scene(kMinimalScene, {"neighbour.skin=2.5e-4"}).scene.neighbour.skin, 2.5e-4);
  // An empty neighbour block is the same as none.
  EXPECT_EQ(load_scene(kMinimalScene, {"neighbour={}"}).scene.neighbour.skin, 0.2 * 6.0e-3);
}

TEST(SceneYaml, SkinStaysUnsetForCsv) {
  const Scene s = load_scene(kCsvScene).scene;
  EXPECT_TRUE(std::isnan(s.neighbour.skin));
  EXPECT_EQ(load_scene(kCsvScene, {"neighbour.skin=1.0e-3"}).scene.neighbour.skin, 1.0e-3);
}

TEST(SceneYaml, CsvFileIsResolvedAgainstTheSceneFolder) {
  const Scene s = load_scene(kCsvScene).scene;
  EXPECT_EQ(s.particles.kind, mhdem::ParticleSourceKind::csv);
  const fs::path expected = fs::absolute(kTestDir + "/data_yaml/packing.csv").lexically_normal();
  EXPECT_EQ(s.particles.file, expected.string());
  EXPECT_TRUE(fs::path(s.particles.file).is_absolute());
}

TEST(SceneYaml, SnapshotSource) {
  const fs::path dir = scratch_dir();
  write_file(dir / "earlier.h5", "only its existence is checked by the loader");
  const std::string scene = write_file(dir / "scene.yaml", R"(name: from snapshot
particles: {source: snapshot, file: earlier.h5, snapshot: 3}
walls: {x_min: 0, x_max: 1, y_min: 0, y_max: 1}
stages: [{name: s, kind: relax, end: {duration: 1}}]
)");
  const Scene s = load_scene(scene).scene;
  EXPECT_EQ(s.particles.kind, mhdem::ParticleSourceKind::snapshot);
  EXPECT_EQ(s.particles.file, (dir / "earlier.h5").lexically_normal().string());
  EXPECT_EQ(s.particles.snapshot, 3);
  EXPECT_EQ(load_scene(scene, {"particles.snapshot=-1"}).scene.particles.snapshot, -1);
  // Without the key: the last snapshot.
  const std::string no_index = write_file(dir / "scene2.yaml", R"(name: from snapshot
particles: {source: snapshot, file: earlier.h5}
walls: {x_min: 0, x_max: 1, y_min: 0, y_max: 1}
stages: [{name: s, kind: relax, end: {duration: 1}}]
)");
  EXPECT_EQ(load_scene(no_index).scene.particles.snapshot, -1);
  fs::remove_all(dir);
}

TEST(SceneYaml, FitLimitIsInclusive) {
  // Box 0.1 x 0.2, d in [6, 9] mm, packing fraction 0.5: 0.01 m^2 / (pi * 57e-6 / 4) = 223.4.
  EXPECT_EQ(load_scene(kMinimalScene, {"particles.count=223"}).scene.particles.count, 223);
  EXPECT_EQ(config_error([] { load_scene(kMinimalScene, {"particles.count=224"}); }),
            "--set:0: particles.count: expected at most 223 disks to fit the walls at "
            "packing_fraction 0.5, got 224");
}

// ---------------------------------------------------------------------------------------------
// Stage kinds: generate, consolidate, monotonic, cyclic, hold

TEST(SceneYaml, StagesSceneHasEveryValue) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(stages_scene_in(dir)).scene;
  const mhdem::Stage d; // the struct defaults
  EXPECT_EQ(s.name, "stages demo");
  EXPECT_EQ(s.servo.alpha, 0.4);
  EXPECT_EQ(s.servo.max_velocity, 0.02);
  ASSERT_EQ(s.stages.size(), 9u);

  const mhdem::Stage& gen = s.stages[0];
  EXPECT_EQ(gen.name, "gen");
  EXPECT_EQ(gen.kind, mhdem::StageKind::generate);
  EXPECT_EQ(gen.ucm.layers, 8);
  EXPECT_EQ(gen.ucm.undercompaction, 0.2);
  EXPECT_EQ(gen.ucm.exponent, 1.5);
  EXPECT_EQ(gen.ucm.void_ratio, 0.3);
  EXPECT_EQ(gen.ucm.aspect_ratio, 1.5);
  EXPECT_EQ(gen.friction, 0.1);
  EXPECT_EQ(gen.local_damping, 0.7);
  EXPECT_EQ(gen.max_steps, 5000000);
  EXPECT_TRUE(std::isnan(gen.stress));
  EXPECT_TRUE(std::isnan(gen.strain_rate));
  EXPECT_TRUE(std::isnan(gen.end.duration));
  EXPECT_TRUE(std::isnan(gen.end.unbalanced_force_ratio));
  for (double v : gen.wall_velocity) EXPECT_EQ(v, 0.0);

  const mhdem::Stage& iso = s.stages[1];
  EXPECT_EQ(iso.kind, mhdem::StageKind::consolidate);
  EXPECT_EQ(iso.stress, 1.0e6);
  EXPECT_EQ(iso.stress_tolerance, 0.01);
  EXPECT_EQ(iso.local_damping, 0.7);
  EXPECT_EQ(iso.end.unbalanced_force_ratio, 1.0e-4);
  EXPECT_TRUE(std::isnan(iso.end.duration));
  EXPECT_EQ(iso.ucm.layers, d.ucm.layers);
  EXPECT_EQ(iso.max_steps, d.max_steps);

  const mhdem::Stage& shear = s.stages[2];
  EXPECT_EQ(shear.kind, mhdem::StageKind::monotonic);
  EXPECT_EQ(shear.strain_rate, 1.667e-4);
  EXPECT_EQ(shear.time_scale, 1000.0);
  EXPECT_EQ(shear.stress, 1.0e6);
  EXPECT_EQ(shear.inertial_warning, 2.0e-3);
  EXPECT_EQ(shear.inertial_error, 2.0e-2);
  EXPECT_EQ(shear.end.axial_strain, 0.1);
  EXPECT_TRUE(shear.end.past_peak);
  EXPECT_TRUE(std::isnan(shear.end.duration));
  EXPECT_EQ(shear.stress_tolerance, d.stress_tolerance);

  const mhdem::Stage& cyc = s.stages[3];
  EXPECT_EQ(cyc.kind, mhdem::StageKind::cyclic);
  EXPECT_EQ(cyc.strain_rate, 1.667e-4);
  EXPECT_EQ(cyc.time_scale, 1000.0);
  EXPECT_TRUE(std::isnan(cyc.stress)); // the lateral stress at the stage start
  EXPECT_EQ(cyc.inertial_warning, 1e-3);
  EXPECT_EQ(cyc.inertial_error, 1e-2);
  EXPECT_EQ(cyc.amplitude, mhdem::CyclicAmplitude::fraction_of_qf);
  EXPECT_EQ(cyc.q_cyc_fraction, 0.8333);
  EXPECT_TRUE(std::isnan(cyc.q_f));
  EXPECT_EQ(cyc.q_f_from, (dir / "monotonic.h5").lexically_normal().string());
  EXPECT_TRUE(std::isnan(cyc.q_cyc));
  EXPECT_TRUE(std::isnan(cyc.stress_ratio));
  EXPECT_EQ(cyc.liquefaction_strain, 0.04);
  EXPECT_EQ(cyc.liquefaction_p_ratio, 0.1);
  EXPECT_EQ(cyc.end.cycles, 5);
  EXPECT_TRUE(cyc.end.liquefaction);
  EXPECT_TRUE(std::isnan(cyc.end.axial_strain));
  EXPECT_FALSE(cyc.end.past_peak);

  const mhdem::Stage& cyc_qf = s.stages[4];
  EXPECT_EQ(cyc_qf.amplitude, mhdem::CyclicAmplitude::fraction_of_qf); // the default
  EXPECT_EQ(cyc_qf.q_cyc_fraction, 5.0 / 6.0);
  EXPECT_EQ(cyc_qf.q_f, 2.5e6);
  EXPECT_EQ(cyc_qf.q_f_from, "");
  EXPECT_EQ(cyc_qf.strain_rate, 2.0e-4);
  EXPECT_EQ(cyc_qf.time_scale, 1.0);
  EXPECT_EQ(cyc_qf.end.cycles, 3);
  EXPECT_FALSE(cyc_qf.end.liquefaction);
  EXPECT_EQ(cyc_qf.liquefaction_strain, 0.05);
  EXPECT_EQ(cyc_qf.liquefaction_p_ratio, 0.05);

  const mhdem::Stage& cyc_value = s.stages[5];
  EXPECT_EQ(cyc_value.amplitude, mhdem::CyclicAmplitude::value);
  EXPECT_EQ(cyc_value.q_cyc, 8.0e5);
  EXPECT_EQ(cyc_value.stress, 5.0e5);
  EXPECT_EQ(cyc_value.q_cyc_fraction, 5.0 / 6.0);
  EXPECT_EQ(cyc_value.end.cycles, 0); // no end block: liquefaction (default true) ends it
  EXPECT_TRUE(cyc_value.end.liquefaction);

  const mhdem::Stage& cyc_csr = s.stages[6];
  EXPECT_EQ(cyc_csr.amplitude, mhdem::CyclicAmplitude::stress_ratio);
  EXPECT_EQ(cyc_csr.stress_ratio, 0.2);
  EXPECT_TRUE(std::isnan(cyc_csr.q_cyc));
  EXPECT_TRUE(std::isnan(cyc_csr.q_f));
  EXPECT_EQ(cyc_csr.end.duration, 0.5);
  EXPECT_EQ(cyc_csr.end.min_duration, 0.01);
  EXPECT_TRUE(cyc_csr.end.liquefaction);

  const mhdem::Stage& rest = s.stages[7];
  EXPECT_EQ(rest.kind, mhdem::StageKind::hold);
  EXPECT_EQ(rest.stress, 1.0e6);
  EXPECT_EQ(rest.end.duration, 0.01);
  EXPECT_TRUE(std::isnan(rest.strain_rate));

  const mhdem::Stage& still = s.stages[8];
  EXPECT_EQ(still.kind, mhdem::StageKind::hold);
  EXPECT_TRUE(std::isnan(still.stress)); // walls fixed
  EXPECT_EQ(still.end.duration, 0.02);
  EXPECT_EQ(still.end.unbalanced_force_ratio, 1.0e-5);
  fs::remove_all(dir);
}

TEST(SceneYaml, StagesSceneRecordsTheLinesOfTheNewKeys) {
  const fs::path dir = scratch_dir();
  const auto loaded = load_scene(stages_scene_in(dir));
  EXPECT_EQ(loaded.lines.at("servo.alpha"), 10);
  EXPECT_EQ(loaded.lines.at("stages.0.ucm.layers"), 14);
  EXPECT_EQ(loaded.lines.at("stages.1.stress"), 20);
  EXPECT_EQ(loaded.lines.at("stages.2.end.past_peak"), 31);
  EXPECT_EQ(loaded.lines.at("stages.3.q_f_from"), 38);
  fs::remove_all(dir);
}

TEST(SceneYaml, NewKeysDefaultWhenAbsent) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(write_file(dir / "s.yaml", R"(name: defaults
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate}
  - {name: iso, kind: consolidate, stress: 2.0e5}
  - {name: shear, kind: monotonic, strain_rate: 1.0e-3, end: {duration: 1.0}}
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-3, q_f: 1.0e6}
)"))
                      .scene;
  const mhdem::Stage d;
  const mhdem::UcmSettings u;
  EXPECT_EQ(s.servo.alpha, 0.8); // the documented default (docs/model.md, servo walls)
  EXPECT_EQ(s.servo.max_velocity, 0.05);
  ASSERT_EQ(s.stages.size(), 4u);
  EXPECT_EQ(s.stages[0].ucm.layers, u.layers);
  EXPECT_EQ(s.stages[0].ucm.undercompaction, u.undercompaction);
  EXPECT_EQ(s.stages[0].ucm.exponent, u.exponent);
  EXPECT_EQ(s.stages[0].ucm.void_ratio, u.void_ratio);
  EXPECT_EQ(s.stages[0].ucm.aspect_ratio, u.aspect_ratio);
  EXPECT_EQ(s.stages[1].stress_tolerance, d.stress_tolerance);
  EXPECT_EQ(s.stages[2].time_scale, 1.0);
  EXPECT_EQ(s.stages[2].inertial_warning, d.inertial_warning);
  EXPECT_EQ(s.stages[2].inertial_error, d.inertial_error);
  EXPECT_TRUE(std::isnan(s.stages[2].stress));
  EXPECT_TRUE(std::isnan(s.stages[2].end.axial_strain));
  EXPECT_FALSE(s.stages[2].end.past_peak);
  EXPECT_EQ(s.stages[3].amplitude, mhdem::CyclicAmplitude::fraction_of_qf);
  EXPECT_EQ(s.stages[3].q_cyc_fraction, d.q_cyc_fraction);
  EXPECT_EQ(s.stages[3].liquefaction_strain, d.liquefaction_strain);
  EXPECT_EQ(s.stages[3].liquefaction_p_ratio, d.liquefaction_p_ratio);
  EXPECT_EQ(s.stages[3].end.cycles, 0);
  EXPECT_TRUE(s.stages[3].end.liquefaction);
  fs::remove_all(dir);
}

TEST(SceneYaml, GenerateDerivesTheProvisionalBox) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(stages_scene_in(dir)).scene;
  // count 400, d in [6, 9] mm, void_ratio 0.3, aspect_ratio 1.5; computed as the loader does.
  const double mean_d2 = (6.0e-3 * 6.0e-3 + 6.0e-3 * 9.0e-3 + 9.0e-3 * 9.0e-3) / 3.0;
  const double solid_area = 400.0 * std::numbers::pi * mean_d2 / 4.0;
  const double width = std::sqrt(solid_area * (1.0 + 0.3) / 1.5);
  EXPECT_EQ(s.box.x_min, 0.0);
  EXPECT_EQ(s.box.x_max, width);
  EXPECT_EQ(s.box.y_min, 0.0);
  EXPECT_EQ(s.box.y_max, 2.0 * (1.5 * width));
  // W H = A_s (1 + e_t), H = aspect_ratio W.
  EXPECT_NEAR(width * 1.5 * width, solid_area * 1.3, 1e-12 * solid_area);
  EXPECT_NEAR(width, 0.1246, 1e-4);
  // The skin default still applies to the generated disks.
  EXPECT_EQ(s.neighbour.skin, 0.2 * 6.0e-3);
  fs::remove_all(dir);
}

TEST(SceneYaml, GenerateFitDependsOnThePackingFractionOnly) {
  const fs::path dir = scratch_dir();
  // capacity / count = 2 packing_fraction (1 + void_ratio): 0.4 with void_ratio 0.25 is the limit.
  const auto fits = [&](const std::string& particles, const std::string& ucm) {
    return load_scene(ucm_scene_in(dir, particles, ucm)).scene.particles.count;
  };
  EXPECT_EQ(fits("{source: generate, count: 100, packing_fraction: 0.4}", "{void_ratio: 0.25}"),
            100);
  EXPECT_EQ(fits("{source: generate, count: 1000000, packing_fraction: 0.4}", "{void_ratio: 0.25}"),
            1000000);
  const std::string path = ucm_scene_in(
      dir, "{source: generate, count: 100, packing_fraction: 0.39}", "{void_ratio: 0.25}");
  EXPECT_EQ(config_error([&] { load_scene(path); }),
            path + ":2: particles.packing_fraction: expected a number >= 1 / (2 (1 + "
                   "ucm.void_ratio)) = 0.4 (the disks must fit the provisional UCM box, twice the "
                   "specimen height), got 0.39");
  fs::remove_all(dir);
}

TEST(SceneYaml, GenerateDiametersMustGiveAFiniteBox) {
  const fs::path dir = scratch_dir();
  const std::string path = ucm_scene_in(
      dir, "{source: generate, count: 100, diameter: {min: 1.0e200, max: 1.0e200}}", "{}");
  EXPECT_EQ(config_error([&] { load_scene(path); }).substr(0, path.size() + 40),
            path + ":2: particles.diameter: expected diamete");
  fs::remove_all(dir);
}

TEST(SceneYaml, QfFromIsResolvedAgainstTheSceneFolder) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "runs");
  write_file(dir / "runs" / "mono.h5", "stand-in");
  const std::string path = write_file(dir / "sub" / "s.yaml", "");
  fs::create_directories(dir / "sub");
  write_file(path, R"(name: q_f_from
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f_from: ../runs/mono.h5}
)");
  const Scene s = load_scene(path).scene;
  EXPECT_EQ(s.stages[0].q_f_from, (dir / "runs" / "mono.h5").lexically_normal().string());
  EXPECT_TRUE(fs::path(s.stages[0].q_f_from).is_absolute());
  // Overridden: still relative to the scene folder, and a missing file is located at --set.
  EXPECT_EQ(
      load_scene(path, {"stages.cyc.q_f_from=../runs/../runs/mono.h5"}).scene.stages[0].q_f_from,
      (dir / "runs" / "mono.h5").lexically_normal().string());
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.cyc.q_f_from=nope.h5"}); }),
            "--set:0: stages.0.q_f_from: expected a readable file, got 'nope.h5' (no such file: " +
                (dir / "sub" / "nope.h5").lexically_normal().string() + ")");
  // q_f given as well: q_f_from is an error whether or not its file exists.
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.cyc.q_f=1.0e6"}); }),
            path + ":5: stages.0.q_f_from: expected no q_f_from when q_f is given (q_f_from only "
                   "supplies q_f), got '../runs/mono.h5'");
  fs::remove_all(dir);
}

TEST(SceneYaml, OverridesReachTheNewKeys) {
  const fs::path dir = scratch_dir();
  const std::string path = stages_scene_in(dir);
  const Scene s =
      load_scene(path, {"servo.alpha=1", "stages.gen.ucm.layers=1",
                        "stages.shear.end.axial_strain=0.2", "stages.cyc.end.cycles=0",
                        "stages.cyc_qf={name: cyc_qf, kind: cyclic, strain_rate: 1.0e-4, "
                        "amplitude: value, q_cyc: 3.0e5}"})
          .scene;
  EXPECT_EQ(s.servo.alpha, 1.0);
  EXPECT_EQ(s.stages[0].ucm.layers, 1);
  EXPECT_EQ(s.stages[2].end.axial_strain, 0.2);
  EXPECT_EQ(s.stages[3].end.cycles, 0);
  EXPECT_TRUE(s.stages[3].end.liquefaction);
  EXPECT_EQ(s.stages[4].amplitude, mhdem::CyclicAmplitude::value);
  EXPECT_EQ(s.stages[4].q_cyc, 3.0e5);
  EXPECT_TRUE(std::isnan(s.stages[4].q_f));
  // Switching an amplitude makes the old amplitude's key an error, located at its line.
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.cyc_value.amplitude=stress_ratio"}); }),
            path + ":52: stages.5.q_cyc: expected no q_cyc with amplitude stress_ratio (it "
                   "applies to amplitude value), got '8.0e5'");
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.cyc_csr.amplitude=value"}); }),
            path + ":57: stages.6.stress_ratio: expected no stress_ratio with amplitude value (it "
                   "applies to amplitude stress_ratio), got '0.2'");
  EXPECT_EQ(config_error([&] {
              load_scene(path, {"stages.still={name: still, kind: cyclic, strain_rate: 1.0e-4, "
                                "amplitude: value}"});
            }),
            "--set:0: stages.8.q_cyc: expected a value with amplitude value [Pa], got nothing");
  // The first stage no longer generate: walls are required again.
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.gen.kind=relax"}); }),
            path + ":4: walls: expected a value (the key is required), got nothing");
  // A generate stage elsewhere.
  EXPECT_EQ(config_error([&] { load_scene(path, {"stages.rest.kind=generate"}); }),
            "--set:0: stages.7.kind: expected generate only as the first stage, at most once (it "
            "creates the specimen; this is stage 7), got generate");
  fs::remove_all(dir);
}

TEST(SceneYaml, NewStageErrorMessagesAreExact) {
  const std::string bad = kTestDir + "/bad_scenes/";
  const auto error = [&](const std::string& name) {
    return config_error([&] { load_scene(bad + name); });
  };
  EXPECT_EQ(error("activate_bonds.yaml"),
            bad + "activate_bonds.yaml:7: stages.1.kind: expected the bonds effect to be declared "
                  "for an activate_bonds stage, got no such effect");
  EXPECT_EQ(error("walls_with_generate.yaml"),
            bad + "walls_with_generate.yaml:4: walls: expected no walls when the first stage is "
                  "generate (UCM sizes the box), got walls");
  EXPECT_EQ(error("generate_with_csv_source.yaml"),
            bad + "generate_with_csv_source.yaml:3: particles.source: expected generate when the "
                  "first stage is generate (UCM places the disks), got 'csv'");
  EXPECT_EQ(error("strain_rate_on_relax.yaml"),
            bad + "strain_rate_on_relax.yaml:6: stages.0.strain_rate: expected no strain_rate for "
                  "a relax stage (it applies to monotonic and cyclic), got '1.0e-4'");
  EXPECT_EQ(error("wall_velocity_on_hold.yaml"),
            bad + "wall_velocity_on_hold.yaml:6: stages.0.wall_velocity: expected no "
                  "wall_velocity for a hold stage (it applies to move_walls), got a mapping");
  EXPECT_EQ(error("porosity_on_hold.yaml"),
            bad + "porosity_on_hold.yaml:6: stages.0.end.porosity: expected no porosity for a "
                  "hold stage (it applies to move_walls and relax), got '0.2'");
  EXPECT_EQ(error("monotonic_without_end.yaml"),
            bad + "monotonic_without_end.yaml:7: stages.1.end: expected axial_strain, past_peak: "
                  "true or duration for a monotonic stage, got no end");
  EXPECT_EQ(error("cyclic_without_end.yaml"),
            bad + "cyclic_without_end.yaml:10: stages.0.end: expected cycles > 0 or liquefaction: "
                  "true for a cyclic stage, got cycles 0 and liquefaction false");
  EXPECT_EQ(error("hold_without_duration.yaml"),
            bad + "hold_without_duration.yaml:6: stages.0.end: expected duration for a hold "
                  "stage, got no duration");
  EXPECT_EQ(error("consolidate_without_stress.yaml"),
            bad + "consolidate_without_stress.yaml:6: stages.0.stress: expected a value for a "
                  "consolidate stage (its isotropic target) [Pa], got nothing");
  EXPECT_EQ(error("monotonic_without_strain_rate.yaml"),
            bad + "monotonic_without_strain_rate.yaml:6: stages.0.strain_rate: expected a value "
                  "for a monotonic stage [1/s], got nothing");
  EXPECT_EQ(error("cyclic_value_without_q_cyc.yaml"),
            bad + "cyclic_value_without_q_cyc.yaml:6: stages.0.q_cyc: expected a value with "
                  "amplitude value [Pa], got nothing");
  EXPECT_EQ(error("cyclic_without_q_f.yaml"),
            bad + "cyclic_without_q_f.yaml:6: stages.0.q_f: expected q_f or q_f_from with "
                  "amplitude fraction_of_qf, got neither");
  EXPECT_EQ(error("q_f_and_q_f_from.yaml"),
            bad + "q_f_and_q_f_from.yaml:6: stages.0.q_f_from: expected no q_f_from when q_f is "
                  "given (q_f_from only supplies q_f), got '../data_yaml/packing.csv'");
  EXPECT_EQ(error("q_f_from_missing_file.yaml"),
            bad +
                "q_f_from_missing_file.yaml:6: stages.0.q_f_from: expected a readable file, got "
                "'no_such_monotonic.h5' (no such file: " +
                fs::absolute(bad + "no_such_monotonic.h5").lexically_normal().string() + ")");
  EXPECT_EQ(error("generate_not_first.yaml"),
            bad + "generate_not_first.yaml:7: stages.1.kind: expected generate only as the first "
                  "stage, at most once (it creates the specimen; this is stage 1), got generate");
  EXPECT_EQ(error("time_scale_below_one.yaml"),
            bad + "time_scale_below_one.yaml:6: stages.0.time_scale: expected a number >= 1, got "
                  "0.5");
  EXPECT_EQ(error("ucm_layers_zero.yaml"),
            bad + "ucm_layers_zero.yaml:5: stages.0.ucm.layers: expected an integer in [1, 100], "
                  "got 0");
  EXPECT_EQ(error("inertial_error_below_warning.yaml"),
            bad + "inertial_error_below_warning.yaml:10: stages.0.inertial_error: expected a "
                  "number >= inertial_warning (0.01), got 1.0e-3");
  EXPECT_EQ(error("inertial_warning_above_default_error.yaml"),
            bad + "inertial_warning_above_default_error.yaml:6: stages.0.inertial_warning: "
                  "expected a number in (0, 0.01] (at most inertial_error, here its default), got "
                  "0.05");
  EXPECT_EQ(error("unknown_amplitude.yaml"),
            bad + "unknown_amplitude.yaml:6: stages.0.amplitude: expected one of: value, "
                  "fraction_of_qf, stress_ratio, got 'double'");
}

TEST(SceneYaml, UnknownStageKindListsTheSupportedKinds) {
  EXPECT_EQ(config_error([] { load_scene(kMinimalScene, {"stages.0.kind=shear"}); }),
            "--set:0: stages.0.kind: expected one of: move_walls, relax, generate, consolidate, "
            "monotonic, cyclic, hold, activate_bonds, got 'shear'");
}

// ---------------------------------------------------------------------------------------------
// Overrides

TEST(SceneYaml, OverrideScalarsAndTypes) {
  const Scene s = load_scene(kGoodScene, {"particles.count=100", "seed=7", "name=renamed",
                                          "outputs.snapshot_at_start=true", "thickness=2.5e-2"})
                      .scene;
  EXPECT_EQ(s.particles.count, 100);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.name, "renamed");
  EXPECT_TRUE(s.outputs.snapshot_at_start);
  EXPECT_EQ(s.thickness, 2.5e-2);
}

TEST(SceneYaml, OverrideListItemByIndexAndByName) {
  const Scene by_index = load_scene(kGoodScene, {"stages.0.max_steps=123"}).scene;
  EXPECT_EQ(by_index.stages[0].max_steps, 123);
  EXPECT_EQ(by_index.stages[1].max_steps, 300000);
  const Scene by_name =
      load_scene(kGoodScene, {"stages.settle.max_steps=456", "stages.compress.end.duration=0.02"})
          .scene;
  EXPECT_EQ(by_name.stages[1].max_steps, 456);
  EXPECT_EQ(by_name.stages[0].max_steps, 200000);
  EXPECT_EQ(by_name.stages[0].end.duration, 0.02);
  // A whole list item.
  const Scene item = load_scene(kGoodScene, {"stages.1={name: calm, end: {duration: 1.0}}"}).scene;
  EXPECT_EQ(item.stages[1].name, "calm");
  EXPECT_EQ(item.stages[1].end.duration, 1.0);
  EXPECT_TRUE(std::isnan(item.stages[1].end.unbalanced_force_ratio));
}

TEST(SceneYaml, OverrideWithAListValue) {
  const Scene s = load_scene(kMinimalScene, {"effects=[contacts, rolling_resistance]"}).scene;
  EXPECT_TRUE(s.effects.contacts);
  EXPECT_TRUE(s.effects.rolling_resistance);
  EXPECT_FALSE(s.effects.viscous_damping);
  // The good scene has a damping block, so dropping viscous_damping is a (located) error.
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"effects=[contacts]"}); }),
            kGoodScene +
                ":8: damping: expected the viscous_damping effect to be declared, got no such "
                "effect");
}

TEST(SceneYaml, OverrideCreatesMissingKeys) {
  const Scene s = load_scene(kMinimalScene, {"materials.wall.friction=0.3",
                                             "time_step={mode: fixed, value: 2.0e-7}"})
                      .scene;
  EXPECT_EQ(s.wall.friction, 0.3);
  EXPECT_FALSE(s.time_step.automatic);
  EXPECT_EQ(s.time_step.fixed, 2.0e-7);
}

TEST(SceneYaml, OverrideReplacesANullValue) {
  const fs::path dir = scratch_dir();
  const std::string path = write_file(dir / "s.yaml", R"(name: null neighbour
particles: {source: generate, count: 10}
walls: {x_min: 0, x_max: 1, y_min: 0, y_max: 1}
neighbour:
stages: [{name: s, end: {duration: 1}}]
)");
  EXPECT_EQ(config_error([&] { load_scene(path); }),
            path + ":4: neighbour: expected a mapping, got null");
  EXPECT_EQ(load_scene(path, {"neighbour.skin=0.125"}).scene.neighbour.skin, 0.125);
  fs::remove_all(dir);
}

TEST(SceneYaml, OverriddenValuesAreValidatedAndLocatedAtSet) {
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"stages.0.max_steps=-5"}); }),
            "--set:0: stages.0.max_steps: expected an integer > 0, got -5");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"stages.settle.max_steps=abc"}); }),
            "--set:0: stages.1.max_steps: expected an integer, got 'abc'");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"colour=red"}); }).substr(0, 17),
            "--set:0: colour: ");
  EXPECT_EQ(config_error([] { load_scene(kMinimalScene, {"effects=[contacts, magnetism]"}); }),
            "--set:0: effects.1: expected one of: contacts, rolling_resistance, viscous_damping, "
            "bonds, pore_fluid, gravity, got 'magnetism'");
  EXPECT_EQ(config_error([] { load_scene(kMinimalScene, {"thickness=.nan"}); }),
            "--set:0: thickness: expected a finite number, got '.nan'");
}

TEST(SceneYaml, MalformedOverrides) {
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"particles.count"}); }),
            "--set:0: (override): expected key.path=value, got 'particles.count'");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"particles..count=1"}); }).substr(0, 21),
            "--set:0: (override): ");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"name.first=x"}); }),
            "--set:0: name: expected a mapping or a list to set 'first' in, got 'good demo'");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"stages.nosuch.max_steps=1"}); }),
            "--set:0: stages.nosuch: expected an index below 2 or the name of an item, got "
            "'nosuch'");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"stages.5.max_steps=1"}); }),
            "--set:0: stages.5: expected an index below 2 or the name of an item, got '5'");
  EXPECT_EQ(config_error([] { load_scene(kGoodScene, {"effects=[contacts"}); }).substr(0, 27),
            "--set:0: effects: expected ");
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(SceneYaml, ErrorMessagesAreExact) {
  const std::string bad = kTestDir + "/bad_scenes/";
  EXPECT_EQ(config_error([&] { load_scene(bad + "unknown_key.yaml"); }),
            bad + "unknown_key.yaml:4: materials.particle.densty: expected one of: density, kn, "
                  "ks, kn_over_kun, friction, rolling_beta, got 'densty'");
  EXPECT_EQ(config_error([&] { load_scene(bad + "wrong_type.yaml"); }),
            bad + "wrong_type.yaml:3: thickness: expected a number, got 'abc'");
  EXPECT_EQ(config_error([&] { load_scene(bad + "nan_value.yaml"); }),
            bad + "nan_value.yaml:4: walls.x_max: expected a finite number, got '.nan'");
  EXPECT_EQ(config_error([&] { load_scene(bad + "disks_do_not_fit.yaml"); }),
            bad + "disks_do_not_fit.yaml:5: particles.count: expected at most 223 disks to fit "
                  "the walls at packing_fraction 0.5, got 500");
  EXPECT_EQ(config_error([&] { load_scene(bad + "damping_without_viscous.yaml"); }),
            bad + "damping_without_viscous.yaml:3: damping: expected the viscous_damping effect "
                  "to be declared, got no such effect");
  EXPECT_EQ(config_error([&] { load_scene(bad + "move_walls_without_end.yaml"); }),
            bad + "move_walls_without_end.yaml:9: stages.0.end: expected duration or porosity "
                  "for a move_walls stage, got neither");
  EXPECT_EQ(config_error([&] { load_scene(bad + "missing_stages.yaml"); }),
            bad + "missing_stages.yaml:2: stages: expected a value (the key is required), got "
                  "nothing");
}

TEST(SceneYaml, NonexistentSceneFile) {
  EXPECT_EQ(config_error([] { load_scene("/nonexistent/dir/scene.yaml"); }),
            "/nonexistent/dir/scene.yaml: expected a readable scene file, got no such file");
  EXPECT_EQ(config_error([] { load_scene(kTestDir); }),
            kTestDir + ": expected a readable scene file, got a directory");
}

TEST(SceneYaml, ZeroByteFile) {
  const fs::path dir = scratch_dir();
  const std::string path = write_file(dir / "empty.yaml", "");
  EXPECT_EQ(config_error([&] { load_scene(path); }),
            path + ":1: (document): expected a mapping of scene keys, got an empty file");
  fs::remove_all(dir);
}

TEST(SceneYaml, MessagesStayOnOneLine) {
  const fs::path dir = scratch_dir();
  const std::string path = write_file(dir / "s.yaml", "name: x\nseed: |\n  12\n  34\n");
  const std::string msg = config_error([&] { load_scene(path); });
  EXPECT_EQ(msg, path + ":2: seed: expected an integer, got the string '12\\x0a34\\x0a'");
  fs::remove_all(dir);
}

namespace {

struct BadScene {
  std::string path;
  std::string expect; // key path from the "# expect: ..." first line
};

// Readable parameter in test listings (gtest would otherwise print the raw bytes).
void PrintTo(const BadScene& b, std::ostream* os) {
  *os << fs::path(b.path).filename().string();
}

std::vector<BadScene> bad_scenes() {
  std::vector<BadScene> out;
  for (const auto& entry : fs::directory_iterator(kTestDir + "/bad_scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string prefix = "# expect: ";
    out.push_back({entry.path().string(),
                   first.rfind(prefix, 0) == 0 ? first.substr(prefix.size()) : std::string()});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

} // namespace

TEST(SceneYaml, AtLeastFiftyBadScenes) {
  EXPECT_GE(bad_scenes().size(), 50u);
}

TEST_P(BadSceneTest, ThrowsConfigErrorAtFileLineAndKeyPath) {
  const BadScene& bad = GetParam();
  ASSERT_FALSE(bad.expect.empty()) << bad.path << ": the first line must be '# expect: key.path'";
  const std::string msg = config_error([&] { load_scene(bad.path); });
  ASSERT_FALSE(msg.empty()) << bad.path << " loaded without a ConfigError";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  ASSERT_EQ(msg.rfind(bad.path + ":", 0), 0u) << msg;
  const std::string rest = msg.substr(bad.path.size() + 1);
  // A line number: digits not starting with 0, then ": ".
  const std::size_t digits = rest.find_first_not_of("0123456789");
  ASSERT_NE(digits, std::string::npos) << msg;
  EXPECT_GT(digits, 0u) << msg;
  EXPECT_NE(rest[0], '0') << msg;
  EXPECT_EQ(rest.compare(digits, 2, ": "), 0) << msg;
  // The key path comes right after "FILE:LINE: ".
  EXPECT_NE(rest.find(": " + bad.expect + ": expected "), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(BadScenes, BadSceneTest, ::testing::ValuesIn(bad_scenes()),
                         [](const ::testing::TestParamInfo<BadScene>& info) {
                           std::string name = fs::path(info.param.path).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// ---------------------------------------------------------------------------------------------
// emit_resolved_yaml

TEST(SceneYaml, RoundTripGoodScene) {
  const fs::path dir = scratch_dir();
  expect_round_trip(load_scene(kGoodScene).scene, dir);
  fs::remove_all(dir);
}

TEST(SceneYaml, RoundTripDefaultsAndCsv) {
  const fs::path dir = scratch_dir();
  expect_round_trip(load_scene(kMinimalScene).scene, dir);
  expect_round_trip(load_scene(kCsvScene).scene, dir);
  fs::remove_all(dir);
}

TEST(SceneYaml, RoundTripIsBitExactForAwkwardDoubles) {
  const fs::path dir = scratch_dir();
  Scene s = load_scene(kGoodScene).scene;
  s.name = "quotes ' \" and: colons # hash\nnewline";
  s.seed = 18446744073709551615u;
  s.thickness = 1.0 / 3.0;
  s.particle.density = 2650.0000000000005;
  s.particle.kn = 6.02214076e23;
  s.particle.friction = 0.1 + 0.2;
  s.wall.friction = 5e-324; // the smallest subnormal
  s.box.x_min = -0.0;
  s.box.x_max = 0.30000000000000004;
  s.stages[0].wall_velocity[mhdem::kTop] = -1.0 / 7.0;
  s.stages[0].name = "true";
  s.stages[1].name.assign(1, '~'); // not = "~": GCC 12 false -Wrestrict at -O3 (PR 105329)
  expect_round_trip(s, dir);
  fs::remove_all(dir);
}

TEST(SceneYaml, RoundTripStagesScene) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(stages_scene_in(dir)).scene;
  expect_round_trip(s, dir);
  // Awkward doubles in the new fields (the box is derived, so particles and ucm stay as loaded).
  Scene t = s;
  t.servo.alpha = 1.0 / 3.0;
  t.servo.max_velocity = 0.1 + 0.2;
  t.stages[1].stress = 5e-324;
  t.stages[2].strain_rate = 1.0 / 7.0;
  t.stages[2].end.axial_strain = 0.30000000000000004;
  t.stages[3].q_cyc_fraction = 2.0 / 3.0;
  t.stages[4].q_f = 6.02214076e23;
  t.stages[6].stress_ratio = 0.1 + 0.2;
  t.stages[7].name = "generate";
  expect_round_trip(t, dir);
  fs::remove_all(dir);
}

TEST(SceneYaml, EmittedStagesSceneHasNoWalls) {
  const fs::path dir = scratch_dir();
  const std::string text = mhdem::io::emit_resolved_yaml(load_scene(stages_scene_in(dir)).scene);
  EXPECT_EQ(text.find("walls"), std::string::npos) << text; // the box is derived
  EXPECT_NE(text.find("kind: generate"), std::string::npos) << text;
  EXPECT_NE(text.find("kind: hold"), std::string::npos) << text;
  EXPECT_NE(text.find("amplitude: stress_ratio"), std::string::npos) << text;
  EXPECT_NE(text.find("servo:"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  // A scene with walls keeps them, and gets the servo defaults.
  const std::string minimal = mhdem::io::emit_resolved_yaml(load_scene(kMinimalScene).scene);
  EXPECT_NE(minimal.find("walls:"), std::string::npos) << minimal;
  EXPECT_NE(minimal.find("alpha: 0.8"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("strain_rate"), std::string::npos) << minimal;
  fs::remove_all(dir);
}

TEST(SceneYaml, EmittedTextUsesTheSceneKeys) {
  const std::string text = mhdem::io::emit_resolved_yaml(load_scene(kCsvScene).scene);
  EXPECT_NE(text.find("source: csv"), std::string::npos) << text;
  EXPECT_EQ(text.find("\ndamping:"), std::string::npos) << text;
  EXPECT_EQ(text.find("neighbour"), std::string::npos) << text; // skin is unset: omitted
  EXPECT_NE(text.find("mode: auto"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

// ---------------------------------------------------------------------------------------------
// MH bonds, pore fluid, gravity

namespace {

// Every new key with a value different from its default; the grid fluid mode and the linear
// strength form. Line numbers are used by the tests below.
constexpr const char* kBondedScene = R"(name: bonded undrained
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
effects: [contacts, bonds, pore_fluid, gravity]
gravity: {x: 0.5, y: -9.8}
mh:
  temperature: 278
  density: 910
  atmospheric_pressure: 1.01325e5
  water_density_4c: 999.97
  modulus_temperature: kelvin_over_273K
  strength:
    form: linear
    linear: {q_ref: 5.0e6, sigma_ref: 8.0e6, t_ref: 280, rho_ref: 850, k_sigma: 0.5, k_t: -0.2e6, k_rho: 25.0e6}
  rate: {a: -3.5, b: -0.9, t_star: 272, sign_fix: true, min_rate: 1.0e-2, min_strength_fraction: 0.1, measure: bond_equivalent}
  rolling_length: common_radius
  friction: 0.4
  max_width_ratio: 1.5
  residual_coefficient: 0
fluid:
  mode: grid
  pressure: 8.0e6
  coupling_interval: 5
  eos: {salinity: 30, temperature_C: 5, reference_density: 1025, reference_pressure: 9.0e6}
  grid:
    cells: {x: 10, y: 20}
    viscosity: 1.5e-3
    drag_porosity: raw2d
    sides: {left: drained, right: no_flow, bottom: drained, top: drained}
    drained_pressure: 7.5e6
stages:
  - name: settle
    kind: relax
    drainage: undrained
    end: {unbalanced_force_ratio: 1.0e-3}
  - name: bond
    kind: activate_bonds
    bonding: {saturation: 0.3, threshold_saturation: 0.05, min_thickness_floor: 2.0e-5, max_gap: 1.0e-4}
  - {name: iso, kind: consolidate, stress: 1.0e6}
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f: 1.0e6, drainage: drained}
)";

// The paper strength form and the lumped fluid; everything else defaults.
constexpr const char* kPaperFormScene = R"(name: paper form
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
effects: [contacts, bonds, pore_fluid]
mh:
  strength:
    form: paper_form
    paper_form: {a1: 0.3, a2: -2.0, a3: 150, a4: -100, temperature: kelvin_over_273K}
fluid: {mode: lumped, pressure: 5.0e6}
stages:
  - {name: bond, kind: activate_bonds}
  - {name: shear, kind: monotonic, strain_rate: 1.0e-4, end: {axial_strain: 0.1}}
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f: 1.0e6}
)";

// Bonds without a simulated fluid: the bonds see the back pressure fluid.pressure.
constexpr const char* kBackPressureScene = R"(name: back pressure only
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
effects: [contacts, bonds]
fluid: {pressure: 1.2e7}
stages:
  - {name: bond, kind: activate_bonds}
)";

// The grid fluid with gravity, every fluid key at its default.
constexpr const char* kGridDefaultsScene = R"(name: grid defaults
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
effects: [contacts, pore_fluid, gravity]
fluid: {mode: grid, pressure: 9.0e6}
stages:
  - {name: settle, end: {unbalanced_force_ratio: 1.0e-3}}
  - {name: hold, kind: hold, end: {duration: 0.1}}
)";

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

} // namespace

TEST(SceneYaml, BondedSceneHasEveryValue) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(write_file(dir / "bonded.yaml", kBondedScene)).scene;
  using mhdem::SideCondition;
  EXPECT_TRUE(s.effects.contacts);
  EXPECT_FALSE(s.effects.rolling_resistance);
  EXPECT_FALSE(s.effects.viscous_damping);
  EXPECT_TRUE(s.effects.bonds);
  EXPECT_TRUE(s.effects.pore_fluid);
  EXPECT_TRUE(s.effects.gravity);
  EXPECT_EQ(s.gravity[0], 0.5);
  EXPECT_EQ(s.gravity[1], -9.8);

  const mhdem::MhBondParameters& b = s.mh;
  EXPECT_EQ(b.temperature, 278.0);
  EXPECT_EQ(b.density, 910.0);
  EXPECT_EQ(b.atmospheric_pressure, 101325.0);
  EXPECT_EQ(b.water_density_4c, 999.97);
  EXPECT_EQ(b.modulus_temperature, mhdem::ModulusTemperature::kelvin_over_273K);
  EXPECT_EQ(b.strength_form, mhdem::PeakStrengthForm::linear);
  EXPECT_EQ(b.linear_strength.q_ref, 5.0e6);
  EXPECT_EQ(b.linear_strength.sigma_ref, 8.0e6);
  EXPECT_EQ(b.linear_strength.t_ref, 280.0);
  EXPECT_EQ(b.linear_strength.rho_ref, 850.0);
  EXPECT_EQ(b.linear_strength.k_sigma, 0.5);
  EXPECT_EQ(b.linear_strength.k_t, -0.2e6);
  EXPECT_EQ(b.linear_strength.k_rho, 25.0e6);
  EXPECT_EQ(b.paper_strength.a1, 0.42); // the other form keeps its defaults
  EXPECT_EQ(b.rate.a, -3.5);
  EXPECT_EQ(b.rate.b, -0.9);
  EXPECT_EQ(b.rate.t_star, 272.0);
  EXPECT_TRUE(b.rate.sign_fix);
  EXPECT_EQ(b.rate.min_rate, 1.0e-2);
  EXPECT_EQ(b.rate.min_strength_fraction, 0.1);
  EXPECT_EQ(b.rate_measure, mhdem::RateMeasure::bond_equivalent);
  EXPECT_EQ(b.rolling_length, mhdem::RollingLengthFactor::common_radius);
  EXPECT_EQ(b.friction, 0.4);
  EXPECT_EQ(b.max_width_ratio, 1.5);
  EXPECT_EQ(bits(b.residual_coefficient), bits(0.0));

  const mhdem::PoreFluid& f = s.fluid;
  EXPECT_EQ(f.mode, mhdem::FluidMode::grid);
  EXPECT_EQ(f.pressure, 8.0e6);
  EXPECT_EQ(f.coupling_interval, 5);
  EXPECT_EQ(f.eos.salinity, 30.0);
  EXPECT_EQ(f.eos.temperature_C, 5.0);
  EXPECT_EQ(f.eos.reference_density, 1025.0);
  EXPECT_EQ(f.eos.reference_pressure, 9.0e6);
  EXPECT_EQ(f.grid.nx, 10);
  EXPECT_EQ(f.grid.ny, 20);
  EXPECT_EQ(f.grid.viscosity, 1.5e-3);
  EXPECT_EQ(f.grid.drag_porosity, mhdem::PorosityMode::raw2d);
  EXPECT_EQ(f.grid.sides[mhdem::kLeft], SideCondition::drained);
  EXPECT_EQ(f.grid.sides[mhdem::kRight], SideCondition::no_flow);
  EXPECT_EQ(f.grid.sides[mhdem::kBottom], SideCondition::drained);
  EXPECT_EQ(f.grid.sides[mhdem::kTop], SideCondition::drained);
  EXPECT_EQ(f.grid.drained_pressure, 7.5e6);
  EXPECT_EQ(f.grid.gravity[0], 0.5); // the scene's gravity, copied
  EXPECT_EQ(f.grid.gravity[1], -9.8);

  ASSERT_EQ(s.stages.size(), 4u);
  using D = mhdem::Stage::Drainage;
  EXPECT_EQ(s.stages[0].drainage, D::undrained);
  EXPECT_EQ(s.stages[0].end.unbalanced_force_ratio, 1.0e-3);
  const mhdem::Stage& bond = s.stages[1];
  EXPECT_EQ(bond.kind, mhdem::StageKind::activate_bonds);
  EXPECT_EQ(bond.bonding.saturation, 0.3);
  EXPECT_EQ(bond.bonding.threshold_saturation, 0.05);
  EXPECT_EQ(bond.bonding.min_thickness_floor, 2.0e-5);
  EXPECT_EQ(bond.bonding.max_gap, 1.0e-4);
  EXPECT_EQ(bond.drainage, D::automatic); // activate_bonds takes no drainage
  EXPECT_TRUE(std::isnan(bond.end.duration));
  EXPECT_TRUE(std::isnan(bond.end.unbalanced_force_ratio));
  EXPECT_EQ(s.stages[2].drainage, D::drained); // unset: consolidate is drained
  EXPECT_EQ(s.stages[2].bonding.saturation, 0.25);
  EXPECT_EQ(s.stages[3].drainage, D::drained); // given: overrides the cyclic default
  fs::remove_all(dir);
}

TEST(SceneYaml, BondedSceneRecordsTheLinesOfTheNewKeys) {
  const fs::path dir = scratch_dir();
  const auto loaded = load_scene(write_file(dir / "bonded.yaml", kBondedScene));
  EXPECT_EQ(loaded.lines.at("gravity.y"), 5);
  EXPECT_EQ(loaded.lines.at("mh"), 6);
  EXPECT_EQ(loaded.lines.at("mh.strength.linear.k_rho"), 14);
  EXPECT_EQ(loaded.lines.at("mh.rate.measure"), 15);
  EXPECT_EQ(loaded.lines.at("mh.residual_coefficient"), 19);
  EXPECT_EQ(loaded.lines.at("fluid.eos.salinity"), 24);
  EXPECT_EQ(loaded.lines.at("fluid.grid.sides.top"), 29);
  EXPECT_EQ(loaded.lines.at("stages.0.drainage"), 34);
  EXPECT_EQ(loaded.lines.at("stages.1.bonding.max_gap"), 38);
  EXPECT_EQ(loaded.lines.at("stages.3.drainage"), 40);
  fs::remove_all(dir);
}

TEST(SceneYaml, PaperFormSceneValuesAndDefaults) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(write_file(dir / "paper.yaml", kPaperFormScene)).scene;
  EXPECT_TRUE(s.effects.bonds);
  EXPECT_TRUE(s.effects.pore_fluid);
  EXPECT_FALSE(s.effects.gravity);
  const mhdem::MhBondParameters& b = s.mh;
  EXPECT_EQ(b.strength_form, mhdem::PeakStrengthForm::paper_form);
  EXPECT_EQ(b.paper_strength.a1, 0.3);
  EXPECT_EQ(b.paper_strength.a2, -2.0);
  EXPECT_EQ(b.paper_strength.a3, 150.0);
  EXPECT_EQ(b.paper_strength.a4, -100.0);
  EXPECT_EQ(b.paper_strength.temperature, mhdem::ModulusTemperature::kelvin_over_273K);
  // The rest of mh: the defaults of docs/configs.md (physics.md §1, §4, Table 1).
  EXPECT_EQ(b.temperature, 283.0);
  EXPECT_EQ(b.density, 900.0);
  EXPECT_EQ(b.atmospheric_pressure, 0.1e6);
  EXPECT_EQ(b.water_density_4c, 1000.0);
  EXPECT_EQ(b.modulus_temperature, mhdem::ModulusTemperature::celsius_over_1C);
  EXPECT_EQ(b.linear_strength.q_ref, 6.0e6);
  EXPECT_EQ(b.linear_strength.sigma_ref, 10.0e6);
  EXPECT_EQ(b.linear_strength.t_ref, 283.0);
  EXPECT_EQ(b.linear_strength.rho_ref, 900.0);
  EXPECT_EQ(b.linear_strength.k_sigma, 0.42);
  EXPECT_EQ(b.linear_strength.k_t, -0.15e6);
  EXPECT_EQ(b.linear_strength.k_rho, 20.0e6);
  EXPECT_EQ(b.rate.a, -3.7);
  EXPECT_EQ(b.rate.b, -1.0);
  EXPECT_EQ(b.rate.t_star, 273.0);
  EXPECT_FALSE(b.rate.sign_fix);
  EXPECT_EQ(b.rate.min_rate, 1.0e-3);
  EXPECT_EQ(b.rate.min_strength_fraction, 0.05);
  EXPECT_EQ(b.rate_measure, mhdem::RateMeasure::bond_normal);
  EXPECT_EQ(b.rolling_length, mhdem::RollingLengthFactor::bond_width);
  EXPECT_EQ(b.friction, 0.5);
  EXPECT_EQ(b.max_width_ratio, 1.9);
  EXPECT_EQ(bits(b.residual_coefficient), bits(0.0));
  // Lumped fluid: the coupling interval defaults to 1 DEM step (docs/accuracy.md), the state
  // equation to sea water at 10 °C (§6.2); the grid keys are not used and keep their defaults.
  const mhdem::PoreFluid& f = s.fluid;
  EXPECT_EQ(f.mode, mhdem::FluidMode::lumped);
  EXPECT_EQ(f.pressure, 5.0e6);
  EXPECT_EQ(f.coupling_interval, 1);
  EXPECT_EQ(f.eos.salinity, 35.0);
  EXPECT_EQ(f.eos.temperature_C, 10.0);
  EXPECT_EQ(f.eos.reference_density, 1000.0);
  EXPECT_EQ(f.eos.reference_pressure, 10.0e6);
  EXPECT_EQ(f.grid.nx, 15);
  EXPECT_EQ(f.grid.ny, 30);
  EXPECT_EQ(f.grid.drained_pressure, 10.0e6);
  EXPECT_EQ(f.grid.gravity[0], 0.0); // no gravity effect: the fluid feels none
  EXPECT_EQ(f.grid.gravity[1], 0.0);
  EXPECT_EQ(s.gravity[0], 0.0); // unused without the effect
  EXPECT_EQ(s.gravity[1], -9.81);
  // activate_bonds defaults (§5.3–5.4) and the drainage of unset stages (§6.7, §7.1).
  ASSERT_EQ(s.stages.size(), 3u);
  const mhdem::BondActivation& a = s.stages[0].bonding;
  EXPECT_EQ(a.saturation, 0.25);
  EXPECT_EQ(a.threshold_saturation, 0.0);
  EXPECT_EQ(a.min_thickness_floor, 1.0e-5);
  EXPECT_EQ(a.max_gap, 0.0);
  EXPECT_EQ(s.stages[0].max_steps, 1000000);
  using D = mhdem::Stage::Drainage;
  EXPECT_EQ(s.stages[0].drainage, D::automatic);
  EXPECT_EQ(s.stages[1].drainage, D::drained);
  EXPECT_EQ(s.stages[2].drainage, D::undrained);
  fs::remove_all(dir);
}

TEST(SceneYaml, GridFluidDefaults) {
  const fs::path dir = scratch_dir();
  const Scene s = load_scene(write_file(dir / "grid.yaml", kGridDefaultsScene)).scene;
  const mhdem::PoreFluid& f = s.fluid;
  EXPECT_EQ(f.mode, mhdem::FluidMode::grid);
  EXPECT_EQ(f.pressure, 9.0e6);
  EXPECT_EQ(f.coupling_interval, 1); // grid mode: every DEM step (§6.7)
  EXPECT_EQ(f.grid.nx, 15);
  EXPECT_EQ(f.grid.ny, 30);
  EXPECT_EQ(f.grid.viscosity, 1.0e-3);
  EXPECT_EQ(f.grid.drag_porosity, mhdem::PorosityMode::equivalent3d);
  for (auto side : f.grid.sides) EXPECT_EQ(side, mhdem::SideCondition::no_flow);
  EXPECT_EQ(f.grid.drained_pressure, 9.0e6); // unset: the initial pore pressure
  EXPECT_EQ(s.gravity[0], 0.0);              // the gravity effect without a gravity block
  EXPECT_EQ(s.gravity[1], -9.81);
  EXPECT_EQ(f.grid.gravity[0], 0.0);
  EXPECT_EQ(f.grid.gravity[1], -9.81);
  EXPECT_FALSE(s.effects.bonds);
  ASSERT_EQ(s.stages.size(), 2u);
  EXPECT_EQ(s.stages[0].drainage, mhdem::Stage::Drainage::drained);
  EXPECT_EQ(s.stages[1].drainage, mhdem::Stage::Drainage::drained);
  fs::remove_all(dir);
}

TEST(SceneYaml, NoNewEffectsLeavesTheNewBlocksAtTheirDefaults) {
  const Scene s = load_scene(kMinimalScene).scene;
  EXPECT_FALSE(s.effects.bonds);
  EXPECT_FALSE(s.effects.pore_fluid);
  EXPECT_FALSE(s.effects.gravity);
  EXPECT_EQ(s.fluid.mode, mhdem::FluidMode::none);
  EXPECT_EQ(s.fluid.pressure, 10.0e6);
  EXPECT_EQ(s.fluid.coupling_interval, 0); // no fluid is simulated
  EXPECT_EQ(s.fluid.grid.gravity[0], 0.0);
  EXPECT_EQ(s.fluid.grid.gravity[1], 0.0);
  EXPECT_EQ(s.stages[0].drainage, mhdem::Stage::Drainage::automatic);
  // Mode none keeps the back pressure the bonds see.
  const fs::path dir = scratch_dir();
  const Scene b = load_scene(write_file(dir / "back.yaml", kBackPressureScene)).scene;
  EXPECT_TRUE(b.effects.bonds);
  EXPECT_EQ(b.fluid.mode, mhdem::FluidMode::none);
  EXPECT_EQ(b.fluid.pressure, 1.2e7);
  EXPECT_EQ(b.fluid.coupling_interval, 0);
  EXPECT_EQ(b.stages[0].kind, mhdem::StageKind::activate_bonds);
  fs::remove_all(dir);
}

TEST(SceneYaml, OverridesReachTheBondAndFluidKeys) {
  const fs::path dir = scratch_dir();
  const std::string bonded = write_file(dir / "bonded.yaml", kBondedScene);
  const std::string paper = write_file(dir / "paper.yaml", kPaperFormScene);
  // coupling_interval 0 is the mode's default.
  EXPECT_EQ(load_scene(paper, {"fluid.coupling_interval=0"}).scene.fluid.coupling_interval, 1);
  EXPECT_EQ(load_scene(bonded, {"fluid.coupling_interval=0"}).scene.fluid.coupling_interval, 1);
  // -0 is 0, stored as +0.
  EXPECT_EQ(bits(load_scene(paper, {"mh.residual_coefficient=-0"}).scene.mh.residual_coefficient),
            bits(0.0));
  const Scene t = load_scene(bonded, {"stages.bond.bonding.max_gap=0",
                                      "fluid.grid.sides.right=drained", "gravity.y=-1.5"})
                      .scene;
  EXPECT_EQ(t.stages[1].bonding.max_gap, 0.0);
  EXPECT_EQ(t.fluid.grid.sides[mhdem::kRight], mhdem::SideCondition::drained);
  EXPECT_EQ(t.gravity[1], -1.5);
  EXPECT_EQ(t.fluid.grid.gravity[1], -1.5);
  // Errors located at the file line of the key that became wrong, or at --set.
  EXPECT_EQ(config_error([&] { load_scene(bonded, {"stages.bond.bonding.saturation=0.04"}); }),
            bonded + ":38: stages.1.bonding.threshold_saturation: expected a number in [0, 0.04) "
                     "(below saturation), got 0.05");
  EXPECT_EQ(config_error([&] { load_scene(bonded, {"effects=[contacts, pore_fluid, gravity]"}); }),
            bonded + ":6: mh: expected the bonds effect to be declared, got no such effect");
  EXPECT_EQ(config_error([&] { load_scene(bonded, {"effects=[contacts, bonds, pore_fluid]"}); }),
            bonded + ":5: gravity: expected the gravity effect to be declared, got no such effect");
  EXPECT_EQ(config_error([&] { load_scene(bonded, {"fluid.mode=lumped"}); }),
            bonded + ":25: fluid.grid: expected no grid with mode lumped (it applies to mode "
                     "grid), got a mapping");
  EXPECT_EQ(config_error([&] { load_scene(bonded, {"mh.strength.form=paper_form"}); }),
            bonded + ":14: mh.strength.linear: expected no linear with form paper_form (it "
                     "applies to form linear), got a mapping");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"fluid.mode=none"}); }),
            "--set:0: fluid.mode: expected lumped or grid with the pore_fluid effect, got 'none'");
  EXPECT_EQ(
      config_error([&] { load_scene(paper, {"stages.bond={name: bond, end: {duration: 0.1}}"}); }),
      paper + ":4: effects: expected an activate_bonds stage to create the bonds, got no "
              "activate_bonds stage");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"stages.bond.end={min_duration: 0.1}"}); }),
            "--set:0: stages.0.end.min_duration: expected no min_duration for an activate_bonds "
            "stage (it is instantaneous: it has no end criteria), got '0.1'");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"stages.bond.wall_velocity={top: -0.1}"}); }),
            "--set:0: stages.0.wall_velocity: expected no wall_velocity for an activate_bonds "
            "stage (it applies to move_walls), got a mapping");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"stages.bond.strain_rate=1.0e-4"}); }),
            "--set:0: stages.0.strain_rate: expected no strain_rate for an activate_bonds stage "
            "(it applies to monotonic and cyclic), got '1.0e-4'");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"fluid.grid={}"}); }),
            "--set:0: fluid.grid: expected no grid with mode lumped (it applies to mode grid), got "
            "a mapping");
  EXPECT_EQ(config_error([&] { load_scene(paper, {"fluid.coupling_interval=2.5"}); }),
            "--set:0: fluid.coupling_interval: expected an integer, got '2.5'");
  // An empty end block on activate_bonds is no criterion: accepted.
  EXPECT_EQ(load_scene(paper, {"stages.bond.end={}"}).scene.stages[0].kind,
            mhdem::StageKind::activate_bonds);
  fs::remove_all(dir);
}

TEST(SceneYaml, BondAndFluidErrorMessagesAreExact) {
  const std::string bad = kTestDir + "/bad_scenes/";
  const auto error = [&](const std::string& name) {
    return config_error([&] { load_scene(bad + name); });
  };
  const auto expect = [&](const std::string& name, const std::string& rest) {
    EXPECT_EQ(error(name), bad + name + ":" + rest);
  };
  expect("gravity_without_effect.yaml",
         "6: gravity: expected the gravity effect to be declared, got no such effect");
  expect("gravity_missing_y.yaml",
         "6: gravity.y: expected a value (the key is required), got nothing");
  expect("mh_without_bonds.yaml",
         "6: mh: expected the bonds effect to be declared, got no such effect");
  expect("mh_temperature_zero.yaml", "7: mh.temperature: expected a number > 0 [K], got 0");
  expect("mh_residual_coefficient.yaml",
         "8: mh.residual_coefficient: expected 0 (no residual bond strength is modelled: "
         "physics.md §1.6 gives no value), got 0.2");
  expect("mh_paper_form_with_linear.yaml",
         "9: mh.strength.paper_form: expected no paper_form with form linear (it applies to form "
         "paper_form), got a mapping");
  expect("mh_linear_with_paper_form.yaml",
         "9: mh.strength.linear: expected no linear with form paper_form (it applies to form "
         "linear), got a mapping");
  expect("mh_max_width_ratio_two.yaml",
         "6: mh.max_width_ratio: expected a number in (0, 2), got 2");
  expect("mh_unknown_rate_measure.yaml",
         "7: mh.rate.measure: expected one of: bond_normal, bond_equivalent, macroscopic_axial, "
         "got 'axial'");
  expect("mh_min_strength_fraction_above_one.yaml",
         "8: mh.rate.min_strength_fraction: expected a number in [0, 1], got 1.5");
  expect("mh_negative_k_sigma.yaml",
         "7: mh.strength.linear.k_sigma: expected a number >= 0 (N_phi = 1 + k_sigma >= 1), got "
         "-0.1");
  expect("bonds_without_activate_stage.yaml",
         "5: effects: expected an activate_bonds stage to create the bonds, got no "
         "activate_bonds stage");
  expect("activate_bonds_twice.yaml",
         "9: stages.2.kind: expected activate_bonds at most once (stages.1 creates the bonds "
         "already), got activate_bonds");
  expect("activate_bonds_with_end.yaml",
         "10: stages.1.end.duration: expected no duration for an activate_bonds stage (it is "
         "instantaneous: it has no end criteria), got '0.1'");
  expect("activate_bonds_with_stress.yaml",
         "8: stages.1.stress: expected no stress for an activate_bonds stage (it applies to "
         "consolidate, monotonic, cyclic and hold), got '2.0e5'");
  expect("bonding_on_relax.yaml",
         "7: stages.0.bonding: expected no bonding for a relax stage (it applies to "
         "activate_bonds), got a mapping");
  expect("bonding_saturation_one.yaml",
         "10: stages.1.bonding.saturation: expected a number in (0, 1), got 1");
  expect("bonding_threshold_above_saturation.yaml",
         "12: stages.1.bonding.threshold_saturation: expected a number in [0, 0.2) (below "
         "saturation), got 0.2");
  expect("bonding_negative_gap.yaml",
         "10: stages.1.bonding.max_gap: expected a number >= 0 [m], got -1.0e-4");
  expect("fluid_lumped_without_pore_fluid.yaml",
         "6: fluid.mode: expected the pore_fluid effect to be declared (mode lumped simulates the "
         "fluid), got no such effect");
  expect("pore_fluid_without_fluid.yaml",
         "5: effects: expected a fluid block with mode lumped or grid for the pore_fluid effect, "
         "got no fluid block");
  expect("pore_fluid_with_mode_none.yaml",
         "7: fluid.mode: expected lumped or grid with the pore_fluid effect, got 'none'");
  expect("fluid_grid_with_lumped.yaml",
         "8: fluid.grid: expected no grid with mode lumped (it applies to mode grid), got a "
         "mapping");
  expect("fluid_eos_with_mode_none.yaml",
         "8: fluid.eos: expected no eos with mode none (no fluid is simulated; it applies to "
         "modes lumped and grid), got a mapping");
  expect("fluid_pressure_zero.yaml", "5: fluid.pressure: expected a number > 0 [Pa], got 0");
  expect("fluid_coupling_interval_negative.yaml",
         "6: fluid.coupling_interval: expected an integer >= 1 [DEM steps], or 0 for the default "
         "of the mode, got -1");
  expect("fluid_salinity_1000.yaml",
         "9: fluid.eos.salinity: expected a number in [0, 1000) [per mille], got 1000");
  expect("fluid_temperature_minus_30.yaml",
         "8: fluid.eos.temperature_C: expected a number in (-30, 100) [degrees C], got -30");
  expect("fluid_grid_cells_zero.yaml",
         "9: fluid.grid.cells.x: expected an integer in [1, 10000], got 0");
  expect("fluid_unknown_side.yaml",
         "9: fluid.grid.sides.top: expected one of: no_flow, drained, got 'open'");
  expect("fluid_unknown_drag_porosity.yaml",
         "8: fluid.grid.drag_porosity: expected one of: raw2d, equivalent3d, got '3d'");
  expect("drainage_without_pore_fluid.yaml",
         "6: stages.0.drainage: expected the pore_fluid effect to be declared, got no such "
         "effect");
  expect("drainage_on_generate.yaml",
         "7: stages.0.drainage: expected no drainage for a generate stage (it applies to "
         "move_walls, relax, consolidate, monotonic, cyclic and hold), got 'undrained'");
  expect("drainage_unknown.yaml",
         "12: stages.1.drainage: expected one of: drained, undrained, got 'partial'");
}

TEST(SceneYaml, RoundTripBondAndFluidScenes) {
  const fs::path dir = scratch_dir();
  const Scene bonded = load_scene(write_file(dir / "bonded.yaml", kBondedScene)).scene;
  expect_round_trip(bonded, dir);
  expect_round_trip(load_scene(write_file(dir / "paper.yaml", kPaperFormScene)).scene, dir);
  expect_round_trip(load_scene(write_file(dir / "back.yaml", kBackPressureScene)).scene, dir);
  expect_round_trip(load_scene(write_file(dir / "grid.yaml", kGridDefaultsScene)).scene, dir);
  // Awkward doubles in the new fields (the fluid gravity is derived from the scene's).
  Scene t = bonded;
  t.gravity = {-0.0, -1.0 / 3.0};
  t.fluid.grid.gravity = t.gravity;
  t.mh.temperature = 0.1 + 0.2;
  t.mh.linear_strength.k_t = -1.0 / 7.0;
  t.mh.rate.min_rate = 5e-324;
  t.fluid.pressure = 6.02214076e23;
  t.fluid.eos.temperature_C = -29.999999999999996;
  t.fluid.grid.drained_pressure = 2.0 / 3.0;
  t.stages[1].bonding.saturation = 0.30000000000000004;
  t.stages[1].bonding.max_gap = 1.0e-4 / 3.0; // below half the skin (a config rule)
  expect_round_trip(t, dir);
  fs::remove_all(dir);
}

TEST(SceneYaml, EmittedTextHasTheBlocksThatApply) {
  const fs::path dir = scratch_dir();
  const auto emitted = [&](const char* text) {
    return mhdem::io::emit_resolved_yaml(load_scene(write_file(dir / "s.yaml", text)).scene);
  };
  const std::string bonded = emitted(kBondedScene);
  EXPECT_NE(bonded.find("effects: [contacts, bonds, pore_fluid, gravity]"), std::string::npos)
      << bonded;
  EXPECT_NE(bonded.find("\ngravity: {x: 0.5, y: -9.8}"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("\nmh:"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("form: linear"), std::string::npos) << bonded;
  EXPECT_EQ(bonded.find("paper_form"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("residual_coefficient: 0\n"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("\n  mode: grid"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("\n  grid:"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("cells: {x: 10, y: 20}"), std::string::npos) << bonded;
  EXPECT_NE(bonded.find("bonding: {saturation: 0.3, threshold_saturation: 0.05, "
                        "min_thickness_floor: 2e-05, max_gap: 1e-04}"),
            std::string::npos)
      << bonded;
  EXPECT_EQ(count_of(bonded, "drainage: undrained"), 1u) << bonded;
  EXPECT_EQ(count_of(bonded, "drainage: drained"), 2u) << bonded;
  EXPECT_EQ(count_of(bonded, "\n    end:"), 3u) << bonded; // not on the activate_bonds stage
  EXPECT_EQ(bonded.find("nan"), std::string::npos) << bonded;

  const std::string paper = emitted(kPaperFormScene);
  EXPECT_NE(paper.find("form: paper_form"), std::string::npos) << paper;
  EXPECT_NE(paper.find("paper_form: {a1: 0.3, a2: -2, a3: 150, a4: -100, temperature: "
                       "kelvin_over_273K}"),
            std::string::npos)
      << paper;
  EXPECT_EQ(paper.find("linear:"), std::string::npos) << paper;
  EXPECT_NE(paper.find("coupling_interval: 1\n"), std::string::npos) << paper;
  EXPECT_NE(paper.find("eos: {salinity: 35, temperature_C: 10, reference_density: 1000, "
                       "reference_pressure: 1e+07}"),
            std::string::npos)
      << paper;
  EXPECT_EQ(paper.find("grid"), std::string::npos) << paper;
  EXPECT_EQ(paper.find("gravity"), std::string::npos) << paper;
  EXPECT_EQ(count_of(paper, "drainage:"), 2u) << paper; // not on the activate_bonds stage

  // Without the new effects: a fluid block with mode none and the back pressure, nothing else.
  const std::string minimal = mhdem::io::emit_resolved_yaml(load_scene(kMinimalScene).scene);
  EXPECT_NE(minimal.find("fluid:\n  mode: none\n  pressure: 1e+07\n"), std::string::npos)
      << minimal;
  EXPECT_EQ(minimal.find("mh:"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("gravity"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("eos"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("coupling_interval"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("drainage"), std::string::npos) << minimal;
  EXPECT_EQ(minimal.find("bonding"), std::string::npos) << minimal;
  fs::remove_all(dir);
}
