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
  EXPECT_EQ(a.time_step.automatic, b.time_step.automatic);
  MHDEM_EXPECT_SAME_DOUBLE(time_step.safety);
  MHDEM_EXPECT_SAME_DOUBLE(time_step.fixed);
  MHDEM_EXPECT_SAME_DOUBLE(neighbour.skin);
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
    EXPECT_EQ(a.stages[i].max_steps, b.stages[i].max_steps);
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
  EXPECT_EQ(config_error([] { load_scene(kMinimalScene, {"effects=[contacts, gravity]"}); }),
            "--set:0: effects.1: expected one of: contacts, rolling_resistance, viscous_damping, "
            "got 'gravity'");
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

TEST(SceneYaml, AtLeastFourteenBadScenes) {
  EXPECT_GE(bad_scenes().size(), 14u);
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
  s.stages[1].name = "~";
  expect_round_trip(s, dir);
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
