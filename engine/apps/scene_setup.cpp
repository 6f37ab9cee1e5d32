#include "scene_setup.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/particle_checks.hpp"
#include "core/particle_generator.hpp"
#include "io/hdf5_reader.hpp"
#include "io/particle_csv.hpp"
#include "mhdem/errors.hpp"
#include "protocol/stable_step.hpp"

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
  o.precision(6);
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
  // A bond must stay in the neighbour list (its pair carries the particle part and, once broken,
  // the mu^b flag): a conflict of two scene values, known once the skin is resolved.
  for (std::size_t k = 0; k < scene.stages.size(); ++k) {
    const Stage& st = scene.stages[k];
    if (st.kind == StageKind::activate_bonds && st.bonding.max_gap >= 0.5 * scene.neighbour.skin)
      run.loaded.fail("stages." + std::to_string(k) + ".bonding.max_gap",
                      "a gap below half the neighbour skin (< " +
                          describe(0.5 * scene.neighbour.skin) +
                          " m; raise neighbour.skin or lower max_gap)",
                      describe(st.bonding.max_gap));
  }
  // A step beyond the stable limit of velocity Verlet, 2 / omega_max of the springs acting now
  // (protocol::stable_step_limit), cannot be run; bonds are checked again at their activation.
  const double limit = protocol::stable_step_limit(scene, *run.simulation);
  if (!scene.time_step.automatic && scene.time_step.fixed > limit)
    run.loaded.fail("time_step.value",
                    "<= " + describe(limit) +
                        " s (the stable limit 2/omega_max of velocity Verlet)",
                    describe(scene.time_step.fixed));
  if (scene.time_step.automatic && run.simulation->time_step() > limit)
    run.loaded.fail("time_step.safety",
                    "<= " + describe(scene.time_step.safety * limit / run.simulation->time_step()) +
                        " (the automatic step " + describe(run.simulation->time_step()) +
                        " s would exceed the stable limit 2/omega_max = " + describe(limit) + " s)",
                    describe(scene.time_step.safety));
  // The dashpots lower the limit of a single contact's modes below 2/omega (the slip mode of two
  // touching disks first, which the automatic step's t_c underrates): a scene-wide bound.
  const protocol::ContactModeLimit modes = protocol::contact_mode_limit(scene, *run.simulation);
  const bool dashpots = run.simulation->contact_parameters().damping_ratio > 0.0;
  const std::string local = "local damping " + describe(modes.local_damping);
  const std::string with_what = dashpots && modes.local_damping > 0.0 ? "its dashpots and " + local
                                : dashpots                            ? "its dashpots"
                                : modes.local_damping > 0.0           ? local
                                                                      : "its springs";
  if (!scene.time_step.automatic && scene.time_step.fixed > modes.step)
    run.loaded.fail("time_step.value",
                    "<= " + describe(modes.step) +
                        " s (the stable step of velocity Verlet for the " + modes.step_mode +
                        " of radius " + describe(modes.radius) + " m with " + with_what +
                        ", docs/robustness.md)",
                    describe(scene.time_step.fixed));
  if (scene.time_step.automatic && scene.time_step.safety > modes.safety)
    run.loaded.fail("time_step.safety",
                    "<= " + describe(modes.safety) + " (above it the " + modes.safety_mode +
                        " is unstable under velocity Verlet with " + with_what +
                        ", docs/robustness.md)",
                    describe(scene.time_step.safety));
  run.resolved_yaml = io::emit_resolved_yaml(scene);
  Scene without_interval = scene;
  without_interval.outputs.checkpoint_every = 0;
  run.resume_config = io::emit_resolved_yaml(without_interval);
  return run;
}

} // namespace mhdem::app
