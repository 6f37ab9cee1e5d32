#include "cases/terzaghi_case.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "core/particle_generator.hpp"
#include "fluid/drag_law.hpp"
#include "material/seawater_eos.hpp"
#include "mhdem/results.hpp"
#include "sim/progress.hpp"
#include "sim/stage_runner.hpp"

namespace mhdem::cases {
namespace {

constexpr double kPi = std::numbers::pi;

struct NullSink : ResultSink {
  void begin(const std::string&, const Provenance&, const std::vector<SeriesChannel>&) override {}
  void append_series(const std::vector<double>&) override {}
  void write_snapshot(const Snapshot&) override {}
  void set_summary(const std::string&, double) override {}
  void write_table(const std::string&, const std::vector<TableColumn>&) override {}
  void finish() override {}
};

void run_on(Simulation& sim, const Scene& base, std::vector<Stage> stages) {
  Scene s = base;
  s.stages = std::move(stages);
  NullSink sink;
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
}

// Preparation only: local damping, low friction for a dense packing.
Stage packing_stage(const std::string& name, double stress_tolerance) {
  Stage c;
  c.name = name;
  c.kind = StageKind::consolidate;
  c.stress = kTerzaghiEffectiveStress;
  c.friction = 0.1;
  c.local_damping = 0.7;
  c.stress_tolerance = stress_tolerance;
  c.end.unbalanced_force_ratio = 1e-4;
  c.max_steps = 2000000;
  return c;
}

// The interphase coefficient of a cell as grid_solver.cpp computes it, at zero slip (the Ergun
// inertial term is < 1e-4 of the viscous one at the seepage velocities here).
double solver_beta(const GridFluidParameters& g, double porosity, double density,
                   double mean_diameter) {
  const double n_drag = fluid::drag_porosity(g.drag_porosity, porosity);
  return fluid::mixture_drag_coefficient(
      fluid::interphase_coefficient(n_drag, density, g.viscosity, mean_diameter, 0.0), n_drag,
      porosity);
}

} // namespace

Scene terzaghi_column_scene() {
  Scene s;
  s.name = "terzaghi";
  s.box = {0.0, 0.16, 0.0, 0.36}; // 680 disks of 6-9 mm at 53 %, packed to ~0.118 x 0.316 m
  s.particles.count = 680;        // ~34 disks per cell
  s.particles.packing_fraction = 0.5;
  s.wall.kn = 2.0e10; // a rigid ring
  s.effects.viscous_damping = true;
  s.effects.bonds = true;
  s.effects.pore_fluid = true;
  s.fluid.mode = FluidMode::grid;
  s.fluid.grid.nx = 1;
  s.fluid.grid.ny = kTerzaghiCells;
  s.fluid.grid.viscosity = kTerzaghiViscosity;
  s.fluid.grid.sides = {SideCondition::no_flow, SideCondition::no_flow, SideCondition::no_flow,
                        SideCondition::drained};
  s.fluid.grid.drained_pressure = s.fluid.pressure;
  s.outputs.series_every = 100000;
  s.outputs.snapshot_at_stage_end = false;
  s.outputs.snapshot_at_start = false;
  return s;
}

Simulation terzaghi_bonded_column(const Scene& scene, unsigned seed, std::FILE* log) {
  Scene dry = scene;
  dry.effects.pore_fluid = false;
  dry.effects.bonds = false;
  dry.wall.kn = WallMaterial{}.kn; // the default walls: the packing is built fast
  Simulation packer(dry, generate_particles(scene.particles, scene.box, seed));
  packer.servo.max_velocity = 0.5;
  run_on(packer, dry, {packing_stage("pack", 0.01)});
  std::vector<bool> keep(packer.particles.size(), true);
  for (int attempt = 0;; ++attempt) {
    InitialParticles init;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    std::vector<std::size_t> slot_of; // input index -> packer slot
    for (std::size_t i = 0; i < packer.particles.size(); ++i) {
      if (!keep[i]) continue;
      const double x = packer.particles.x[i], y = packer.particles.y[i], r = packer.particles.r[i];
      init.x.push_back(x);
      init.y.push_back(y);
      init.r.push_back(r);
      slot_of.push_back(i);
      x0 = std::min(x0, x - r), x1 = std::max(x1, x + r);
      y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
    }
    Scene wet = scene;
    wet.box = {x0, x1, y0, y1}; // the walls just touch the packing
    Simulation sim(wet, init);
    Stage bond;
    bond.name = "bond";
    bond.kind = StageKind::activate_bonds;
    bond.bonding.max_gap = 5e-4; // < half the skin (0.4 r_min = 1.2 mm)
    Stage relax;
    relax.name = "relax";
    relax.kind = StageKind::relax;
    relax.local_damping = 0.7;
    relax.end.unbalanced_force_ratio = 1e-6;
    relax.max_steps = 2000000;
    run_on(sim, wet, {packing_stage("settle", 0.05), bond, relax});
    std::vector<int> bonds_of(sim.particles.size(), 0);
    for (std::size_t q = 0; q < sim.bonds.size(); ++q)
      ++bonds_of[sim.bonds.i[q]], ++bonds_of[sim.bonds.j[q]];
    int loose = 0;
    for (std::size_t k = 0; k < sim.particles.size(); ++k)
      if (bonds_of[k] == 0) {
        keep[slot_of[static_cast<std::size_t>(sim.particles.id[k])]] = false;
        ++loose;
      }
    if (loose == 0 || attempt == 2) return sim;
    if (log)
      std::fprintf(log, "Terzaghi: %d disk(s) without a bond dropped, column rebuilt\n", loose);
  }
}

double terzaghi_excess(double z_over_h, double tv) {
  double u = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double big_m = kPi * (2 * m + 1) / 2;
    u += 2.0 / big_m * std::sin(big_m * z_over_h) * std::exp(-big_m * big_m * tv);
  }
  return u;
}

double terzaghi_degree(double tv) {
  double remaining = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double big_m = kPi * (2 * m + 1) / 2;
    remaining += 2.0 / (big_m * big_m) * std::exp(-big_m * big_m * tv);
  }
  return 1.0 - remaining;
}

// Face values as in GridSolver::compute_face_coefficients (arithmetic means of the two cells; one
// cell on the drained side, half a cell away): the column's resistance from the base cell centre
// to the drain is sum_f spacing_f/k_f.
ColumnPermeability column_permeability(const Simulation& column, const GridFluidParameters& g,
                                       double density) {
  const fluid::GridSolver& grid = *column.pore_fluid()->grid();
  const int ny = grid.ny();
  const double dy = column.walls.height() / ny, y0 = column.walls.position[kBottom];
  std::vector<double> diameter_sum(ny, 0.0), count(ny, 0.0);
  for (std::size_t i = 0; i < column.particles.size(); ++i) {
    const int c = std::clamp(static_cast<int>((column.particles.y[i] - y0) / dy), 0, ny - 1);
    diameter_sum[c] += 2.0 * column.particles.r[i];
    count[c] += 1.0;
  }
  const std::vector<double>& n = grid.cell_porosity();
  std::vector<double> beta(ny);
  double n_bed = 0.0;
  for (int c = 0; c < ny; ++c) {
    beta[c] = solver_beta(g, n[c], density, diameter_sum[c] / count[c]);
    n_bed += n[c] / ny;
  }
  double resistance = 0.0; // [m / m^2]
  for (int c = 0; c + 1 < ny; ++c) {
    const double nf = 0.5 * (n[c] + n[c + 1]), bf = 0.5 * (beta[c] + beta[c + 1]);
    resistance += dy * bf / (g.viscosity * nf * nf);
  }
  resistance += 0.5 * dy * beta[ny - 1] / (g.viscosity * n[ny - 1] * n[ny - 1]);
  const double k_bed =
      g.viscosity * n_bed * n_bed / solver_beta(g, n_bed, density, column.mean_diameter());
  return {k_bed, (ny - 0.5) * dy / resistance};
}

double load_ramp_fraction(double t, double duration) {
  return t >= duration ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / duration));
}

BaseLoad::BaseLoad(Simulation& sim, double ramp, double local_damping)
    : sim_(sim)
    , ramp_(ramp)
    , start_(sim.time)
    , base_(sim.wall_stress(kBottom)) {
  sim.walls.velocity = {};
  sim.servo.active = {};
  sim.servo.active[kBottom] = true;
  sim.servo.integral_active[kBottom] = true;
  sim.servo.integral_velocity = {};
  sim.servo.integral_gain = 0.01;
  sim.set_local_damping(local_damping);
}

void BaseLoad::step() {
  sim_.servo.target[kBottom] = base_ + kTerzaghiLoad * load_ramp_fraction(elapsed(), ramp_);
  sim_.step();
}

TerzaghiCoefficients terzaghi_coefficients(const Scene& scene, const Simulation& column) {
  TerzaghiCoefficients c;
  const material::SeawaterEos eos(scene.fluid.eos);
  c.pore_pressure = scene.fluid.pressure;
  c.fluid_modulus = eos.bulk_modulus(c.pore_pressure + 0.5 * kTerzaghiLoad);
  c.fluid_density = eos.density(c.pore_pressure);
  c.height = column.walls.height();
  for (double n : column.pore_fluid()->grid()->cell_porosity()) c.porosity += n / kTerzaghiCells;

  // M = d sigma'/d eps_z is a static property of the elastic (bonded) skeleton, so local damping
  // only shortens the ring-down (an undamped run, 4x longer, gives M 0.5 % lower).
  Simulation drained = column;
  drained.set_drained(true);
  const double ramp_drained = 2e-3;
  double last_height = c.height;
  BaseLoad load(drained, ramp_drained, 0.7);
  while (load.elapsed() < 0.05) {
    load.step();
    if (++c.drained_steps % 1000 != 0 || load.elapsed() < ramp_drained) continue;
    const double h = drained.walls.height(), change = std::abs(last_height - h);
    last_height = h;
    // < 1e-5 of the compression per 1000 steps
    c.drained_settled = change < 1e-5 * (c.height - h);
    if (c.drained_settled) break;
  }
  const double strain_drained = (c.height - drained.walls.height()) / c.height;
  c.constrained_modulus = kTerzaghiLoad / strain_drained;

  const GridFluidParameters& g = scene.fluid.grid;
  c.permeability = column_permeability(column, g, c.fluid_density);
  const double storage = 1.0 / c.constrained_modulus + c.porosity / c.fluid_modulus;
  c.cv = c.permeability.series / (g.viscosity * storage);
  c.time_scale = c.height * c.height / c.cv;
  c.u0_theory = kTerzaghiLoad / (1.0 + c.porosity * c.constrained_modulus / c.fluid_modulus);
  return c;
}

} // namespace mhdem::cases
