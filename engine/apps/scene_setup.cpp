#include "scene_setup.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/particle_checks.hpp"
#include "core/particle_generator.hpp"
#include "io/hdf5_reader.hpp"
#include "io/particle_csv.hpp"
#include "mhdem/errors.hpp"

namespace mhdem::app {

namespace {

InitialParticles obtain_particles(const io::LoadedScene& loaded) {
  const Scene& s = loaded.scene;
  switch (s.particles.kind) {
  case ParticleSourceKind::csv:
    return io::read_particle_csv(s.particles.file);
  case ParticleSourceKind::snapshot:
    return io::read_snapshot_particles(s.particles.file, s.particles.snapshot);
  case ParticleSourceKind::generate:
    try {
      return generate_particles(s.particles, s.box, s.seed);
    } catch (const std::runtime_error& e) {
      loaded.fail("particles.count", "disks that fit the walls", e.what());
    }
  }
  throw std::logic_error("unknown particle source");
}

std::string describe(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// A cyclic amplitude given as a fraction of q_f may take q_f from an earlier monotonic result.
void resolve_peak_strengths(io::LoadedScene& loaded) {
  for (Stage& st : loaded.scene.stages)
    if (st.kind == StageKind::cyclic && st.amplitude == CyclicAmplitude::fraction_of_qf &&
        std::isnan(st.q_f))
      st.q_f = io::read_summary(st.q_f_from, "q_f");
}

} // namespace

PreparedRun prepare_run(const std::string& scene_path, const std::vector<std::string>& overrides) {
  PreparedRun run;
  run.loaded = io::load_scene(scene_path, overrides);
  run.particles = obtain_particles(run.loaded);
  const std::string problem = check_particles(run.particles, run.loaded.scene.box);
  if (!problem.empty()) {
    const auto comma = problem.find(", got ");
    run.loaded.fail("particles", problem.substr(9, comma - 9), problem.substr(comma + 6));
  }
  Scene& scene = run.loaded.scene;
  resolve_peak_strengths(run.loaded);
  run.simulation = std::make_unique<Simulation>(scene, run.particles);
  scene.neighbour.skin = run.simulation->skin();
  if (!scene.time_step.automatic) {
    // A requested step beyond the stable limit of a single spring (2 sqrt(m/k)) cannot be run.
    const double limit = 2.0 * run.simulation->characteristic_time();
    if (scene.time_step.fixed > limit)
      run.loaded.fail("time_step.value", "at most the stable limit " + describe(limit) + " s",
                      describe(scene.time_step.fixed));
  }
  run.resolved_yaml = io::emit_resolved_yaml(scene);
  return run;
}

} // namespace mhdem::app
