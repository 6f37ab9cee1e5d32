#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include <omp.h>

#include "core/cell_grid.hpp"
#include "core/thread_team.hpp"
#include "core/timestep.hpp"
#include "sim/scene_contact_parameters.hpp"

namespace mhdem {

Simulation::Simulation(const Scene& scene, const InitialParticles& init)
    : walls(Walls::from_box(scene.box))
    , lz_(scene.thickness)
    , safety_(scene.time_step.safety)
    , automatic_(scene.time_step.automatic)
    , rolling_(scene.effects.rolling_resistance)
    , params_(scene_contact_parameters(scene))
    , water_pressure_(scene.fluid.pressure)
    , pipeline_(scene::build_pipeline(scene.effects, scene.outputs.record.energy)) {
  const std::size_t n = init.size();
  particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    particles.x[k] = init.x[k];
    particles.y[k] = init.y[k];
    particles.r[k] = init.r[k];
  }
  // Store disks cell by cell for memory locality; ids keep the input order for outputs.
  const std::vector<std::int32_t> order = spatial_order(particles);
  ParticleSet sorted;
  sorted.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t src = static_cast<std::size_t>(order[k]);
    sorted.id[k] = static_cast<std::int64_t>(src);
    sorted.x[k] = init.x[src];
    sorted.y[k] = init.y[src];
    sorted.r[k] = init.r[src];
    if (!init.vx.empty()) sorted.vx[k] = init.vx[src];
    if (!init.vy.empty()) sorted.vy[k] = init.vy[src];
    if (!init.omega.empty()) sorted.omega[k] = init.omega[src];
    sorted.set_mass_properties(k, scene.particle.density, lz_);
  }
  particles = std::move(sorted);
  density_ = scene.particle.density; // rho_s of the inertial number (stage_runner.cpp)
  gravity_on_ = scene.effects.gravity;
  gravity_ = scene.gravity;
  bond_law_.mh = scene.mh;
  bond_law_.thickness = lz_;
  servo.alpha = scene.servo.alpha;
  servo.integral_gain = scene.servo.integral_gain;
  servo.max_velocity = scene.servo.max_velocity;

  double r_min = particles.size() ? particles.r[0] : 0.0;
  for (double r : particles.r) r_min = std::min(r_min, r);
  skin_ = std::isnan(scene.neighbour.skin) ? 0.4 * r_min : scene.neighbour.skin;

  rebuild_neighbours();
  if (scene.effects.pore_fluid) {
    fluid_.emplace(scene, particles, walls, solid_area());
    fluid_->update(particles, walls, wall_contacts, solid_area(), mean_diameter(), 0.0);
    water_pressure_ = fluid_->mean_pressure();
  }
  compute_forces();
  if (gravity_on_) add_gravity();
  if (fluid_) {
    fluid_->add_forces(particles, walls);
    fluid_->add_wall_pressure(walls);
  }
  dt_ = scene.time_step.automatic ? automatic_time_step() : scene.time_step.fixed;
}

void Simulation::set_drained(bool drained) {
  if (!fluid_) return;
  // Bring the fluid to the current pore volume in its old state first, so that closing a drained
  // sample freezes the mass of this step, not of the last coupling step.
  fluid_->update(particles, walls, wall_contacts, solid_area(), mean_diameter(), 0.0);
  fluid_->set_drained(drained);
  fluid_time_ = time;
  fluid_->update(particles, walls, wall_contacts, solid_area(), mean_diameter(), 0.0);
  water_pressure_ = fluid_->mean_pressure();
  refresh_bond_water_pressure();
}

void Simulation::add_gravity() {
  for (std::size_t i = 0; i < particles.size(); ++i) {
    particles.fx[i] += particles.mass[i] * gravity_[0];
    particles.fy[i] += particles.mass[i] * gravity_[1];
  }
}

void Simulation::couple_fluid(bool solved_beside) {
  if (step_count % fluid_->coupling_interval() == 0) {
    if (solved_beside)
      fluid_->finish_update(particles, walls, wall_contacts, solid_area(), mean_diameter());
    else
      fluid_->update(particles, walls, wall_contacts, solid_area(), mean_diameter(),
                     time - fluid_time_);
    fluid_time_ = time;
    water_pressure_ = fluid_->mean_pressure();
    refresh_bond_water_pressure();
  }
  fluid_->add_forces(particles, walls);
  fluid_->add_wall_pressure(walls);
}

// Grid mode: each bond sees the pressure at its centre (physics.md §1.7 "sigma_w").
void Simulation::refresh_bond_water_pressure() {
  if (!fluid_ || fluid_->mode() != FluidMode::grid) {
    bond_water_pressure_.clear();
    return;
  }
  bond_water_pressure_.resize(bonds.size());
  fluid_->grid()->pressure_at_midpoints(particles.x, particles.y, bonds.i, bonds.j,
                                        bond_water_pressure_);
}

void Simulation::rebuild_neighbours() {
  NeighbourPairs np = find_neighbour_pairs(particles, skin_);
  pairs.rebuild(std::move(np.i), std::move(np.j), particles.size(), bonds.i, bonds.j);
  pairs.bond_layout_version = bonds.version;
  contact::prepare_pair_constants(particles, pairs, params_); // radii, masses, k: fixed in a run
  auto candidates = find_wall_candidates(particles, walls, skin_);
  for (int w = 0; w < kWallCount; ++w) wall_contacts[w].rebuild(std::move(candidates[w]));
  x_at_build_ = particles.x;
  y_at_build_ = particles.y;
  wall_at_build_ = walls.position;
  ++rebuild_count;
}

bool Simulation::neighbours_stale() const {
  const double limit2 = 0.25 * skin_ * skin_; // half the skin, squared
  for (int w = 0; w < kWallCount; ++w)
    if (std::abs(walls.position[w] - wall_at_build_[w]) > 0.5 * skin_) return true;
  const std::int64_t n = static_cast<std::int64_t>(particles.size());
  const int team = thread_team(particles.size());
  bool stale = false;
#pragma omp parallel for reduction(|| : stale) schedule(static) num_threads(team)
  for (std::int64_t i = 0; i < n; ++i) {
    const double dx = particles.x[i] - x_at_build_[i], dy = particles.y[i] - y_at_build_[i];
    stale = stale || (dx * dx + dy * dy > limit2);
  }
  return stale;
}

// The bonded pairs first, in bond order (bonded_pair_forces reads bond q at pair slot q), after
// bonds were added, broke or were restored.
void Simulation::lay_out_bonded_pairs() {
  pairs.lay_out_bonds(bonds.i, bonds.j, particles.size());
  pairs.bond_layout_version = bonds.version;
  contact::prepare_pair_constants(particles, pairs, params_);
}

void Simulation::compute_forces(PoreFluidCoupling* solve_beside) {
  if (pairs.bond_layout_version != bonds.version) lay_out_bonded_pairs();
  // A restored pair list has no constants (they are derived): made now, so that its pairs run the
  // vectorised pass at once (bitwise the scalar law's results, as on the run that wrote it).
  if (pairs.constants.size() != pairs.size())
    contact::prepare_pair_constants(particles, pairs, params_);
  const int team = thread_team(particles.size());
  const bool beside = solve_beside != nullptr && team >= 2;
  contact::PairForceArgs args{&particles, &pairs, &params_, dt_};
  const contact::BondForceArgs bond_args{&particles,
                                         &bonds,
                                         &bond_law_,
                                         water_pressure_,
                                         bond_water_pressure_.size() == bonds.size() &&
                                                 !bond_water_pressure_.empty()
                                             ? bond_water_pressure_.data()
                                             : nullptr,
                                         dt_};
  const bool with_bonds = pipeline_.bond_kernel != nullptr;
  // The bonded pass reads bond q at pair slot q: a layout for another bond store would pair
  // disks with other disks' bonds (a bug, not an input error).
  if (with_bonds && pairs.bonded_count != bonds.size())
    throw std::logic_error("Simulation: the pair list holds " + std::to_string(pairs.bonded_count) +
                           " bonded pairs for " + std::to_string(bonds.size()) + " bonds");
  // After activation or a restore (radii, masses and the damping parameters are fixed in a run).
  if (with_bonds && !bonds.dashpots_prepared())
    contact::prepare_bond_dashpots(particles, bonds, params_);
  if (pipeline_.energy) { // sized once per contact-list change (no allocation otherwise)
    pairs.work.resize(pairs.size());
    for (auto& wc : wall_contacts) wc.work.resize(wc.particle.size());
    for (auto* v : {&bonds.fn_damp, &bonds.fs_damp, &bonds.m_damp}) v->resize(bonds.size());
  }
  if (solve_beside != nullptr && !beside) solve_beside->solve_update(particles); // one thread
  if (beside) {
    args.last_thread_share = beside_share_;
    args.barrier_after_unbonded = args.barrier_after_bonded = false;
    beside_marks_.resize(static_cast<std::size_t>(team));
  }
  std::exception_ptr solve_error;
  double solve_seconds = 0.0;
  // The clock only with the solve beside (it sets the next share); else no work in the step.
  const auto start =
      beside ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  const auto since_start = [start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // Each kernel ends with a barrier (an omp for's implicit one, or the bond pass's own), so the
  // master's laps see every thread done. With the solve beside, the passes' barriers are this
  // region's own, after each thread has noted its times.
#pragma omp parallel num_threads(team)
  {
    const int thread = omp_get_thread_num();
    if (beside && thread == omp_get_num_threads() - 1) {
      try { // an exception must not leave the parallel region
        solve_beside->solve_update(particles);
      } catch (...) {
        solve_error = std::current_exception();
      }
      solve_seconds = since_start();
    }
    if (beside) beside_marks_[thread][0] = since_start();
    pipeline_.pair_kernel(args); // the unbonded pairs
    if (beside) beside_marks_[thread][1] = since_start();
    if (with_bonds) {
      if (!beside) {
#pragma omp master
        timings.lap(StepPhase::contacts);
      }
      pipeline_.bond_kernel(args, bond_args); // the bonded pairs, both parts
      if (!beside) {
#pragma omp master
        timings.lap(StepPhase::bonds);
      }
    }
    if (beside) {
      beside_marks_[thread][2] = since_start();
#pragma omp barrier
#pragma omp master
      book_passes_beside_the_solve(solve_seconds, omp_get_num_threads());
    }
    pipeline_.gather_kernel(particles, pairs); // omp for, after the passes' last barrier
  }
  pipeline_.wall_kernel(particles, walls, wall_contacts.data(), params_, dt_);
  if (pipeline_.energy) {
    wall_contact_force_ = walls.force;
    wall_spring_force_before_ = wall_spring_force_;
    for (int w = 0; w < kWallCount; ++w) {
      const contact::WallContacts& wc = wall_contacts[w];
      double spring = 0.0;
      for (std::size_t q = 0; q < wc.particle.size(); ++q)
        spring += wc.normal_force[q] - wc.work.fn_damp[q];
      wall_spring_force_[w] = spring;
    }
  }
  if (with_bonds) {
    timings.lap(StepPhase::contacts);
    handle_bond_breakage();
    timings.lap(StepPhase::bonds);
  }
  if (solve_error) std::rethrow_exception(solve_error); // as if the fluid had run after
}

// After the passes beside the solve: each part's time on its thread, booked to --timings in
// proportion (the parts still add up to the wall time), and the next share.
void Simulation::book_passes_beside_the_solve(double solve_seconds, int threads) {
  double unbonded = 0.0, bonded = 0.0;
  for (int t = 0; t < threads; ++t) {
    const std::array<double, 3>& m = beside_marks_[static_cast<std::size_t>(t)];
    unbonded += m[1] - m[0];
    bonded += m[2] - m[1];
  }
  timings.lap_shared<3>({StepPhase::fluid, StepPhase::contacts, StepPhase::bonds},
                        {solve_seconds, unbonded, bonded});
  rebalance_passes_beside_the_solve(solve_seconds, unbonded + bonded, threads);
}

// The last thread's next share of the pairs: that which would have made every thread finish at
// once, solve + f D = (1 - f) D / (T - 1) with D the passes' time on all threads together;
// smoothed, since the passes' cost moves from step to step. No effect on any result.
void Simulation::rebalance_passes_beside_the_solve(double solve_seconds, double passes_seconds,
                                                   int threads) {
  if (threads < 2 || !(passes_seconds > 0.0)) return;
  const double balanced =
      (passes_seconds - (threads - 1) * solve_seconds) / (threads * passes_seconds);
  beside_share_ = 0.7 * beside_share_ + 0.3 * std::clamp(balanced, 0.0, 1.0 / threads);
}

void Simulation::handle_bond_breakage() {
  // An OR over the bytes (intact is 0), which the compiler vectorises; the short-circuit form
  // was a byte per cycle, every step (1.4 % of a bonded step with the ledger).
  std::uint8_t any = 0;
  for (const contact::BondBreak b : bonds.broke) any |= static_cast<std::uint8_t>(b);
  if (any == 0) return;
  for (std::size_t q = 0; q < bonds.size(); ++q) {
    if (bonds.broke[q] == contact::BondBreak::intact) continue;
    const std::int32_t i = bonds.i[q], j = bonds.j[q];
    contact::BondBreakEvent e;
    e.id_i = particles.id[i];
    e.id_j = particles.id[j];
    e.type = bonds.broke[q];
    e.x = 0.5 * (particles.x[i] + particles.x[j]);
    e.y = 0.5 * (particles.y[i] + particles.y[j]);
    e.time = time;
    e.step = step_count;
    e.normal_force = bonds.kn[q] * bonds.normal_displacement[q];
    e.shear_force = bonds.shear_force[q];
    e.moment = bonds.moment[q];
    if (pipeline_.energy) // the elastic energy the bond held (its springs vanish with it)
      energy.bond_breakage += 0.5 * e.normal_force * e.normal_force / bonds.kn[q] +
                              0.5 * e.shear_force * e.shear_force / bonds.ks[q] +
                              0.5 * e.moment * e.moment / bonds.kr[q];
    bonds.breaks.push_back(e);
    const std::int64_t slot = pairs.find(i, j);
    if (slot >= 0) pairs.history.bond_broken[static_cast<std::size_t>(slot)] = 1;
  }
  bonds.remove_broken();
  refresh_bond_water_pressure();
}

void Simulation::set_bond_rate_scale(double time_scale, double macroscopic_rate_per_s) {
  bond_law_.reference_rate = macroscopic_rate_per_s <= 0.0;
  bond_law_.rate_to_percent_per_min = 6000.0 / time_scale;
  bond_law_.macroscopic_rate = std::abs(macroscopic_rate_per_s) * 6000.0;
}

void Simulation::add_bond(std::int32_t a, std::int32_t b, const contact::BondConstants& k) {
  bonds.add(a, b, k);
}

void Simulation::finish_adding_bonds() {
  bonds.activated = static_cast<std::int64_t>(bonds.size());
  bonds.sort_by_pair();
  refresh_bond_water_pressure();
  // Bonds start stress-free, so the current forces stay valid (a second force pass in the same
  // step would advance the incremental springs twice).
  if (automatic_) dt_ = automatic_time_step();
}

void Simulation::step() {
  ParticleSet& p = particles;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const int team = thread_team(p.size());
  const double h = 0.5 * dt_;
  const double alpha = local_damping_;
  // Velocity Verlet: half kick, drift (the forces of the previous step are the current ones).
  // The drift also checks the neighbour list (as neighbours_stale(), in the same pass).
  const double limit2 = 0.25 * skin_ * skin_; // half the skin, squared
  const double* const xb = x_at_build_.data();
  const double* const yb = y_at_build_.data();
  bool moved = false;
#pragma omp parallel for reduction(|| : moved) schedule(static) num_threads(team)
  for (std::int64_t i = 0; i < n; ++i) {
    p.vx[i] += h * p.fx[i] * p.inv_mass[i];
    p.vy[i] += h * p.fy[i] * p.inv_mass[i];
    p.omega[i] += h * p.torque[i] * p.inv_inertia[i];
    p.x[i] += dt_ * p.vx[i];
    p.y[i] += dt_ * p.vy[i];
    const double dx = p.x[i] - xb[i], dy = p.y[i] - yb[i];
    moved = moved || (dx * dx + dy * dy > limit2);
  }
  apply_servo();
  for (int w = 0; w < kWallCount; ++w) walls.position[w] += dt_ * walls.velocity[w];
  time += dt_;
  ++step_count;
  timings.count_step();
  bool rebuilt = moved;
  for (int w = 0; w < kWallCount; ++w)
    rebuilt = rebuilt || std::abs(walls.position[w] - wall_at_build_[w]) > 0.5 * skin_;
  timings.lap(StepPhase::integration);
  if (rebuilt) {
    rebuild_neighbours();
    timings.lap(StepPhase::neighbours);
  }
  // On two or more threads the grid's serial pressure solve runs beside the contact passes: it
  // needs only the disks' positions and velocities, which the passes do not change.
  PoreFluidCoupling* solve_beside = nullptr;
  if (fluid_ && fluid_->has_serial_solve() && team >= 2 &&
      step_count % fluid_->coupling_interval() == 0) {
    fluid_->begin_update(particles, walls, time - fluid_time_);
    timings.lap(StepPhase::fluid);
    solve_beside = &*fluid_;
  }
  compute_forces(solve_beside);
  if (gravity_on_) add_gravity();
  timings.lap(StepPhase::contacts);
  if (fluid_) {
    const bool solved = solve_beside != nullptr;
    if (pipeline_.energy && fluid_->pushes_disks()) {
      fluid_fx_ = p.fx; // copies into kept buffers: the fluid's share is the difference
      fluid_fy_ = p.fy;
      couple_fluid(solved);
      for (std::size_t i = 0; i < p.size(); ++i) {
        fluid_fx_[i] = p.fx[i] - fluid_fx_[i];
        fluid_fy_[i] = p.fy[i] - fluid_fy_[i];
      }
    } else {
      couple_fluid(solved);
    }
    timings.lap(StepPhase::fluid);
  }
  if (alpha > 0.0 && pipeline_.energy) {
    damping_fx_.resize(p.size());
    damping_fy_.resize(p.size());
    damping_t_.resize(p.size());
#pragma omp parallel for schedule(static) num_threads(team)
    for (std::int64_t i = 0; i < n; ++i) {
      damping_fx_[i] = -alpha * std::abs(p.fx[i]) * ((p.vx[i] > 0.0) - (p.vx[i] < 0.0));
      damping_fy_[i] = -alpha * std::abs(p.fy[i]) * ((p.vy[i] > 0.0) - (p.vy[i] < 0.0));
      damping_t_[i] = -alpha * std::abs(p.torque[i]) * ((p.omega[i] > 0.0) - (p.omega[i] < 0.0));
      p.fx[i] += damping_fx_[i];
      p.fy[i] += damping_fy_[i];
      p.torque[i] += damping_t_[i];
    }
  } else if (alpha > 0.0) {
    // Non-viscous local damping: each force component reduced by alpha|F| against the velocity;
    // the second half kick in the same pass.
#pragma omp parallel for schedule(static) num_threads(team)
    for (std::int64_t i = 0; i < n; ++i) {
      p.fx[i] -= alpha * std::abs(p.fx[i]) * ((p.vx[i] > 0.0) - (p.vx[i] < 0.0));
      p.fy[i] -= alpha * std::abs(p.fy[i]) * ((p.vy[i] > 0.0) - (p.vy[i] < 0.0));
      p.torque[i] -= alpha * std::abs(p.torque[i]) * ((p.omega[i] > 0.0) - (p.omega[i] < 0.0));
      p.vx[i] += h * p.fx[i] * p.inv_mass[i];
      p.vy[i] += h * p.fy[i] * p.inv_mass[i];
      p.omega[i] += h * p.torque[i] * p.inv_inertia[i];
    }
  } else if (pipeline_.energy) {
    damping_fx_.clear();
  }
  if (!(alpha > 0.0) || pipeline_.energy) {
#pragma omp parallel for schedule(static) num_threads(team)
    for (std::int64_t i = 0; i < n; ++i) {
      p.vx[i] += h * p.fx[i] * p.inv_mass[i];
      p.vy[i] += h * p.fy[i] * p.inv_mass[i];
      p.omega[i] += h * p.torque[i] * p.inv_inertia[i];
    }
  }
  timings.lap(StepPhase::integration);
  if (pipeline_.energy) {
    account_energy();
    timings.lap(StepPhase::recorders);
  }
  // The contact network changes between rebuilds only within the skin: re-derive the automatic
  // step there, between two complete steps (velocity Verlet needs one dt per step).
  if (rebuilt && automatic_) {
    dt_ = automatic_time_step();
    timings.lap(StepPhase::neighbours);
  }
}

namespace {

// One kind of disk-disk contact slots as account_energy reads them; the slip, hysteresis and
// kink arrays only pairs have (null for bonds).
struct ContactSlots {
  const std::int32_t *i, *j;
  std::size_t size;
  const double *fn_damp, *fs_damp, *m_damp;
  const double *slip, *hysteresis, *kink;
};

// Slots per partial sum. Fixed, not one stretch per thread: the blocks' sums, added in block
// order, are then the same for any thread count.
constexpr std::size_t kWorkBlock = 512;

// The work of slots [begin, end) added in slot order: the energy the kernels released there, and
// the dashpot parts of their forces with the current velocities (contacts without dashpot force
// are skipped).
measure::ContactWorkSums stretch_work(const ParticleSet& p, const ContactSlots& c,
                                      std::size_t begin, std::size_t end, double dt) {
  // Summed in locals: the result may be returned in place, in memory the compiler cannot tell
  // from the arrays, and it would store and reload each sum per slot.
  double released = 0.0, hysteresis = 0.0, kinks = 0.0;
  if (c.slip)
    for (std::size_t q = begin; q < end; ++q) {
      released += c.slip[q];
      hysteresis += c.hysteresis[q];
      kinks += c.kink[q];
    }
  const double *const x = p.x.data(), *const y = p.y.data(), *const vx = p.vx.data(),
                      *const vy = p.vy.data(), *const omega = p.omega.data(), *const r = p.r.data();
  const double *const fn_damp = c.fn_damp, *const fs_damp = c.fs_damp, *const m_damp = c.m_damp;
  const std::int32_t *const ci = c.i, *const cj = c.j;
  double normal = 0.0, tangential = 0.0, rolling = 0.0;
  for (std::size_t q = begin; q < end; ++q) {
    if (fn_damp[q] == 0.0 && fs_damp[q] == 0.0 && m_damp[q] == 0.0) continue;
    const std::int32_t i = ci[q], j = cj[q];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double approach = dvx * nx + dvy * ny;
    const double slip = dvx * tx + dvy * ty + omega[i] * r[i] + omega[j] * r[j];
    normal += fn_damp[q] * approach * dt;
    tangential -= fs_damp[q] * slip * dt;
    rolling -= m_damp[q] * (omega[i] - omega[j]) * dt;
  }
  return {released, hysteresis, kinks, normal, tangential, rolling};
}

// The work of every slot: blocks in parallel, then the blocks' sums in block order. The slots
// [0, split) and [split, size) (a pair list's bonded and unbonded runs) are blocked apart and
// shared out among the threads each as its force pass shares it, so that each thread reads the
// slots it wrote: read by the other core, they cost the next step's pass a transfer of every
// such cache line (two threads with the energy ledger ran no faster than one in that pass).
measure::ContactWorkSums contact_work(const ParticleSet& p, const ContactSlots& c,
                                      std::size_t split, double dt,
                                      std::vector<measure::ContactWorkSums>& blocks) {
  const std::size_t first_run = (split + kWorkBlock - 1) / kWorkBlock;
  const std::size_t count = first_run + (c.size - split + kWorkBlock - 1) / kWorkBlock;
  blocks.resize(count); // grows with the contact list only
  const auto block_work = [&](std::size_t b) {
    const std::size_t run_begin = b < first_run ? 0 : split,
                      run_end = b < first_run ? split : c.size;
    const std::size_t begin = run_begin + (b < first_run ? b : b - first_run) * kWorkBlock;
    blocks[b] = stretch_work(p, c, begin, std::min(run_end, begin + kWorkBlock), dt);
  };
  const auto runs = static_cast<std::int64_t>(first_run), n = static_cast<std::int64_t>(count);
#pragma omp parallel num_threads(thread_team(p.size()))
  {
#pragma omp for schedule(static) nowait
    for (std::int64_t b = 0; b < runs; ++b) block_work(static_cast<std::size_t>(b));
#pragma omp for schedule(static)
    for (std::int64_t b = runs; b < n; ++b) block_work(static_cast<std::size_t>(b));
  }
  measure::ContactWorkSums total;
  for (std::size_t b = 0; b < count; ++b) total.add(blocks[b]);
  return total;
}

} // namespace

// The work of this step's forces F_k over the step, F_k . v_k dt with the full-step velocity v_k
// (velocity Verlet applies F_k from v_{k-1/2} to v_{k+1/2}, whose mean is v_k). Sums in a fixed
// order (slots, then blocks of slots, then walls): the same for every thread count.
void Simulation::account_energy() {
  const ParticleSet& p = particles;
  const double dt = dt_;
  measure::EnergyLedger& e = energy;
  const contact::ContactWork& cw = pairs.work;
  const ContactSlots pair_slots{pairs.i.data(),    pairs.j.data(),       pairs.size(),
                                cw.fn_damp.data(), cw.fs_damp.data(),    cw.m_damp.data(),
                                cw.slip.data(),    cw.hysteresis.data(), cw.kink.data()};
  const ContactSlots bond_slots{bonds.i.data(),
                                bonds.j.data(),
                                bonds.size(),
                                bonds.fn_damp.data(),
                                bonds.fs_damp.data(),
                                bonds.m_damp.data(),
                                nullptr,
                                nullptr,
                                nullptr};
  e.add(contact_work(p, pair_slots, pairs.bonded_count, dt, work_blocks_));
  e.add(contact_work(p, bond_slots, bonds.size(), dt, work_blocks_));
  for (int w = 0; w < kWallCount; ++w) {
    const contact::WallContacts& wc = wall_contacts[w];
    const double sign = kWallInwardSign[w];
    const double ex = kWallIsVertical[w] ? sign : 0.0, ey = kWallIsVertical[w] ? 0.0 : sign;
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      e.slip += wc.work.slip[q];
      e.contact_kinks += wc.work.kink[q];
      if (wc.work.fn_damp[q] == 0.0 && wc.work.fs_damp[q] == 0.0) continue;
      const std::int32_t i = wc.particle[q];
      const double leaving = p.vx[i] * ex + p.vy[i] * ey - walls.velocity[w] * sign;
      const double slip = -p.vx[i] * ey + p.vy[i] * ex - p.omega[i] * p.r[i];
      e.dashpot_normal -= wc.work.fn_damp[q] * leaving * dt;
      e.dashpot_tangential -= wc.work.fs_damp[q] * slip * dt;
    }
    // Wall speed inward x the force of the disks on it: the work the wall does on them. The
    // wall moved by this speed x dt from the previous force pass to this one; over that move
    // velocity Verlet's springs do the trapezoid of their two end forces (their stored energy
    // changes by it), so the spring part is booked as that mean. The dashpot part is taken with
    // the speed it was evaluated with, as in its dissipation above.
    const double inward = walls.velocity[w] * sign;
    const double spring = 0.5 * (wall_spring_force_before_[w] + wall_spring_force_[w]);
    e.boundary_work += (spring + (wall_contact_force_[w] - wall_spring_force_[w])) * inward * dt;
  }
  if (!damping_fx_.empty())
    for (std::size_t i = 0; i < p.size(); ++i)
      e.local_damping -=
          (damping_fx_[i] * p.vx[i] + damping_fy_[i] * p.vy[i] + damping_t_[i] * p.omega[i]) * dt;
  if (fluid_ && fluid_->pushes_disks()) // else the fluid's work on the disks is exactly 0
    for (std::size_t i = 0; i < p.size(); ++i)
      e.fluid_work += (fluid_fx_[i] * p.vx[i] + fluid_fy_[i] * p.vy[i]) * dt;
}

double Simulation::wall_stress(int w) const {
  const double length = kWallIsVertical[w] ? walls.height() : walls.width();
  return walls.force[w] / (length * lz_);
}

double Simulation::mean_diameter() const {
  if (mean_diameter_ < 0.0) { // radii never change: computed once (the fluid asks every coupling)
    double sum = 0.0;
    for (double r : particles.r) sum += 2.0 * r;
    mean_diameter_ = particles.size() ? sum / static_cast<double>(particles.size()) : 0.0;
  }
  return mean_diameter_;
}

void Simulation::apply_servo() {
  for (int w = 0; w < kWallCount; ++w) {
    if (!servo.active[w]) continue;
    // How much the wall stress changes in one step per unit wall speed: the springs of the disks
    // touching it (k dt) and their dashpots (c, felt at once: with a small step they dominate,
    // and a gain from the springs alone makes the servo chatter).
    double response = 0.0;
    const contact::WallContacts& wc = wall_contacts[w];
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      if (wc.normal_force[q] <= 0.0) continue;
      const double mass = particles.mass[static_cast<std::size_t>(wc.particle[q])];
      response +=
          params_.wall_kn * dt_ + params_.damping_ratio * 2.0 * std::sqrt(mass * params_.wall_kn);
    }
    if (response == 0.0) response = params_.wall_kn * dt_; // an untouched wall: as if one disk
    const double length = kWallIsVertical[w] ? walls.height() : walls.width();
    // An undrained pore fluid stiffens the wall's response: moving it by dx changes the pore
    // volume by L dx L_z and the pressure on the wall by K_f dx / (n D), D the box size across it.
    if (fluid_ && !fluid_->drained()) {
      const double across = kWallIsVertical[w] ? walls.width() : walls.height();
      response += fluid_->bulk_modulus() * length * lz_ / (porosity() * across) * dt_;
    }
    const double gain = servo.alpha * length * lz_ / response;
    const double proportional = gain * (servo.target[w] - wall_stress(w));
    double& integral = servo.integral_velocity[w];
    if (servo.integral_active[w])
      integral = std::clamp(integral + servo.integral_gain * proportional, -servo.max_velocity,
                            servo.max_velocity);
    const double inward =
        std::clamp(proportional + integral, -servo.max_velocity, servo.max_velocity);
    walls.velocity[w] = kWallInwardSign[w] * inward;
  }
}

// The stiffness one disk contact (the stiffer of K_un and K_s) and one wall contact add to a
// disk's translational sum in characteristic_time.
namespace {
double pair_translational_stiffness(const contact::ContactParameters& k) {
  return std::max(k.kun, k.ks);
}
double wall_translational_stiffness(const contact::ContactParameters& k) {
  return std::max(k.wall_kn, k.wall_friction > 0 ? k.wall_ks : 0);
}
} // namespace

double Simulation::characteristic_time() const {
  DiskStiffness s;
  s.translational.assign(particles.size(), 0.0);
  s.rotational.assign(particles.size(), 0.0);
  const double kmax = pair_translational_stiffness(params_);
  const bool rolling = rolling_;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::int32_t i = pairs.i[q], j = pairs.j[q];
    const double dx = particles.x[j] - particles.x[i], dy = particles.y[j] - particles.y[i];
    const double rs = particles.r[i] + particles.r[j];
    if (dx * dx + dy * dy >= rs * rs) continue;
    const double kr =
        rolling ? contact::rolling_stiffness(params_.kn, params_.rolling_beta,
                                             contact::common_radius(particles.r[i], particles.r[j]))
                : 0.0;
    s.translational[i] += kmax;
    s.translational[j] += kmax;
    s.rotational[i] += params_.ks * particles.r[i] * particles.r[i] + kr;
    s.rotational[j] += params_.ks * particles.r[j] * particles.r[j] + kr;
  }
  for (std::size_t q = 0; q < bonds.size(); ++q) {
    const std::int32_t i = bonds.i[q], j = bonds.j[q];
    s.translational[i] += std::max(bonds.kn[q], bonds.ks[q]);
    s.translational[j] += std::max(bonds.kn[q], bonds.ks[q]);
    s.rotational[i] += bonds.ks[q] * particles.r[i] * particles.r[i] + bonds.kr[q];
    s.rotational[j] += bonds.ks[q] * particles.r[j] * particles.r[j] + bonds.kr[q];
  }
  const double kwall = wall_translational_stiffness(params_);
  for (int w = 0; w < kWallCount; ++w)
    for (const std::int32_t i : wall_contacts[w].particle) {
      const double centre = kWallIsVertical[w] ? particles.x[i] : particles.y[i];
      if (particles.r[i] - kWallInwardSign[w] * (centre - walls.position[w]) > 0.0) {
        s.translational[i] += kwall;
        if (params_.wall_friction > 0.0)
          s.rotational[i] += params_.wall_ks * particles.r[i] * particles.r[i];
      }
    }
  // Grid mode: a disk moving by dx changes the porosity of its cell by V_p dx / (d V_c) and so
  // the pressure gradient across it; the resulting spring on the disk is about
  // K_f V_p d / (n V_c dx_min) (physics.md §6.7: the undrained stiffness K_f / n).
  if (fluid_ && fluid_->grid()) {
    const fluid::GridSolver& g = *fluid_->grid();
    const double cell_w = walls.width() / g.nx(), cell_h = walls.height() / g.ny();
    const double k_f = fluid_->bulk_modulus() / std::max(porosity(), 0.05);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double r = particles.r[i];
      s.translational[i] +=
          k_f * std::numbers::pi * r * r * 2.0 * r / (cell_w * cell_h * std::min(cell_w, cell_h));
    }
  }
  // A free disk is treated as if it had one particle contact (it may meet one any time).
  double r_typ = particles.size() ? particles.r[0] : 0.0;
  for (double r : particles.r) r_typ = std::min(r_typ, r);
  return mhdem::characteristic_time(particles, s, std::max(kmax, kwall),
                                    params_.ks * r_typ * r_typ);
}

double Simulation::single_contact_time(std::size_t i, contact::ContactKind kind) const {
  const double r = particles.r[i], inertia = 1.0 / particles.inv_inertia[i];
  double k = 0.0, krot = 0.0;
  if (kind == contact::ContactKind::disk_pair) {
    k = pair_translational_stiffness(params_);
    krot = params_.ks * r * r +
           (rolling_ ? contact::rolling_stiffness(params_.kn, params_.rolling_beta, r) : 0.0);
  } else {
    k = wall_translational_stiffness(params_);
    krot = params_.wall_friction > 0.0 ? params_.wall_ks * r * r : 0.0;
  }
  // As characteristic_time's fallbacks: no rotational spring counts as one disk contact's
  // shear spring at the smallest radius (r itself for the smallest disk).
  if (!(krot > 0.0)) krot = params_.ks * r * r;
  double t = std::sqrt(particles.mass[i] / k);
  if (krot > 0.0) t = std::min(t, std::sqrt(inertia / krot));
  return t;
}

double Simulation::automatic_time_step() const {
  return safety_ * characteristic_time();
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double v2 = particles.vx[i] * particles.vx[i] + particles.vy[i] * particles.vy[i];
    e += 0.5 * particles.mass[i] * v2 +
         0.5 * particles.omega[i] * particles.omega[i] / particles.inv_inertia[i];
  }
  return e;
}

double Simulation::elastic_energy() const {
  double e = 0.0;
  const bool rolling = rolling_;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::int32_t i = pairs.i[q], j = pairs.j[q];
    const double dx = particles.x[j] - particles.x[i], dy = particles.y[j] - particles.y[i];
    const double overlap = particles.r[i] + particles.r[j] - std::sqrt(dx * dx + dy * dy);
    if (overlap <= 0.0) continue;
    const double dmax = std::max(pairs.history.delta_max[q], overlap);
    const double delta0 = dmax * (1.0 - params_.kn / params_.kun);
    const double stretch = std::max(0.0, overlap - delta0);
    e += 0.5 * params_.kun * stretch * stretch;
    const double fs = pairs.history.shear_force[q];
    e += 0.5 * fs * fs / params_.ks;
    if (rolling) {
      const double km = contact::rolling_stiffness(
          params_.kn, params_.rolling_beta, contact::common_radius(particles.r[i], particles.r[j]));
      const double m = pairs.history.rolling_moment[q];
      e += 0.5 * m * m / km;
    }
  }
  for (int w = 0; w < kWallCount; ++w) {
    const contact::WallContacts& wc = wall_contacts[w];
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      const std::int32_t i = wc.particle[q];
      const double centre = kWallIsVertical[w] ? particles.x[i] : particles.y[i];
      const double overlap = particles.r[i] - kWallInwardSign[w] * (centre - walls.position[w]);
      if (overlap <= 0.0) continue;
      e += 0.5 * params_.wall_kn * overlap * overlap;
      if (params_.wall_ks > 0.0) e += 0.5 * wc.shear_force[q] * wc.shear_force[q] / params_.wall_ks;
    }
  }
  for (std::size_t q = 0; q < bonds.size(); ++q) {
    const double fn = bonds.kn[q] * bonds.normal_displacement[q];
    e += 0.5 * fn * fn / bonds.kn[q] +
         0.5 * bonds.shear_force[q] * bonds.shear_force[q] / bonds.ks[q] +
         0.5 * bonds.moment[q] * bonds.moment[q] / bonds.kr[q];
  }
  return e;
}

double Simulation::solid_area() const {
  if (solid_area_ < 0.0) { // radii never change: computed once
    double a = 0.0;
    for (double r : particles.r) a += r * r;
    solid_area_ = std::numbers::pi * a;
  }
  return solid_area_;
}

double Simulation::unbalanced_force_ratio() const {
  double net = 0.0, contact_sum = 0.0;
  std::int64_t contacts = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    net += std::hypot(particles.fx[i], particles.fy[i]);
  for (std::size_t q = 0; q < pairs.size(); ++q)
    if (pairs.normal_force[q] > 0.0) {
      contact_sum += std::hypot(pairs.normal_force[q], pairs.shear_force_total[q]);
      ++contacts;
    }
  for (std::size_t q = 0; q < bonds.size(); ++q) { // bonds carry contact force too
    contact_sum += std::hypot(bonds.normal_force[q], bonds.shear_force[q]);
    ++contacts;
  }
  for (const auto& wc : wall_contacts)
    for (std::size_t q = 0; q < wc.particle.size(); ++q)
      if (wc.normal_force[q] > 0.0) {
        contact_sum += std::hypot(wc.normal_force[q], wc.shear_force_total[q]);
        ++contacts;
      }
  if (contacts == 0 || particles.size() == 0) return net > 0.0 ? 1.0 : 0.0;
  return (net / static_cast<double>(particles.size())) /
         (contact_sum / static_cast<double>(contacts));
}

std::int64_t Simulation::contact_count() const {
  return pairs.active_count();
}

std::int64_t Simulation::wall_contact_count() const {
  std::int64_t n = 0;
  for (const auto& wc : wall_contacts)
    for (double f : wc.normal_force) n += f > 0.0 ? 1 : 0;
  return n;
}

Snapshot Simulation::snapshot(const std::string& label, const std::string& stage) const {
  Snapshot s;
  s.label = label;
  s.stage = stage;
  s.time = time;
  s.step = step_count;
  const std::size_t n = particles.size();
  std::vector<std::size_t> slot_of_id(n);
  for (std::size_t k = 0; k < n; ++k) slot_of_id[static_cast<std::size_t>(particles.id[k])] = k;
  ParticleSnapshot& ps = s.particles;
  for (auto* v : {&ps.x, &ps.y, &ps.r, &ps.vx, &ps.vy, &ps.omega, &ps.fx, &ps.fy, &ps.torque})
    v->resize(n);
  ps.id.resize(n);
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t k = slot_of_id[id];
    ps.id[id] = static_cast<std::int64_t>(id);
    ps.x[id] = particles.x[k];
    ps.y[id] = particles.y[k];
    ps.r[id] = particles.r[k];
    ps.vx[id] = particles.vx[k];
    ps.vy[id] = particles.vy[k];
    ps.omega[id] = particles.omega[k];
    ps.fx[id] = particles.fx[k];
    ps.fy[id] = particles.fy[k];
    ps.torque[id] = particles.torque[k];
  }
  s.contacts = contact_snapshot();
  BondSnapshot& bs = s.bonds;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    bs.i.push_back(particles.id[bonds.i[b]]);
    bs.j.push_back(particles.id[bonds.j[b]]);
    bs.fn.push_back(bonds.normal_force[b]);
    bs.fs.push_back(bonds.shear_force[b]);
    bs.moment.push_back(bonds.moment[b]);
    bs.width.push_back(bonds.width[b]);
    bs.thickness.push_back(bonds.mean_thickness[b]);
    bs.normal_strain_rate.push_back(bonds.normal_strain_rate[b]);
    bs.shear_strain_rate.push_back(bonds.shear_strain_rate[b]);
  }
  s.walls.position = walls.position;
  s.walls.velocity = walls.velocity;
  s.walls.force = walls.force;
  return s;
}

ContactSnapshot Simulation::contact_snapshot() const {
  ContactSnapshot cs;
  auto push = [&](std::int64_t i, std::int64_t j, double fn, double fs, double m, double ov,
                  double nx, double ny, bool bonded) {
    cs.i.push_back(i);
    cs.j.push_back(j);
    cs.fn.push_back(fn);
    cs.fs.push_back(fs);
    cs.moment.push_back(m);
    cs.overlap.push_back(ov);
    cs.nx.push_back(nx);
    cs.ny.push_back(ny);
    cs.bonded.push_back(bonded ? 1 : 0);
  };
  // The bond part of each bonded pair, keyed by pair slot (every bonded pair is in the pair list).
  std::vector<std::int64_t> bond_of_pair(pairs.size(), -1);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const std::int64_t slot = pairs.find(bonds.i[b], bonds.j[b]);
    if (slot >= 0) bond_of_pair[static_cast<std::size_t>(slot)] = static_cast<std::int64_t>(b);
  }
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::int64_t b = bond_of_pair[q];
    if (b < 0 && pairs.normal_force[q] == 0.0 && pairs.shear_force_total[q] == 0.0) continue;
    const std::int32_t i = pairs.i[q], j = pairs.j[q];
    const double dx = particles.x[j] - particles.x[i], dy = particles.y[j] - particles.y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    double fn = pairs.normal_force[q], fs = pairs.shear_force_total[q], m = pairs.moment_total[q];
    if (b >= 0) {
      const auto k = static_cast<std::size_t>(b);
      fn += bonds.normal_force[k];
      fs += bonds.shear_force[k];
      m += bonds.moment[k];
    }
    push(particles.id[i], particles.id[j], fn, fs, m, particles.r[i] + particles.r[j] - d, dx / d,
         dy / d, b >= 0);
  }
  for (int w = 0; w < kWallCount; ++w) {
    const auto& wc = wall_contacts[w];
    for (std::size_t q = 0; q < wc.particle.size(); ++q) {
      if (wc.normal_force[q] == 0.0) continue;
      const std::int32_t i = wc.particle[q];
      const double centre = kWallIsVertical[w] ? particles.x[i] : particles.y[i];
      const double ov = particles.r[i] - kWallInwardSign[w] * (centre - walls.position[w]);
      const double nx = kWallIsVertical[w] ? -kWallInwardSign[w] : 0.0;
      const double ny = kWallIsVertical[w] ? 0.0 : -kWallInwardSign[w];
      push(particles.id[i], -1 - w, wc.normal_force[q], wc.shear_force_total[q], 0.0, ov, nx, ny,
           false);
    }
  }
  return cs;
}

} // namespace mhdem
