#include "sim/stage_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "measure/bond_rates.hpp"
#include "measure/contact_stress.hpp"
#include "measure/cycle_energy.hpp"
#include "measure/loops.hpp"
#include "measure/recorders.hpp"
#include "mhdem/errors.hpp"
#include "protocol/bond_activation.hpp"
#include "protocol/ucm_generator.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/cyclic_progress.hpp"

namespace mhdem {

namespace {

constexpr std::int64_t kCheckEvery = 50; // steps between O(N) end-criterion checks

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

// Macroscopic state from the walls (physics.md §8): total stresses, and the effective ones
// sigma' = sigma - p (p = 0 without the pore_fluid effect: the walls then carry sigma' alone).
struct WallState {
  double sxx = 0, syy = 0;  // total
  double pore_pressure = 0; // the part of sxx, syy carried by the fluid
  double q() const { return syy - sxx; }
  double p() const { return 0.5 * (sxx + syy) - pore_pressure; } // mean effective stress
  double sxx_eff() const { return sxx - pore_pressure; }
  double syy_eff() const { return syy - pore_pressure; }
};

// (max + min)/2 of the values added (measure::MidRange, with its state open to checkpoints).
struct MidRangeState {
  double lo = INFINITY, hi = -INFINITY;
  bool any = false;
  void add(double v) {
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
    any = true;
  }
  double value() const { return any ? 0.5 * (lo + hi) : NAN; }
  bool empty() const { return !any; }
};

WallState wall_state(const Simulation& sim) {
  return {0.5 * (sim.wall_stress(kLeft) + sim.wall_stress(kRight)),
          0.5 * (sim.wall_stress(kBottom) + sim.wall_stress(kTop)), sim.wall_pore_pressure()};
}

class Runner {
public:
  Runner(const Scene& scene, Simulation& sim, ResultSink& sink, Progress& progress,
         const CheckpointControl& checkpoints)
      : scene_(scene)
      , sim_(sim)
      , sink_(sink)
      , progress_(progress)
      , checkpoints_(checkpoints)
      , timings_(sim.timings)
      , recorders_(scene.outputs) {
    set_strain_reference();
    const std::vector<SeriesChannel> channels = series_channels(scene);
    for (std::size_t c = 0; c < channels.size(); ++c)
      if (channels[c].name == "bond_normal_strain_rate") rate_channel_ = c;
    time_taken_.assign(scene.outputs.snapshot_at_times.size(), false);
  }

  std::int64_t recorder_invocations() const {
    return recorder_invocations_before_ + recorders_.invocations();
  }

  void run() {
    bool resuming = checkpoints_.resume != nullptr;
    if (resuming) {
      restore(*checkpoints_.resume);
      timings_.lap(StepPhase::control);
    } else {
      if (scene_.outputs.snapshot_at_start) write_snapshot("start", "");
      series_row();
      stage_index_ = 0;
    }
    for (; stage_index_ < static_cast<int>(scene_.stages.size()); ++stage_index_) {
      run_stage(scene_.stages[static_cast<std::size_t>(stage_index_)], resuming);
      resuming = false;
    }
    sink_.set_summary("steps", static_cast<double>(sim_.step_count));
    sink_.set_summary("time", sim_.time);
    sink_.set_summary("final_porosity", sim_.porosity());
    if (scene_.effects.bonds) write_bond_breaks();
    write_conditions();
    timings_.lap(StepPhase::output);
  }

private:
  // ---- per-stage set-up -----------------------------------------------------------------------
  void configure(const Stage& st) {
    sim_.servo.active = {};
    sim_.servo.integral_active = {};
    sim_.servo.integral_velocity = {};
    sim_.walls.velocity = {};
    sim_.set_local_damping(st.local_damping);
    sim_.set_friction(std::isnan(st.friction) ? scene_.particle.friction : st.friction);
    if (scene_.time_step.automatic) sim_.refresh_automatic_time_step();
    simulated_rate_ = 0.0;
    direction_ = 1.0;
    const bool loading = st.kind == StageKind::monotonic || st.kind == StageKind::cyclic;
    sim_.set_bond_rate_scale(loading ? st.time_scale : 1.0, loading ? st.strain_rate : 0.0);
    // Drainage (physics.md §6.7, §7.1): drained holds p0; cyclic stages are undrained unless
    // the stage says otherwise.
    const bool drained =
        st.drainage == Stage::Drainage::drained ||
        (st.drainage == Stage::Drainage::automatic && st.kind != StageKind::cyclic);
    sim_.set_drained(drained);
    switch (st.kind) {
    case StageKind::move_walls:
      sim_.walls.velocity = st.wall_velocity;
      break;
    case StageKind::consolidate:
      servo_all(st.stress);
      break;
    case StageKind::hold:
      if (!std::isnan(st.stress)) servo_all(st.stress);
      break;
    case StageKind::monotonic:
    case StageKind::cyclic:
      begin_shear(st);
      break;
    default:
      break;
    }
  }

  // `stress` is the effective stress of a drained state; the walls servo the total stress
  // stress + p0 (p0 = 0 without pore fluid). In an undrained stage the same total target holds,
  // and the fluid takes its share.
  void servo_all(double stress) {
    const double total = stress + sim_.back_pressure_offset();
    sim_.servo.active = {true, true, true, true};
    sim_.servo.target = {total, total, total, total};
  }

  void begin_shear(const Stage& st) {
    set_strain_reference();
    const WallState ws = wall_state(sim_);
    const double lateral =
        std::isnan(st.stress) ? ws.sxx : st.stress + sim_.back_pressure_offset(); // total
    sim_.servo.active = {true, true, false, false};
    sim_.servo.integral_active = {true, true, false, false};
    sim_.servo.target = {lateral, lateral, 0.0, 0.0};
    confining_ = lateral - sim_.back_pressure_offset(); // sigma'_3, for the stress ratio
    simulated_rate_ = st.strain_rate * st.time_scale;
    p0_ = ws.p();
    peak_q_ = -INFINITY;
    q_f_ = NAN;
    q_at_5_percent_ = NAN;
    if (p0_ > 0.0) {
      const double inertial = inertial_number();
      if (inertial > st.inertial_error)
        throw RunError("stage '" + st.name + "': inertial number " + fmt(inertial) +
                       " exceeds inertial_error = " + fmt(st.inertial_error) +
                       " (lower time_scale or strain_rate)");
      if (inertial > st.inertial_warning)
        std::fprintf(stderr, "mhdem: warning: stage '%s': inertial number %.3g exceeds %.3g\n",
                     st.name.c_str(), inertial, st.inertial_warning);
    }
    ++shear_stages_;
    strain_taken_.assign(scene_.outputs.snapshot_at_strains.size(), false);
    rate_normal_ = MidRangeState();
    rate_shear_ = MidRangeState();
    if (st.kind == StageKind::cyclic) {
      q_cyc_ = cyclic_amplitude(st);
      loop_time_.clear();
      loop_q_.clear();
      loop_eps_.clear();
      boundaries_.clear();
      energy_at_boundaries_.clear();
      cycle_eps_min_ = cycle_eps_max_ = 0.0;
      ++cyclic_stages_;
      moment_suffix_ = cyclic_stages_ == 1 ? "" : "@" + st.name;
      moment_b_taken_ = false;
      plus_previous_.reset();
      plus_last_.reset();
      if (scene_.outputs.moments) write_snapshot("O" + moment_suffix_, st.name);
    }
    drive_axial_walls();
  }

  double cyclic_amplitude(const Stage& st) const {
    switch (st.amplitude) {
    case CyclicAmplitude::value:
      return st.q_cyc;
    case CyclicAmplitude::fraction_of_qf:
      return st.q_cyc_fraction * st.q_f; // q_f_from is resolved into q_f before the run
    case CyclicAmplitude::stress_ratio:
      return 2.0 * st.stress_ratio * confining_;
    }
    return NAN;
  }

  double inertial_number() const {
    const double p = wall_state(sim_).p();
    return p > 0.0 ? simulated_rate_ * sim_.mean_diameter() * std::sqrt(sim_.density() / p) : 0.0;
  }

  void drive_axial_walls() {
    const double v = direction_ * simulated_rate_ * 0.5 * sim_.walls.height();
    sim_.walls.velocity[kBottom] = v;
    sim_.walls.velocity[kTop] = -v;
  }

  // ---- per-step checks -------------------------------------------------------------------------
  // The end reason met after this step, or "".
  std::string after_step(const Stage& st, std::int64_t steps, double elapsed) {
    std::string reason;
    if (!std::isnan(st.end.duration) && elapsed >= st.end.duration - 0.5 * sim_.time_step())
      reason = "duration";
    if (st.kind == StageKind::monotonic) reason = monotonic_step(st, reason);
    if (st.kind == StageKind::cyclic) reason = cyclic_step(st, reason);
    if (steps % kCheckEvery == 0 && reason.empty()) reason = periodic_check(st, elapsed);
    return reason;
  }

  std::string monotonic_step(const Stage& st, std::string reason) {
    drive_axial_walls();
    const double q = wall_state(sim_).q(), eps = axial_strain();
    if (q > peak_q_) { // a new maximum: an earlier "peak" was not the peak
      peak_q_ = q;
      peak_strain_ = eps;
      q_f_ = NAN;
    }
    if (std::isnan(q_at_5_percent_) && eps >= 0.05) q_at_5_percent_ = q;
    // A peak: q has fallen 10 % below the maximum over at least 1 % more strain (so a wobble
    // at the start of loading does not count).
    if (std::isnan(q_f_) && peak_q_ > 0.0 && q < 0.9 * peak_q_ && eps > peak_strain_ + 0.01)
      q_f_ = peak_q_;
    if (reason.empty() && !std::isnan(st.end.axial_strain) && eps >= st.end.axial_strain)
      reason = "axial strain";
    if (reason.empty() && st.end.past_peak && !std::isnan(q_f_)) reason = "past the peak";
    return reason;
  }

  std::string cyclic_step(const Stage& st, std::string reason) {
    const WallState ws = wall_state(sim_);
    const double q = ws.q(), eps = axial_strain();
    cycle_eps_min_ = std::min(cycle_eps_min_, eps);
    cycle_eps_max_ = std::max(cycle_eps_max_, eps);
    if (direction_ > 0.0 && q >= q_cyc_) {
      direction_ = -1.0; // reversal at +q_cyc: a cycle boundary
      add_loop_sample(q, eps);
      boundaries_.push_back(sim_.time);
      if (scene_.outputs.record.energy)
        energy_at_boundaries_.push_back(
            {sim_.energy, sim_.kinetic_energy() + sim_.elastic_energy()});
      cycle_eps_min_ = cycle_eps_max_ = eps;
      if (scene_.outputs.moments) plus_reversal(st);
    } else if (direction_ < 0.0 && q <= -q_cyc_) {
      direction_ = 1.0;
      add_loop_sample(q, eps);
      if (scene_.outputs.moments && !moment_b_taken_) {
        moment_b_taken_ = true;
        write_snapshot("B" + moment_suffix_, st.name);
      }
    }
    drive_axial_walls();
    const int complete = std::max(0, static_cast<int>(boundaries_.size()) - 1);
    if (reason.empty() && st.end.cycles > 0 && complete >= st.end.cycles) reason = "cycles";
    if (reason.empty() && st.end.liquefaction) {
      if (cycle_eps_max_ - cycle_eps_min_ >= st.liquefaction_strain) {
        reason = "liquefaction (double-amplitude strain)";
        liquefaction_cycle_ = complete + 1;
      } else if (ws.p() <= st.liquefaction_p_ratio * p0_) {
        reason = "liquefaction (p' ratio)";
        liquefaction_cycle_ = complete + 1;
      }
    }
    return reason;
  }

  std::string periodic_check(const Stage& st, double elapsed) {
    check_finite(st);
    if (elapsed < st.end.min_duration) return "";
    if (!std::isnan(st.end.porosity) && sim_.porosity() <= st.end.porosity) return "porosity";
    const double ufr_limit =
        std::isnan(st.end.unbalanced_force_ratio) && st.kind == StageKind::consolidate
            ? 1e-4
            : st.end.unbalanced_force_ratio;
    if (st.kind == StageKind::consolidate) {
      const double total = st.stress + sim_.back_pressure_offset();
      for (int w = 0; w < kWallCount; ++w)
        if (std::abs(sim_.wall_stress(w) - total) > st.stress_tolerance * st.stress) return "";
      return sim_.unbalanced_force_ratio() <= ufr_limit ? "stress reached" : "";
    }
    if (!std::isnan(ufr_limit) && sim_.unbalanced_force_ratio() <= ufr_limit)
      return "unbalanced force ratio";
    return "";
  }

  void check_finite(const Stage& st) const {
    const ParticleSet& p = sim_.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) ||
          !std::isfinite(p.vy[i]) || !std::isfinite(p.omega[i]))
        throw RunError("stage '" + st.name + "': disk " + std::to_string(p.id[i]) +
                       " has a non-finite state at step " + std::to_string(sim_.step_count) +
                       " (time step too large for the stiffness?)");
  }

  double progress_fraction(const Stage& st, double elapsed, double porosity0,
                           std::int64_t steps) const {
    double f = static_cast<double>(steps) / static_cast<double>(st.max_steps);
    if (!std::isnan(st.end.duration)) f = std::max(f, elapsed / st.end.duration);
    if (!std::isnan(st.end.porosity) && porosity0 > st.end.porosity)
      f = std::max(f, (porosity0 - sim_.porosity()) / (porosity0 - st.end.porosity));
    if (!std::isnan(st.end.axial_strain)) f = std::max(f, axial_strain() / st.end.axial_strain);
    if (st.kind == StageKind::cyclic && st.end.cycles > 0 && q_cyc_ > 0.0)
      f = std::max(f, cyclic_path_fraction(wall_state(sim_).q() / q_cyc_, boundaries_.size(),
                                           direction_ < 0.0, st.end.cycles));
    return std::clamp(f, 0.0, 1.0);
  }

  // ---- one stage -------------------------------------------------------------------------------
  // `resuming`: continue the stage from the restored state (a checkpoint within its stepping
  // loop) instead of starting it.
  void run_stage(const Stage& st, bool resuming) {
    progress_.begin_stage(st.name, stage_index_, static_cast<int>(scene_.stages.size()));
    if (!resuming && st.kind == StageKind::generate) {
      const protocol::UcmReport report =
          protocol::generate_ucm(scene_, st, sim_, [&](std::int64_t steps, double fraction) {
            progress_.update(steps, sim_.time, fraction); // the generation takes no time
          });
      set_strain_reference();
      sink_.set_summary("ucm_void_ratio", report.void_ratio);
      for (std::size_t k = 0; k < report.layer_void_ratio.size(); ++k)
        sink_.set_summary("ucm_layer_" + std::to_string(k + 1) + "_void_ratio",
                          report.layer_void_ratio[k]);
      finish_stage(st, report.steps, "specimen generated, e_p = " + fmt(report.void_ratio));
      return;
    }
    if (!resuming && st.kind == StageKind::activate_bonds) {
      const protocol::BondActivationReport r = protocol::activate_bonds(scene_, st, sim_);
      bond_threshold_saturation_ = st.bonding.threshold_saturation;
      sink_.set_summary("bond_count", static_cast<double>(r.bonds));
      sink_.set_summary("bond_width_ratio", r.width_ratio);
      sink_.set_summary("bond_width_ratio_clamped", r.clamped ? 1.0 : 0.0);
      sink_.set_summary("bond_mean_width", r.mean_width);
      sink_.set_summary("bond_mean_thickness", r.mean_thickness);
      sink_.set_summary("bond_mean_normal_stiffness", r.mean_normal_stiffness);
      sink_.set_summary("bond_young_modulus", r.young_modulus);
      sink_.set_summary("saturation_mh_target", r.target_saturation);
      sink_.set_summary("saturation_mh_achieved", r.achieved_saturation);
      finish_stage(st, 0,
                   std::to_string(r.bonds) + " bonds, beta^b = " + fmt(r.width_ratio) +
                       ", S_MH = " + fmt(r.achieved_saturation));
      return;
    }
    if (!resuming) {
      configure(st);
      stage_t0_ = sim_.time;
      stage_porosity0_ = sim_.porosity();
      stage_steps_ = 0;
    }
    timings_.lap(StepPhase::control); // the stage's set-up
    const double t0 = stage_t0_, porosity0 = stage_porosity0_;
    std::string reason;
    std::int64_t steps = stage_steps_;
    if (resuming)
      progress_.resume_stage(steps, progress_fraction(st, sim_.time - t0, porosity0, steps));
    const Outputs& out = scene_.outputs;
    while (reason.empty()) {
      if (steps >= st.max_steps) {
        std::ostringstream msg;
        msg << "stage '" << st.name << "' reached max_steps = " << st.max_steps
            << " without meeting its end criterion (time " << sim_.time - t0 << " s, porosity "
            << sim_.porosity() << ", q " << wall_state(sim_).q() << " Pa, p' "
            << wall_state(sim_).p() << " Pa, unbalanced force ratio "
            << sim_.unbalanced_force_ratio() << ")";
        throw RunError(msg.str());
      }
      sim_.step();
      ++steps;
      reason = after_step(st, steps, sim_.time - t0);
      timings_.lap(StepPhase::control);
      if (sim_.step_count % out.series_every == 0) series_row();
      if (out.snapshot_every > 0 && sim_.step_count % out.snapshot_every == 0)
        write_snapshot("periodic", st.name);
      requested_snapshots(st);
      timings_.lap(StepPhase::recorders);
      if (steps % kCheckEvery == 0)
        progress_.update(steps, sim_.time, progress_fraction(st, sim_.time - t0, porosity0, steps));
      if (checkpoints_.every > 0 && reason.empty() && sim_.step_count % checkpoints_.every == 0) {
        stage_steps_ = steps;
        checkpoints_.write(save());
      }
      timings_.lap(StepPhase::output);
    }
    finish_stage(st, steps, reason);
  }

  void finish_stage(const Stage& st, std::int64_t steps, const std::string& reason) {
    sim_.walls.velocity = {};
    sim_.servo.active = {};
    if (sim_.step_count % scene_.outputs.series_every != 0 || st.kind == StageKind::generate ||
        st.kind == StageKind::activate_bonds)
      series_row();
    if (st.kind == StageKind::cyclic && scene_.outputs.moments) {
      // C: the +q_cyc reversal that starts the last complete cycle (else the last one); D: now.
      const std::optional<Snapshot>& c = boundaries_.size() >= 2 ? plus_previous_ : plus_last_;
      if (c) {
        Snapshot snap = *c;
        snap.label = "C" + moment_suffix_;
        sink_.write_snapshot(snap);
      }
      write_snapshot("D" + moment_suffix_, st.name);
      plus_previous_.reset();
      plus_last_.reset();
    }
    if (scene_.outputs.snapshot_at_stage_end) write_snapshot("end", st.name);
    const std::string prefix = "stage_" + std::to_string(stage_index_) + "_";
    sink_.set_summary(prefix + "steps", static_cast<double>(steps));
    if (st.kind == StageKind::monotonic) write_peak();
    if (st.kind == StageKind::cyclic) write_cycles(st);
    if ((st.kind == StageKind::monotonic || st.kind == StageKind::cyclic) &&
        scene_.outputs.record.bond_rates)
      write_rate_summary(st);
    progress_.end_stage(reason);
    timings_.lap(StepPhase::output);
  }

  // ---- checkpoints -----------------------------------------------------------------------------
  static constexpr std::uint64_t kStateMagic = 0x314B43524E55524DULL; // "MRUNRCK1"

  std::string save() {
    Archive a = Archive::saver();
    state_io(a);
    return a.take();
  }
  void restore(const std::string& bytes) {
    Archive a = Archive::loader(bytes);
    state_io(a);
    if (!a.exhausted()) throw std::runtime_error("checkpoint state: unexpected trailing bytes");
  }
  // Every member that changes during a run (scene_, sink_, progress_ and rate_channel_ are fixed).
  void state_io(Archive& a) {
    std::uint64_t magic = kStateMagic;
    a(magic);
    if (magic != kStateMagic) throw std::runtime_error("checkpoint state: not a run state");
    CheckpointAccess::io(a, sim_);
    std::int64_t stages = static_cast<std::int64_t>(scene_.stages.size());
    a(stages);
    if (stages != static_cast<std::int64_t>(scene_.stages.size()))
      throw std::runtime_error("checkpoint state: the stage list differs from the scene's");
    a(stage_index_);
    a(stage_t0_);
    a(stage_porosity0_);
    a(stage_steps_);
    for (double* v : {&h0_, &w0_, &simulated_rate_, &direction_, &confining_, &p0_, &peak_q_,
                      &peak_strain_, &q_f_, &q_at_5_percent_, &q_cyc_, &cycle_eps_min_,
                      &cycle_eps_max_, &bond_threshold_saturation_})
      a(*v);
    a(liquefaction_cycle_);
    a(cyclic_tables_);
    a(loop_time_);
    a(loop_q_);
    a(loop_eps_);
    a(boundaries_);
    std::int64_t invocations = recorder_invocations();
    a(invocations);
    recorder_invocations_before_ = invocations - recorders_.invocations();
    a(rate_normal_);
    a(rate_shear_);
    a(shear_stages_);
    a(cyclic_stages_);
    a(moment_suffix_);
    a(moment_b_taken_);
    for (std::optional<Snapshot>* o : {&plus_previous_, &plus_last_}) {
      bool has = o->has_value();
      a(has);
      if (a.loading()) {
        if (has)
          o->emplace();
        else
          o->reset();
      }
      if (has) snapshot_state(a, **o);
    }
    a(time_taken_);
    a(strain_taken_);
    a(energy_at_boundaries_);
  }

  // ---- snapshots -------------------------------------------------------------------------------
  Snapshot make_snapshot(const std::string& label, const std::string& stage) {
    Snapshot s = sim_.snapshot(label, stage);
    s.axial_strain = axial_strain();
    s.q = wall_state(sim_).q();
    recorders_.decorate(sim_, s);
    return s;
  }
  void write_snapshot(const std::string& label, const std::string& stage) {
    timings_.lap(StepPhase::control);
    const Snapshot snap = make_snapshot(label, stage);
    timings_.lap(StepPhase::recorders);
    sink_.write_snapshot(snap);
    timings_.lap(StepPhase::output);
  }

  // A +q_cyc reversal of a cyclic stage: the first is A; the last two are kept for C.
  void plus_reversal(const Stage& st) {
    timings_.lap(StepPhase::control);
    if (boundaries_.size() == 1) {
      plus_last_ = make_snapshot("A" + moment_suffix_, st.name);
      timings_.lap(StepPhase::recorders);
      sink_.write_snapshot(*plus_last_);
      timings_.lap(StepPhase::output);
      return;
    }
    plus_previous_ = std::move(plus_last_);
    plus_last_ = make_snapshot("C" + moment_suffix_, st.name);
    timings_.lap(StepPhase::recorders);
  }

  // outputs.snapshot_at_times (once per run) and snapshot_at_strains (once per shear stage).
  void requested_snapshots(const Stage& st) {
    const Outputs& out = scene_.outputs;
    for (std::size_t k = 0; k < out.snapshot_at_times.size(); ++k)
      if (!time_taken_[k] && sim_.time >= out.snapshot_at_times[k].value - 0.5 * sim_.time_step()) {
        time_taken_[k] = true;
        write_snapshot("time:" + value_text(out.snapshot_at_times[k]), st.name);
      }
    if (simulated_rate_ <= 0.0) return;
    const double eps = axial_strain();
    for (std::size_t k = 0; k < out.snapshot_at_strains.size(); ++k) {
      const double target = out.snapshot_at_strains[k].value;
      if (strain_taken_[k] || (target >= 0.0 ? eps < target : eps > target)) continue;
      strain_taken_[k] = true;
      write_snapshot("strain:" + value_text(out.snapshot_at_strains[k]) +
                         (shear_stages_ == 1 ? "" : "@" + st.name),
                     st.name);
    }
  }
  static std::string value_text(const RequestedSnapshot& r) {
    return r.text.empty() ? fmt(r.value) : r.text;
  }

  void write_rate_summary(const Stage& st) {
    if (rate_normal_.empty()) return;
    const double n = rate_normal_.value(), s = rate_shear_.value();
    sink_.set_summary("bond_normal_strain_rate_shearing", n);
    sink_.set_summary("bond_shear_strain_rate_shearing", s);
    sink_.set_summary("bond_normal_strain_rate_shearing_percent_per_min",
                      measure::percent_per_min(n, st.time_scale));
    sink_.set_summary("bond_shear_strain_rate_shearing_percent_per_min",
                      measure::percent_per_min(s, st.time_scale));
  }

  // Conditions of the run for titles and tables (always written).
  void write_conditions() {
    sink_.set_summary("temperature_K", scene_.effects.bonds ? scene_.mh.temperature : NAN);
    double confining = NAN, time_scale = NAN, monotonic_scale = NAN;
    for (const Stage& st : scene_.stages) {
      if (st.kind == StageKind::consolidate) confining = st.stress;
      if (st.kind == StageKind::cyclic) time_scale = st.time_scale;
      if (st.kind == StageKind::monotonic) monotonic_scale = st.time_scale;
    }
    sink_.set_summary("confining_stress", confining);
    sink_.set_summary("time_scale", std::isnan(time_scale) ? monotonic_scale : time_scale);
  }

  void write_peak() {
    // q_f: the peak where q later fell 10 % below it; otherwise q at 5 % strain; otherwise the
    // largest q reached (physics.md §7.1).
    double q_f = q_f_, strain = peak_strain_;
    if (std::isnan(q_f)) {
      q_f = std::isnan(q_at_5_percent_) ? peak_q_ : q_at_5_percent_;
      strain = std::isnan(q_at_5_percent_) ? peak_strain_ : 0.05;
    }
    sink_.set_summary("q_f", q_f);
    sink_.set_summary("q_f_strain", strain);
  }

  void write_cycles(const Stage& st) {
    add_loop_sample(wall_state(sim_).q(), axial_strain());
    const measure::CycleTable t =
        measure::analyse_cycles(loop_time_, loop_q_, loop_eps_, boundaries_);
    const std::string name = cyclic_tables_++ == 0 ? "cycles" : "cycles_" + st.name;
    std::vector<TableColumn> columns = {
        {"cycle", "1", "cycle number", t.cycle},
        {"q_max", "Pa", "largest deviator stress in the cycle", t.q_max},
        {"q_min", "Pa", "smallest deviator stress", t.q_min},
        {"eps_max", "1", "largest axial strain", t.eps_max},
        {"eps_min", "1", "smallest axial strain", t.eps_min},
        {"E_d", "Pa", "(q_max - q_min)/(eps_max - eps_min)", t.modulus},
        {"A_L", "Pa", "loop area (shoelace)", t.area},
        {"lambda_d", "1", "A_L / (4 pi A_T)", t.damping_ratio},
        {"start_time", "s", "cycle start (+q_cyc reversal)", t.start_time},
        {"end_time", "s", "cycle end", t.end_time},
    };
    if (scene_.outputs.record.energy) append_cycle_energy(columns);
    sink_.write_table(name, columns);
    sink_.set_summary("q_cyc", q_cyc_);
    sink_.set_summary("cycles", static_cast<double>(t.cycle.size()));
    sink_.set_summary("liquefaction_cycle", liquefaction_cycle_ > 0 ? liquefaction_cycle_ : NAN);
  }

  // The energy split of each cycle (physics.md §7.3), from the ledger at its boundaries.
  void append_cycle_energy(std::vector<TableColumn>& columns) const {
    const measure::CycleEnergyTable e = measure::energy_per_cycle(energy_at_boundaries_);
    columns.insert(
        columns.end(),
        {
            {"W_boundary", "J", "work done by the walls on the disks in the cycle",
             e.boundary_work},
            {"W_fluid", "J", "work done by the pore fluid on the disks", e.fluid_work},
            {"W_dissipated", "J", "energy dissipated by every mechanism below (+ normal-law kinks)",
             e.dissipated},
            {"W_stored", "J", "change of the kinetic + elastic energy over the cycle", e.stored},
            {"W_dashpot", "J", "dissipated in the normal, tangential and rolling dashpots",
             e.dashpot},
            {"W_slip", "J", "dissipated in Coulomb sliding and at the rolling limit", e.slip},
            {"W_hysteresis", "J", "lost in the normal spring hysteresis", e.normal_hysteresis},
            {"W_bond_breakage", "J", "elastic energy of the bonds that broke", e.bond_breakage},
            {"W_local_damping", "J", "dissipated by local damping", e.local_damping},
            {"dashpot_share", "1", "W_dashpot / W_dissipated", e.dashpot_share},
        });
  }

  void write_bond_breaks() {
    const auto& breaks = sim_.bonds.breaks;
    std::vector<double> id_i, id_j, type, x, y, time, step, fn, fs, m;
    for (const auto& e : breaks) {
      id_i.push_back(static_cast<double>(e.id_i));
      id_j.push_back(static_cast<double>(e.id_j));
      type.push_back(static_cast<double>(e.type));
      x.push_back(e.x);
      y.push_back(e.y);
      time.push_back(e.time);
      step.push_back(static_cast<double>(e.step));
      fn.push_back(e.normal_force);
      fs.push_back(e.shear_force);
      m.push_back(e.moment);
    }
    sink_.write_table(
        "bond_breaks",
        {{"id_i", "1", "particle id of one disk", id_i},
         {"id_j", "1", "particle id of the other disk", id_j},
         {"type", "1", "1 tension, 2 compression, 3 shear/rolling", type},
         {"x", "m", "bond centre x", x},
         {"y", "m", "bond centre y", y},
         {"time", "s", "simulated time of the break", time},
         {"step", "1", "step of the break", step},
         {"normal_force", "N", "bond normal force before breaking (compression +)", fn},
         {"shear_force", "N", "bond shear force before breaking", fs},
         {"moment", "N*m", "bond moment before breaking", m}});
    sink_.set_summary("bonds_intact", static_cast<double>(sim_.bonds.size()));
    sink_.set_summary("bonds_broken", static_cast<double>(breaks.size()));
  }

  // ---- recording -------------------------------------------------------------------------------
  void set_strain_reference() {
    h0_ = sim_.walls.height();
    w0_ = sim_.walls.width();
  }
  double axial_strain() const { return (h0_ - sim_.walls.height()) / h0_; }
  double lateral_strain() const { return (w0_ - sim_.walls.width()) / w0_; }

  void add_loop_sample(double q, double eps) {
    loop_time_.push_back(sim_.time);
    loop_q_.push_back(q);
    loop_eps_.push_back(eps);
  }

  void series_row() {
    timings_.lap(StepPhase::control);
    const Walls& w = sim_.walls;
    const WallState ws = wall_state(sim_);
    const measure::StressTensor cs = measure::contact_stress(sim_);
    const auto contacts = static_cast<double>(sim_.contact_count());
    const auto n = static_cast<double>(sim_.particles.size());
    const double porosity = sim_.porosity();
    const bool shearing = simulated_rate_ > 0.0;
    const PoreFluidCoupling* fluid = sim_.pore_fluid();
    if (shearing && stage_index_ < static_cast<int>(scene_.stages.size()) &&
        scene_.stages[static_cast<std::size_t>(stage_index_)].kind == StageKind::cyclic)
      add_loop_sample(ws.q(), axial_strain());
    std::vector<double> row{sim_.time,
                            static_cast<double>(sim_.step_count),
                            static_cast<double>(stage_index_),
                            sim_.time_step(),
                            w.position[kLeft],
                            w.position[kRight],
                            w.position[kBottom],
                            w.position[kTop],
                            w.force[kLeft],
                            w.force[kRight],
                            w.force[kBottom],
                            w.force[kTop],
                            ws.sxx,
                            ws.syy,
                            ws.sxx_eff(),
                            ws.syy_eff(),
                            ws.q(),
                            ws.p(),
                            axial_strain(),
                            lateral_strain(),
                            axial_strain() + lateral_strain(),
                            porosity / (1.0 - porosity),
                            cs.xx,
                            cs.yy,
                            cs.xy,
                            sim_.kinetic_energy(),
                            sim_.elastic_energy(),
                            contacts,
                            static_cast<double>(sim_.wall_contact_count()),
                            2.0 * contacts / n,
                            porosity,
                            sim_.unbalanced_force_ratio(),
                            shearing ? inertial_number() : 0.0,
                            static_cast<double>(sim_.rebuild_count),
                            fluid ? fluid->mean_pressure() : 0.0,
                            fluid ? fluid->min_pressure() : 0.0,
                            fluid ? fluid->max_pressure() : 0.0,
                            fluid ? fluid->mean_pressure() - fluid->reference_pressure() : 0.0,
                            fluid ? fluid->fluid_mass() : 0.0,
                            fluid ? (fluid->drained() ? 0.0 : 1.0) : 0.0};
    if (recorders_.record().any()) {
      recorders_.append_series(sim_, bond_threshold_saturation_, row);
      if (shearing && rate_channel_ > 0) { // (max + min)/2 during shearing (physics.md §8)
        rate_normal_.add(row[rate_channel_]);
        rate_shear_.add(row[rate_channel_ + 1]);
      }
    }
    timings_.lap(StepPhase::recorders);
    sink_.append_series(row);
    timings_.lap(StepPhase::output);
  }

  const Scene& scene_;
  Simulation& sim_;
  ResultSink& sink_;
  Progress& progress_;
  const CheckpointControl& checkpoints_;
  StepTimings& timings_; // the simulation's: one lap timer for the step and its recording
  int stage_index_ = 0;
  // The running stage's stepping loop: its start time and porosity, and steps taken.
  double stage_t0_ = 0.0, stage_porosity0_ = 0.0;
  std::int64_t stage_steps_ = 0;
  std::int64_t recorder_invocations_before_ = 0; // recorder calls before a resume
  double h0_ = 1.0, w0_ = 1.0;
  double simulated_rate_ = 0.0, direction_ = 1.0, confining_ = 0.0, p0_ = 0.0;
  double peak_q_ = 0.0, peak_strain_ = 0.0, q_f_ = NAN, q_at_5_percent_ = NAN;
  double q_cyc_ = 0.0, cycle_eps_min_ = 0.0, cycle_eps_max_ = 0.0;
  int liquefaction_cycle_ = 0, cyclic_tables_ = 0;
  double bond_threshold_saturation_ = 0.0;
  std::vector<double> loop_time_, loop_q_, loop_eps_, boundaries_;
  std::vector<measure::BoundaryEnergy> energy_at_boundaries_; // with record: energy
  measure::RecorderSet recorders_;
  std::size_t rate_channel_ = 0; // index of bond_normal_strain_rate in the row (0 = none)
  MidRangeState rate_normal_, rate_shear_;
  int shear_stages_ = 0, cyclic_stages_ = 0;
  std::string moment_suffix_;
  bool moment_b_taken_ = false;
  std::optional<Snapshot> plus_previous_, plus_last_; // the last two +q_cyc reversals (for C)
  std::vector<bool> time_taken_, strain_taken_;
};

} // namespace

std::vector<SeriesChannel> series_channels(const Scene& scene) {
  std::vector<SeriesChannel> channels = {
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
      {"stress_xx", "Pa", "total lateral stress (F_left + F_right) / (2 H L_z), compression +"},
      {"stress_yy", "Pa", "total axial stress (F_bottom + F_top) / (2 W L_z), compression +"},
      {"effective_stress_xx", "Pa", "stress_xx - pore pressure (= stress_xx without pore fluid)"},
      {"effective_stress_yy", "Pa", "stress_yy - pore pressure"},
      {"q", "Pa", "deviator stress sigma_yy - sigma_xx (extension negative)"},
      {"p_eff", "Pa", "mean effective stress (sigma'_xx + sigma'_yy)/2"},
      {"axial_strain", "1", "(H0 - H)/H0, H0 at the start of the run or of the last shear stage"},
      {"lateral_strain", "1", "(W0 - W)/W0"},
      {"volumetric_strain", "1", "axial + lateral strain (compression +)"},
      {"void_ratio", "1", "planar void ratio e_p = porosity / (1 - porosity)"},
      {"contact_stress_xx", "Pa", "Love-Weber average stress over the disks, xx"},
      {"contact_stress_yy", "Pa", "Love-Weber average stress, yy"},
      {"contact_stress_xy", "Pa", "Love-Weber average stress, xy (symmetric part)"},
      {"kinetic_energy", "J", "translational + rotational kinetic energy"},
      {"elastic_energy", "J", "recoverable energy in contact and wall springs"},
      {"contacts", "1", "disk-disk contacts carrying force"},
      {"wall_contacts", "1", "disk-wall contacts carrying force"},
      {"coordination", "1", "2 x contacts / disks"},
      {"porosity", "1", "1 - solid area / wall box area"},
      {"unbalanced_force_ratio", "1", "mean |net force| / mean |contact force|"},
      {"inertial_number", "1", "simulated strain rate x mean d x sqrt(rho_s / p') (shear stages)"},
      {"neighbour_rebuilds", "1", "neighbour-list rebuilds so far"},
      {"pore_pressure", "Pa", "mean pore pressure (fluid-volume weighted; 0 without pore fluid)"},
      {"pore_pressure_min", "Pa", "smallest cell pore pressure (lumped: = pore_pressure)"},
      {"pore_pressure_max", "Pa", "largest cell pore pressure (lumped: = pore_pressure)"},
      {"excess_pore_pressure", "Pa", "pore_pressure - p0"},
      {"fluid_mass", "kg", "pore fluid mass in the sample (per thickness L_z)"},
      {"undrained", "1", "1 while the fluid is undrained (mass conserved), else 0"},
  };
  for (SeriesChannel& c : measure::RecorderSet(scene.outputs).channels())
    channels.push_back(std::move(c));
  return channels;
}

RunStats run_stages(const Scene& scene, Simulation& sim, ResultSink& sink, Progress& progress,
                    const CheckpointControl& checkpoints) {
  Runner runner(scene, sim, sink, progress, checkpoints);
  runner.run();
  return {runner.recorder_invocations()};
}

} // namespace mhdem
