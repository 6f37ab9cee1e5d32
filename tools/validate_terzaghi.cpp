// Terzaghi 1D consolidation of a bonded DEM bed in the gridded fluid (physics.md §6.8b), a copy
// of the set-up of tests/validation/test_terzaghi.cpp (680 disks, 1 x 10 cells, drained top,
// stiff walls, load through the base, c_v from the solver's own permeability and the drained
// constrained modulus, u/u0 against Skempton's u0 from the same measured M, n and K_f). This tool
// writes the curves the figure shows, whatever they are.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/particle_generator.hpp"
#include "fluid/drag_law.hpp"
#include "material/seawater_eos.hpp"
#include "mhdem/results.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"
#include "sim/stage_runner.hpp"
#include "validate.hpp"

namespace mhdem::tools {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kViscosity = 8.0;
constexpr double kEffectiveStress = 1.0e6;
constexpr double kLoad = 1.0e5;
constexpr int kCells = 10; // cells 4.2 d tall, as in the test

struct NullSink : ResultSink {
  void begin(const std::string&, const Provenance&, const std::vector<SeriesChannel>&) override {}
  void append_series(const std::vector<double>&) override {}
  void write_snapshot(const Snapshot&) override {}
  void set_summary(const std::string&, double) override {}
  void write_table(const std::string&, const std::vector<TableColumn>&) override {}
  void finish() override {}
};

Scene column_scene() {
  Scene s;
  s.name = "terzaghi";
  s.box = {0.0, 0.16, 0.0, 0.36};
  s.particles.count = 680;
  s.particles.packing_fraction = 0.5;
  s.wall.kn = 2.0e10;
  s.effects.viscous_damping = true;
  s.effects.bonds = true;
  s.effects.pore_fluid = true;
  s.fluid.mode = FluidMode::grid;
  s.fluid.grid.nx = 1;
  s.fluid.grid.ny = kCells;
  s.fluid.grid.viscosity = kViscosity;
  s.fluid.grid.sides = {SideCondition::no_flow, SideCondition::no_flow, SideCondition::no_flow,
                        SideCondition::drained};
  s.fluid.grid.drained_pressure = s.fluid.pressure;
  s.outputs.series_every = 100000;
  s.outputs.snapshot_at_stage_end = false;
  s.outputs.snapshot_at_start = false;
  return s;
}

void run_on(Simulation& sim, const Scene& base, std::vector<Stage> stages) {
  Scene s = base;
  s.stages = std::move(stages);
  NullSink sink;
  sink.begin("", {}, {}); // NullSink ignores the channels
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
}

Stage packing_stage(const std::string& name, double stress_tolerance) {
  Stage c;
  c.name = name;
  c.kind = StageKind::consolidate;
  c.stress = kEffectiveStress;
  c.friction = 0.1;
  c.local_damping = 0.7;
  c.stress_tolerance = stress_tolerance;
  c.end.unbalanced_force_ratio = 1e-4;
  c.max_steps = 2000000;
  return c;
}

Simulation bonded_column(const Scene& scene, unsigned seed) {
  Scene dry = scene;
  dry.effects.pore_fluid = false;
  dry.effects.bonds = false;
  dry.wall.kn = WallMaterial{}.kn;
  Simulation packer(dry, generate_particles(scene.particles, scene.box, seed));
  packer.servo.max_velocity = 0.5;
  run_on(packer, dry, {packing_stage("pack", 0.01)});
  std::vector<bool> keep(packer.particles.size(), true);
  for (int attempt = 0;; ++attempt) {
    InitialParticles init;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    std::vector<std::size_t> slot_of;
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
    wet.box = {x0, x1, y0, y1};
    Simulation sim(wet, init);
    Stage bond;
    bond.name = "bond";
    bond.kind = StageKind::activate_bonds;
    bond.bonding.max_gap = 5e-4;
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

double solver_beta(const GridFluidParameters& g, double porosity, double density,
                   double mean_diameter) {
  const double n_drag = fluid::drag_porosity(g.drag_porosity, porosity);
  return fluid::mixture_drag_coefficient(
      fluid::interphase_coefficient(n_drag, density, g.viscosity, mean_diameter, 0.0), n_drag,
      porosity);
}

double column_permeability(const Simulation& sim, const GridFluidParameters& g, double density) {
  const fluid::GridSolver& grid = *sim.pore_fluid()->grid();
  const int ny = grid.ny();
  const double dy = sim.walls.height() / ny, y0 = sim.walls.position[kBottom];
  std::vector<double> diameter_sum(ny, 0.0), count(ny, 0.0);
  for (std::size_t i = 0; i < sim.particles.size(); ++i) {
    const int c = std::clamp(static_cast<int>((sim.particles.y[i] - y0) / dy), 0, ny - 1);
    diameter_sum[c] += 2.0 * sim.particles.r[i];
    count[c] += 1.0;
  }
  const std::vector<double>& n = grid.cell_porosity();
  std::vector<double> beta(ny);
  for (int c = 0; c < ny; ++c) beta[c] = solver_beta(g, n[c], density, diameter_sum[c] / count[c]);
  double resistance = 0.0;
  for (int c = 0; c + 1 < ny; ++c) {
    const double nf = 0.5 * (n[c] + n[c + 1]), bf = 0.5 * (beta[c] + beta[c + 1]);
    resistance += dy * bf / (g.viscosity * nf * nf);
  }
  resistance += 0.5 * dy * beta[ny - 1] / (g.viscosity * n[ny - 1] * n[ny - 1]);
  return (ny - 0.5) * dy / resistance;
}

double ramp_fraction(double t, double duration) {
  return t >= duration ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / duration));
}

template <typename EachStep>
void load_through_the_base(Simulation& sim, double ramp, double end_time, double local_damping,
                           EachStep&& each_step) {
  const double start = sim.time, base = sim.wall_stress(kBottom);
  sim.walls.velocity = {};
  sim.servo.active = {};
  sim.servo.active[kBottom] = true;
  sim.servo.integral_active[kBottom] = true;
  sim.servo.integral_velocity = {};
  sim.servo.integral_gain = 0.01;
  sim.set_local_damping(local_damping);
  while (sim.time - start < end_time) {
    sim.servo.target[kBottom] = base + kLoad * ramp_fraction(sim.time - start, ramp);
    sim.step();
    if (!each_step(sim.time - start, sim.wall_stress(kBottom) - base)) break;
  }
}

} // namespace

void write_terzaghi(std::FILE* out, unsigned seed) {
  const Scene scene = column_scene();
  const GridFluidParameters& g = scene.fluid.grid;
  const double p0 = scene.fluid.pressure;
  const material::SeawaterEos eos(scene.fluid.eos);
  const double k_f = eos.bulk_modulus(p0 + 0.5 * kLoad), rho_f = eos.density(p0);
  const Simulation column = bonded_column(scene, seed);
  const double height = column.walls.height(), dy = height / kCells;
  double n_bed = 0.0;
  for (double n : column.pore_fluid()->grid()->cell_porosity()) n_bed += n / kCells;

  Simulation drained = column;
  drained.set_drained(true);
  const double ramp_drained = 2e-3;
  double last_height = height;
  std::int64_t steps = 0;
  bool settled = false;
  load_through_the_base(drained, ramp_drained, 0.05, 0.7, [&](double t, double) {
    if (++steps % 1000 != 0 || t < ramp_drained) return true;
    const double h = drained.walls.height(), change = std::abs(last_height - h);
    last_height = h;
    settled = change < 1e-5 * (height - h);
    return !settled;
  });
  if (!settled) throw std::runtime_error("terzaghi: the drained column did not settle");
  const double modulus = kLoad / ((height - drained.walls.height()) / height);
  const double k = column_permeability(column, g, rho_f);
  const double cv = k / (g.viscosity * (1.0 / modulus + n_bed / k_f));
  const double t_c = height * height / cv;
  const double u0_theory = kLoad / (1.0 + n_bed * modulus / k_f);

  std::fprintf(out, "kind,name,tv,z_over_h,dem,theory\n");
  std::fprintf(out, "param,disks,,,%zu,\nparam,bonds,,,%zu,\n", column.particles.size(),
               column.bonds.size());
  std::fprintf(out, "param,height_m,,,%.9g,\nparam,porosity,,,%.9g,\n", height, n_bed);
  std::fprintf(out, "param,constrained_modulus_Pa,,,%.9g,\nparam,fluid_bulk_modulus_Pa,,,%.9g,\n",
               modulus, k_f);
  std::fprintf(out, "param,permeability_m2,,,%.9g,\nparam,cv_m2_s,,,%.9g,\n", k, cv);

  Simulation sim = column;
  sim.set_drained(false);
  const fluid::GridSolver& grid = *sim.pore_fluid()->grid();
  const double ramp = 0.05 * t_c;
  const std::vector<double> checks = {0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0};
  std::size_t next = 0;
  double deficit = 0.0, u0 = NAN;
  load_through_the_base(sim, ramp, 2.0 * t_c, 0.0, [&](double t, double applied) {
    deficit += (1.0 - applied / kLoad) * sim.time_step();
    if (std::isnan(u0) && t >= ramp) {
      u0 = grid.cell_pressure()[0] - p0;
      std::fprintf(out, "param,u0_Pa,,,%.9g,%.9g\n", u0, u0_theory);
    }
    if (t < ramp) return true;
    const double tv = (t - deficit) * cv / (height * height);
    if (tv < checks[next]) return true;
    double mean = 0.0;
    for (int c = 0; c < kCells; ++c) {
      const double u = grid.cell_pressure()[c] - p0;
      const double z = (kCells - c - 0.5) * dy / height;
      mean += u / kCells;
      std::fprintf(out, "isochrone,,%.6g,%.6g,%.9g,%.9g\n", tv, z, u / u0_theory,
                   terzaghi_excess(z, tv));
    }
    std::fprintf(out, "degree,,%.6g,,%.9g,%.9g\n", tv, 1.0 - mean / u0_theory, terzaghi_degree(tv));
    std::fflush(out);
    return ++next < checks.size();
  });
  std::fprintf(out, "param,bond_breaks,,,%zu,\n", sim.bonds.breaks.size());
}

} // namespace mhdem::tools
