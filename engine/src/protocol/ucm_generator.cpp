#include "protocol/ucm_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/particle_generator.hpp"
#include "mhdem/errors.hpp"

namespace mhdem::protocol {

namespace {

constexpr std::int64_t kRelaxSteps = 20000; // bound on each layer's relaxation

double area_below(double yc, double r, double t) {
  const double h = std::clamp(t - (yc - r), 0.0, 2.0 * r); // height of the segment below t
  return r * r * std::acos((r - h) / r) - (r - h) * std::sqrt(std::max(0.0, 2.0 * r * h - h * h));
}

double disks_area(const std::vector<double>& radii) {
  double a = 0.0;
  for (double r : radii) a += std::numbers::pi * r * r;
  return a;
}

// Relaxes a stack of layers under a top wall that is driven down to `target_top`. The run's lap
// timer goes with the stack, so that generation steps are attributed like any other.
// `progress(layer_steps, f)`: f the share of this layer done (0.9 for its compaction by
// the wall's travel, then 0.1 for the relaxation).
InitialParticles compact(const Scene& base, const Stage& st, const InitialParticles& disks,
                         const Box& box, double target_top, std::int64_t& steps,
                         StepTimings& timings, const UcmProgress& progress) {
  Scene scene = base;
  scene.box = box;
  // The specimen is built dry and unbonded: pore fluid and bonds enter at later stages.
  scene.effects.pore_fluid = false;
  scene.effects.bonds = false;
  Simulation sim(scene, disks);
  sim.timings = timings;
  sim.timings.lap(StepPhase::control);
  sim.set_local_damping(st.local_damping);
  sim.set_friction(std::isnan(st.friction) ? base.particle.friction : st.friction);
  sim.walls.velocity[kTop] = -st.ucm.compaction_speed;
  const std::int64_t budget = st.max_steps;
  std::int64_t n = 0;
  const double start_top = sim.walls.position[kTop];
  while (sim.walls.position[kTop] > target_top) {
    if (++n > budget) throw RunError("stage '" + st.name + "': UCM compaction exceeded max_steps");
    const double next = sim.walls.position[kTop] - st.ucm.compaction_speed * sim.time_step();
    if (next <= target_top) // land exactly on the target height
      sim.walls.velocity[kTop] = -(sim.walls.position[kTop] - target_top) / sim.time_step();
    sim.step();
    if (progress && n % kUcmProgressEvery == 0)
      progress(n,
               0.9 * std::clamp((start_top - sim.walls.position[kTop]) / (start_top - target_top),
                                0.0, 1.0));
  }
  sim.walls.velocity = {};
  sim.walls.position[kTop] = target_top;
  // Relax under the fixed top wall. Without gravity, disks of an undercompacted (unjammed)
  // layer can rattle for ever, so the relaxation is also bounded by kRelaxSteps.
  for (std::int64_t k = 1; k <= kRelaxSteps; ++k) {
    if (++n > budget) throw RunError("stage '" + st.name + "': UCM generation exceeded max_steps");
    sim.step();
    if (k % 50 == 0 && sim.unbalanced_force_ratio() <= st.ucm.layer_unbalanced_force_ratio) break;
    if (progress && n % kUcmProgressEvery == 0)
      progress(n, 0.9 + 0.1 * static_cast<double>(k) / kRelaxSteps);
  }
  steps += n;
  sim.timings.lap(StepPhase::control);
  timings = sim.timings;
  const Snapshot snap = sim.snapshot("", "");
  InitialParticles out;
  out.x = snap.particles.x;
  out.y = snap.particles.y;
  out.r = snap.particles.r;
  return out;
}

} // namespace

double solid_area_in_band(const ParticleSet& p, double y_low, double y_high) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    a += area_below(p.y[i], p.r[i], y_high) - area_below(p.y[i], p.r[i], y_low);
  return a;
}

UcmReport generate_ucm(const Scene& scene, const Stage& st, Simulation& sim,
                       const UcmProgress& progress) {
  const UcmSettings& u = st.ucm;
  // Radii in a seeded random order, so that every layer has the same size distribution.
  std::vector<double> radii = sim.particles.r;
  std::mt19937_64 rng(scene.seed ^ 0x5543'4d00ULL);
  for (std::size_t k = radii.size(); k > 1; --k)
    std::swap(radii[k - 1], radii[static_cast<std::size_t>(unit_uniform(rng) * k)]);

  const double solid = disks_area(radii);
  const double width = std::sqrt(solid * (1.0 + u.void_ratio) / u.aspect_ratio);
  const std::size_t n = radii.size();
  const int layers = std::max(1, u.layers);
  InitialParticles stack;
  double top = 0.0, stack_solid = 0.0;
  UcmReport report;
  // Layer k compacts a stack of k layers: its share of the work is k / (1 + 2 + ... + layers).
  const double total_weight = 0.5 * layers * (layers + 1);
  double done_weight = 0.0;
  for (int layer = 1; layer <= layers; ++layer) {
    const std::size_t from = n * static_cast<std::size_t>(layer - 1) / layers;
    const std::size_t to = n * static_cast<std::size_t>(layer) / layers;
    std::vector<double> layer_radii(radii.begin() + from, radii.begin() + to);
    std::sort(layer_radii.begin(), layer_radii.end(), std::greater<>()); // largest placed first
    const double layer_solid = disks_area(layer_radii);
    // A loose strip (solid fraction ~0.45) above the stack.
    const double strip = layer_solid / (0.45 * width);
    const InitialParticles loose = place_disks(layer_radii, {0.0, width, top, top + strip}, rng);
    stack.x.insert(stack.x.end(), loose.x.begin(), loose.x.end());
    stack.y.insert(stack.y.end(), loose.y.begin(), loose.y.end());
    stack.r.insert(stack.r.end(), loose.r.begin(), loose.r.end());
    stack_solid += layer_solid;
    const double under =
        layers > 1 ? u.undercompaction *
                         std::pow(1.0 - static_cast<double>(layer - 1) / (layers - 1), u.exponent)
                   : 0.0;
    const double target_top = stack_solid * (1.0 + u.void_ratio * (1.0 + under)) / width;
    const UcmProgress layer_progress =
        progress ? UcmProgress([&](std::int64_t layer_steps, double f) {
          progress(report.steps + layer_steps, (done_weight + layer * f) / total_weight);
        })
                 : UcmProgress{};
    stack = compact(scene, st, stack, {0.0, width, 0.0, top + strip}, target_top, report.steps,
                    sim.timings, layer_progress);
    done_weight += layer;
    top = target_top;
  }
  Scene final_scene = scene;
  final_scene.box = {0.0, width, 0.0, top};
  const double t = sim.time;
  const std::int64_t steps = sim.step_count;
  const StepTimings timings = sim.timings; // the run's lap timer outlives the generated state
  sim = Simulation(final_scene, stack);
  sim.timings = timings;
  sim.timings.lap(StepPhase::control);
  sim.time = t;
  sim.step_count = steps + report.steps;

  report.void_ratio = (width * top - solid) / solid;
  // Strips over the interior: one mean diameter next to the bottom and top walls is left out,
  // because a flat wall leaves a looser band of its own (the wall effect) whatever the method.
  const double margin = sim.mean_diameter();
  const double span = top - 2.0 * margin;
  for (int k = 0; k < layers; ++k) {
    const double lo = margin + span * k / layers, hi = margin + span * (k + 1) / layers;
    const double s = solid_area_in_band(sim.particles, lo, hi);
    report.layer_void_ratio.push_back((width * (hi - lo) - s) / s);
  }
  return report;
}

} // namespace mhdem::protocol
