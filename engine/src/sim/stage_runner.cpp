#include "sim/stage_runner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mhdem/errors.hpp"

namespace mhdem {

namespace {

constexpr std::int64_t kCheckEvery = 50; // steps between end-criterion checks

struct Recorder {
  Simulation& sim;
  ResultSink& sink;
  int stage_index = 0;

  void series_row() {
    const Walls& w = sim.walls;
    const double lz = sim.thickness();
    const double sxx = (w.force[kLeft] + w.force[kRight]) / (2.0 * w.height() * lz);
    const double syy = (w.force[kBottom] + w.force[kTop]) / (2.0 * w.width() * lz);
    const auto contacts = static_cast<double>(sim.contact_count());
    const auto n = static_cast<double>(sim.particles.size());
    sink.append_series({sim.time,
                        static_cast<double>(sim.step_count),
                        static_cast<double>(stage_index),
                        sim.time_step(),
                        w.position[kLeft],
                        w.position[kRight],
                        w.position[kBottom],
                        w.position[kTop],
                        w.force[kLeft],
                        w.force[kRight],
                        w.force[kBottom],
                        w.force[kTop],
                        sxx,
                        syy,
                        sim.kinetic_energy(),
                        sim.elastic_energy(),
                        contacts,
                        static_cast<double>(sim.wall_contact_count()),
                        2.0 * contacts / n,
                        sim.porosity(),
                        sim.unbalanced_force_ratio(),
                        static_cast<double>(sim.rebuild_count)});
  }
};

void check_finite(const Simulation& sim, const std::string& stage) {
  const ParticleSet& p = sim.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) ||
        !std::isfinite(p.vy[i]) || !std::isfinite(p.omega[i]))
      throw RunError("stage '" + stage + "': disk " + std::to_string(p.id[i]) +
                     " has a non-finite state at step " + std::to_string(sim.step_count) +
                     " (time step too large for the stiffness?)");
}

bool duration_reached(const Stage& st, const Simulation& sim, double elapsed) {
  return !std::isnan(st.end.duration) && elapsed >= st.end.duration - 0.5 * sim.time_step();
}

// The state-based end criterion met now, or "" if none (O(N): checked every kCheckEvery steps).
std::string state_end_reason(const Stage& st, const Simulation& sim, double elapsed) {
  const StageEnd& e = st.end;
  if (elapsed < e.min_duration) return "";
  if (!std::isnan(e.porosity) && sim.porosity() <= e.porosity) return "porosity";
  if (!std::isnan(e.unbalanced_force_ratio) &&
      sim.unbalanced_force_ratio() <= e.unbalanced_force_ratio)
    return "unbalanced force ratio";
  return "";
}

double progress_fraction(const Stage& st, const Simulation& sim, double elapsed, double porosity0,
                         std::int64_t steps) {
  double f = static_cast<double>(steps) / static_cast<double>(st.max_steps);
  if (!std::isnan(st.end.duration)) f = std::max(f, elapsed / st.end.duration);
  if (!std::isnan(st.end.porosity) && porosity0 > st.end.porosity)
    f = std::max(f, (porosity0 - sim.porosity()) / (porosity0 - st.end.porosity));
  return std::clamp(f, 0.0, 1.0);
}

} // namespace

std::vector<SeriesChannel> series_channels() {
  return {
      {"time", "s", "simulated time"},
      {"step", "1", "step number"},
      {"stage", "1", "index of the running stage in the scene's stage list"},
      {"time_step", "s", "time step"},
      {"wall_left", "m", "x of the left wall"},
      {"wall_right", "m", "x of the right wall"},
      {"wall_bottom", "m", "y of the bottom wall"},
      {"wall_top", "m", "y of the top wall"},
      {"force_left", "N", "normal force of the disks on the left wall (per thickness L_z)"},
      {"force_right", "N", "normal force of the disks on the right wall"},
      {"force_bottom", "N", "normal force of the disks on the bottom wall"},
      {"force_top", "N", "normal force of the disks on the top wall"},
      {"stress_xx", "Pa", "(F_left + F_right) / (2 H L_z), compression +"},
      {"stress_yy", "Pa", "(F_bottom + F_top) / (2 W L_z), compression +"},
      {"kinetic_energy", "J", "translational + rotational kinetic energy"},
      {"elastic_energy", "J", "recoverable energy in contact and wall springs"},
      {"contacts", "1", "disk-disk contacts carrying force"},
      {"wall_contacts", "1", "disk-wall contacts carrying force"},
      {"coordination", "1", "2 x contacts / disks"},
      {"porosity", "1", "1 - solid area / wall box area"},
      {"unbalanced_force_ratio", "1", "mean |net force| / mean |contact force|"},
      {"neighbour_rebuilds", "1", "neighbour-list rebuilds so far"},
  };
}

void run_stages(const Scene& scene, Simulation& sim, ResultSink& sink, Progress& progress) {
  Recorder rec{sim, sink};
  const Outputs& out = scene.outputs;
  if (out.snapshot_at_start) sink.write_snapshot(sim.snapshot("start", ""));
  rec.series_row();
  const int count = static_cast<int>(scene.stages.size());
  for (int s = 0; s < count; ++s) {
    const Stage& st = scene.stages[static_cast<std::size_t>(s)];
    rec.stage_index = s;
    sim.walls.velocity =
        st.kind == StageKind::move_walls ? st.wall_velocity : std::array<double, kWallCount>{};
    sim.set_local_damping(st.local_damping);
    sim.set_friction(std::isnan(st.friction) ? scene.particle.friction : st.friction);
    if (scene.time_step.automatic) sim.refresh_automatic_time_step();
    progress.begin_stage(st.name, s, count);
    const double t0 = sim.time, porosity0 = sim.porosity();
    std::string reason;
    std::int64_t steps = 0;
    while (reason.empty()) {
      if (steps >= st.max_steps) {
        std::ostringstream msg;
        msg << "stage '" << st.name << "' reached max_steps = " << st.max_steps
            << " without meeting its end criterion (time " << sim.time - t0 << " s, porosity "
            << sim.porosity() << ", unbalanced force ratio " << sim.unbalanced_force_ratio() << ")";
        throw RunError(msg.str());
      }
      sim.step();
      ++steps;
      if (sim.step_count % out.series_every == 0) rec.series_row();
      if (out.snapshot_every > 0 && sim.step_count % out.snapshot_every == 0)
        sink.write_snapshot(sim.snapshot("periodic", st.name));
      if (duration_reached(st, sim, sim.time - t0)) reason = "duration";
      if (steps % kCheckEvery == 0) {
        check_finite(sim, st.name);
        if (reason.empty()) reason = state_end_reason(st, sim, sim.time - t0);
        progress.update(steps, sim.time,
                        progress_fraction(st, sim, sim.time - t0, porosity0, steps));
      }
    }
    sim.walls.velocity = {};
    if (sim.step_count % out.series_every != 0) rec.series_row();
    if (out.snapshot_at_stage_end) sink.write_snapshot(sim.snapshot("end", st.name));
    sink.set_summary("stage_" + std::to_string(s) + "_steps", static_cast<double>(steps));
    progress.end_stage(reason);
  }
  sink.set_summary("steps", static_cast<double>(sim.step_count));
  sink.set_summary("time", sim.time);
  sink.set_summary("final_porosity", sim.porosity());
}

} // namespace mhdem
