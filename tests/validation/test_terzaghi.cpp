// Terzaghi's 1D consolidation of a DEM bed in the gridded pore fluid (physics.md §6.8 (b), paper
// Fig. 7): a bonded bed of disks in a rigid oedometer (1 x 10 cells, drained at the top,
// impermeable elsewhere) is loaded by a total-stress step; the excess pore pressure
// u(z, t) must follow
//   u/u0 = sum_m 2/M sin(M z/H) exp(-M^2 T_v),  M = (2m + 1) pi/2,  T_v = c_v t/H^2,
//   U(T_v) = 1 - int u dz/(u0 H) = 1 - sum_m 2/M^2 exp(-M^2 T_v),
// z measured from the drained face, with c_v = k/(mu (1/M_c + n/K_f)) built from the solver's own
// permeability k = mu n^2/beta, the skeleton's constrained modulus M_c measured drained on the
// same bed and the same load step, and K_f from Li's state equation.
//
// Set-up choices, each forced by a mechanism that otherwise dominates the ~15 um settlement:
// - Every disk is bonded (bond activation with g_max = 0.5 mm). A rattler (a disk without a bond)
//   is carried by the seepage at the interstitial velocity (0.1-0.6 mm here); crossing a cell
//   boundary it moves pore volume between cells as large as the whole consolidation settlement,
//   and the pressure profile breaks up (measured with 18 rattlers in 340 disks: U 28 % fast at
//   T_v = 0.2).
// - Walls 33x stiffer than the default (K_n^w = 2e10 N/m): a rigid oedometer ring. With the
//   default walls the disk-wall springs (d/K_n^w per unit lateral stress on each side) give a
//   lateral strain of order 1/3 of the vertical one: not the 1D constrained state of the theory.
// - The load is applied through the impermeable base (bottom wall servo, top wall fixed): that wall
//   stress is the column's total stress. The top (drained) wall would read sigma + (p_top cell -
//   p_b) because the wall pressure is taken from the adjacent cell centre, not from the drained
//   pressure p_b of that side, and a servo on it would load the column by u_top cell too little.
// - The viscosity makes the consolidation time H^2/c_v more than 100 elastic transit times of the
//   column (the skeleton is quasi-static), with the whole test under a minute on one core.
// - t = 0 is the centroid of the applied load history (half-cosine ramp over 0.05 H^2/c_v), the
//   instant of the equivalent step; the ramp's end would be T_v = 0.025 late.
// - 10 cells, 31.6 mm = 4.2 d tall (~68 disks each; the paper's cells are 26 mm = 3.3 d,
//   physics.md §6.3): Ergun's law and the cell porosity are averages over a representative volume.
//   Strips 2.1 d tall (20 cells) sample the layering of the packing: their porosity scatters over
//   0.159-0.206 inside the bed (k 0.58-1.34x the mean) against 0.176-0.195 at 4.2 d. The wall
//   layer at the drained face stays (top cell n = 0.203 against the interior's 0.184; 0.225 with
//   20 cells): see the budget at the U check.
// - Permeability: the column's own, the harmonic mean of the solver's face values mu n_f^2/beta_f
//   (flow across the cells in series); the value at the bed porosity is 4 % higher here.
// - u0 in u/u0 and U is Skempton's undrained share of the load, u0 = sigma/(1 + n M_c/K_f), from
// the
//   same measured n, M_c and K_f as c_v: the theory's initial condition. The base pressure at the
//   end of the ramp is not a clean measure of it: it reads ~1 % high there (the base servo
//   overshoots the load by 0.5 % as the ramp ends and the column rings), and 1 % on u0 is +3 % on U
//   at T_v = 0.05 (U = 1 - mean u/u0, mean u/u0 = 0.75 there). Half a ramp later the base, still
//   undrained (the series gives u/u0 = 0.998 there), reads 1.001 u0. The measured end-of-ramp
//   value is checked against Skempton's separately.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/particle_generator.hpp"
#include "fluid/drag_law.hpp"
#include "material/seawater_eos.hpp"
#include "sim/stage_runner.hpp"
#include "support/memory_sink.hpp"
#include "support/test_scene.hpp"

namespace mhdem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kViscosity = 8.0; // mu [Pa s]: H^2/c_v ~ 125 transit times (asserted >= 100)
constexpr double kEffectiveStress = 1.0e6; // sigma'_0 of the bed [Pa]
constexpr double kLoad = 1.0e5;            // total-stress step [Pa]: 10 % of sigma'_0
constexpr int kCells = 10;                 // ny: cells 4.2 d tall (see the header)

Scene column_scene() {
  Scene s = test::basic_scene();
  s.box = {0.0, 0.16, 0.0, 0.36}; // 680 disks of 6-9 mm at 53 %, packed to ~0.118 x 0.316 m
  s.particles.count = 680;        // ~34 disks per cell
  s.particles.packing_fraction = 0.5;
  s.wall.kn = 2.0e10; // a rigid ring (see the header)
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
  test::MemorySink sink;
  sink.begin("", {}, series_channels(s));
  Progress quiet(false);
  run_stages(s, sim, sink, quiet);
}

// Preparation only: local damping, low friction for a dense packing.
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

// A dense packing at sigma'_0, built dry with the default walls (fast), then moved into the
// stiff-walled fluid column, re-equilibrated, bonded and relaxed. Disks the bonding misses are
// dropped and the column rebuilt, so that every disk belongs to the skeleton.
Simulation bonded_column(const Scene& scene) {
  Scene dry = scene;
  dry.effects.pore_fluid = false;
  dry.effects.bonds = false;
  dry.wall.kn = WallMaterial{}.kn; // the default walls: the packing is built fast
  Simulation packer(dry, generate_particles(scene.particles, scene.box, 7));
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
    std::printf("Terzaghi: %d disk(s) without a bond dropped, column rebuilt\n", loose);
  }
}

// Terzaghi's series (z/H from the drained face).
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

// The interphase coefficient of a cell as grid_solver.cpp computes it, at zero slip (the Ergun
// inertial term is < 1e-4 of the viscous one at the seepage velocities here).
double solver_beta(const GridFluidParameters& g, double porosity, double density,
                   double mean_diameter) {
  const double n_drag = fluid::drag_porosity(g.drag_porosity, porosity);
  return fluid::mixture_drag_coefficient(
      fluid::interphase_coefficient(n_drag, density, g.viscosity, mean_diameter, 0.0), n_drag,
      porosity);
}

struct Permeability {
  double bed;    // mu n^2/beta at the bed porosity and mean diameter
  double series; // the column's: harmonic mean of the solver's face values mu n_f^2/beta_f
};

// Face values as in GridSolver::compute_face_coefficients (arithmetic means of the two cells; one
// cell on the drained side, half a cell away): the column's resistance from the base cell centre
// to the drain is sum_f spacing_f/k_f.
Permeability column_permeability(const Simulation& sim, const GridFluidParameters& g,
                                 double density) {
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
      g.viscosity * n_bed * n_bed / solver_beta(g, n_bed, density, sim.mean_diameter());
  return {k_bed, (ny - 0.5) * dy / resistance};
}

// Smooth (half-cosine) load ramp: its spectrum falls off fast, so the column is not set ringing.
double ramp_fraction(double t, double duration) {
  return t >= duration ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / duration));
}

// The bottom wall servoed to its stress at the start plus `load` x ramp; integral action removes
// the lag v/G of a wall that keeps moving (the settlement). Calls `each_step` after every step.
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

TEST(Terzaghi, BondedBedConsolidatesLikeTheSeries) {
  const Scene scene = column_scene();
  const GridFluidParameters& g = scene.fluid.grid;
  const double p0 = scene.fluid.pressure;
  const material::SeawaterEos eos(scene.fluid.eos);
  const double k_f = eos.bulk_modulus(p0 + 0.5 * kLoad), rho_f = eos.density(p0);
  const Simulation column = bonded_column(scene);
  const fluid::GridSolver& grid0 = *column.pore_fluid()->grid();
  {
    std::vector<int> bonds_of(column.particles.size(), 0);
    for (std::size_t q = 0; q < column.bonds.size(); ++q)
      ++bonds_of[column.bonds.i[q]], ++bonds_of[column.bonds.j[q]];
    ASSERT_EQ(std::count(bonds_of.begin(), bonds_of.end(), 0), 0) << "a rattler (see the header)";
  }
  const double height = column.walls.height(), dy = height / kCells;
  double n_bed = 0.0;
  for (double n : grid0.cell_porosity()) n_bed += n / kCells;

  // (1) Drained: the constrained modulus M = d sigma'/d eps_z under the same load step. M is a
  // static property of the elastic (bonded) skeleton, so local damping only shortens the ring-down
  // (an undamped run, 4x longer, gives M 0.5 % lower).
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
    settled = change < 1e-5 * (height - h); // < 1e-5 of the compression per 1000 steps
    return !settled;
  });
  ASSERT_TRUE(settled) << "the drained column still moves after " << steps << " steps";
  const double strain_drained = (height - drained.walls.height()) / height;
  const double modulus = kLoad / strain_drained;

  // The theory's coefficients.
  const Permeability k = column_permeability(column, g, rho_f);
  const double storage = 1.0 / modulus + n_bed / k_f;
  const double cv = k.series / (g.viscosity * storage);
  const double t_c = height * height / cv;
  const double rho_bulk = (1.0 - n_bed) * scene.particle.density + n_bed * rho_f;
  const double transit = height / std::sqrt(modulus / rho_bulk);
  const double u0_theory = kLoad / (1.0 + n_bed * modulus / k_f); // Skempton's share (header)
  std::printf("Terzaghi: cell porosity from the base:");
  for (double n : grid0.cell_porosity()) std::printf(" %.3f", n);
  std::printf("\n");
  std::printf("Terzaghi: %zu disks, %zu bonds, H %.4f m, n %.4f, M %.4g Pa, K_f %.4g Pa\n",
              column.particles.size(), column.bonds.size(), height, n_bed, modulus, k_f);
  std::printf("Terzaghi: k series %.4g m^2 (bed porosity %.4g), c_v %.4g m^2/s, H^2/c_v %.4g s "
              "= %.0f elastic transits, u0 theory %.5g Pa\n",
              k.series, k.bed, cv, t_c, t_c / transit, u0_theory);
  // The skeleton must be quasi-static (issue: consolidation time >= 100 transit times).
  ASSERT_GE(t_c / transit, 100.0);

  // (2) Undrained column, the same load step through the base.
  Simulation sim = column;
  sim.set_drained(false);
  const fluid::GridSolver& grid = *sim.pore_fluid()->grid();
  const double ramp = 0.05 * t_c; // ~13 undrained transits: quasi-static, short against t_c
  const std::vector<double> checks = {0.05, 0.2, 0.5, 1.0};
  std::size_t next = 0;
  double deficit = 0.0; // int (1 - applied/load) dt: t = 0 is the centroid of the applied load
  double u0 = NAN;
  std::vector<double> degree, degree_theory, isochrone_error;
  load_through_the_base(sim, ramp, 2.0 * t_c, 0.0, [&](double t, double applied) {
    deficit += (1.0 - applied / kLoad) * sim.time_step();
    if (std::isnan(u0) && t >= ramp) u0 = grid.cell_pressure()[0] - p0; // the undrained base
    if (t < ramp) return true;
    const double tv = (t - deficit) * cv / (height * height);
    if (tv < checks[next]) return true;
    double mean = 0.0, worst = 0.0;
    for (int c = 0; c < kCells; ++c) {
      const double u = grid.cell_pressure()[c] - p0;
      const double z = (kCells - c - 0.5) * dy / height; // the cell centre, from the drained face
      mean += u / kCells;
      worst = std::max(worst, std::abs(u / u0_theory - terzaghi_excess(z, tv)));
    }
    degree.push_back(1.0 - mean / u0_theory);
    degree_theory.push_back(terzaghi_degree(tv));
    isochrone_error.push_back(worst);
    std::printf("Terzaghi: T_v %.3f (t %.4g s): U %.4f, series %.4f (%+.2f %%), isochrone max "
                "|u/u0 - series| %.4f\n",
                tv, t, degree.back(), degree_theory.back(),
                100.0 * (degree.back() / degree_theory.back() - 1.0), worst);
    return ++next < checks.size();
  });
  std::printf("Terzaghi: drained M from %lld steps; u0 at the base after the ramp %.5g Pa "
              "(Skempton %.5g Pa); load centroid %.3g s after the start\n",
              static_cast<long long>(steps), u0, u0_theory, deficit);
  ASSERT_EQ(degree.size(), checks.size());
  EXPECT_TRUE(sim.bonds.breaks.empty()); // an elastic skeleton throughout

  // u0: the base pressure at the end of the ramp (drainage has not reached it: erfc(H/(2
  // sqrt(c_v t))) < 2e-3) is Skempton's undrained share of the load; 3 % as for the lumped test.
  EXPECT_NEAR(u0, u0_theory, 0.03 * u0_theory);
  for (std::size_t i = 0; i < checks.size(); ++i) {
    // Issue acceptance: U within 3 % of the series. Budget at T_v = 0.05 (the finite-volume
    // diffusion equation of this grid solved apart, with the cells' measured porosity, diameter
    // and n/K_f): a homogeneous bed -1.85 % (10 cells -1.2 %, the ramp -0.6 %); the wall layer at
    // the drained face (1.3x the column's permeability in the top cell) about +6.5 %; the
    // interior cells' scatter about -2 % (seed 7); together +2.4 % (+0.6, -0.1, -0.15 % at
    // T_v = 0.2, 0.5, 1). This run: +2.0, +0.5, -0.2, -0.2 %. The wall layer is a property of a
    // bed against a flat wall (d/H = 1/42 here), not of the grid: 20 cells give it about +7 %.
    EXPECT_NEAR(degree[i], degree_theory[i], 0.03 * degree_theory[i]) << "T_v = " << checks[i];
    // Issue acceptance: the isochrones within 5 % of the peak excess pressure u0 (T_v = 0.05:
    // 0.046 here, in the second cell from the drained face, for the same reasons).
    EXPECT_LE(isochrone_error[i], 0.05) << "T_v = " << checks[i];
  }
}

} // namespace
} // namespace mhdem
