#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <cstdint>

#include <omp.h>

#include "cases/terzaghi_case.hpp"
#include "core/thread_team.hpp"
#include "fluid/drag_law.hpp"
#include "fluid/grid_solver.hpp"
#include "support/thread_settings.hpp"

namespace mhdem::fluid {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kP0 = 10e6;    // initial / drained pore pressure [Pa] (physics.md §6.1)
constexpr double kCell = 0.026; // the paper's cell size [m] (physics.md §6.3)

struct Disks {
  std::vector<double> x, y, r, vx, vy;
  ParticleView view() const { return {x, y, r, vx, vy}; }
  void add(double cx, double cy, double radius, double ux = 0.0, double uy = 0.0) {
    x.push_back(cx), y.push_back(cy), r.push_back(radius), vx.push_back(ux), vy.push_back(uy);
  }
  double area() const {
    double a = 0.0;
    for (double ri : r) a += kPi * ri * ri;
    return a;
  }
};

// One disk at the centre of every cell of an nx x ny grid of square cells of side `cell` with
// corner at the origin; radius(ix, iy) chooses the size.
template <class Radius> Disks lattice(int nx, int ny, double cell, Radius radius) {
  Disks d;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) d.add((ix + 0.5) * cell, (iy + 0.5) * cell, radius(ix, iy));
  return d;
}

GridBox still_box(double width, double height) {
  return {0.0, width, 0.0, height, {0, 0, 0, 0}};
}

double relative_spread(const GridSolver& s) {
  return (s.max_pressure() - s.min_pressure()) / std::abs(s.mean_pressure() - kP0);
}

// (a) Closed box compressed by its four walls around fixed disks: mass is conserved to rounding
// and the pressure rise is the EOS of the new fluid volume.
TEST(GridSolver, CompressedClosedBoxConservesMassAndFollowsTheEos) {
  const material::SeawaterEos eos;
  GridFluidParameters params; // 15 x 30, all no-flow, mu = 1e-3, equivalent-3D drag porosity
  const double width = 15 * kCell, height = 30 * kCell, lz = 1.0;
  const Disks disks = lattice(15, 30, kCell, [](int, int) { return 0.4 * kCell; });
  const int steps = 200, relax_steps = 50;
  const double dt = 1e-5;     // about 0.6 x the acoustic limit: a physical, resolved compression
  const double strain = 1e-4; // per axis: the fluid volume shrinks by ~4e-4 -> ~1 MPa
  const double vx = strain * width / (2 * steps * dt), vy = strain * height / (2 * steps * dt);
  GridBox box{0.0, width, 0.0, height, {vx, -vx, vy, -vy}};
  GridSolver solver(params, eos, lz, box, disks.view(), kP0);
  const double m0 = solver.fluid_mass();
  double worst_mass_error = 0.0;
  for (int k = 0; k < steps + relax_steps; ++k) {
    if (k == steps) box.wall_velocity = {0, 0, 0, 0};
    box.x_min += box.wall_velocity[0] * dt, box.x_max += box.wall_velocity[1] * dt;
    box.y_min += box.wall_velocity[2] * dt, box.y_max += box.wall_velocity[3] * dt;
    // Relaxation with long steps (60 x the acoustic limit): with water's viscosity the sloshing
    // left by the compression is nearly undamped physically (n rho/beta ~ 10 s here); the implicit
    // step removes it, which is all a pressure map at rest needs.
    solver.advance(k < steps ? dt : 1e-3, box, disks.view());
    worst_mass_error = std::max(worst_mass_error, std::abs(solver.fluid_mass() - m0) / m0);
  }
  // The team's acceptance is 1e-10; the flux form gives rounding only (~1e-16 per cell-step).
  EXPECT_LT(worst_mass_error, 1e-12);
  std::printf("compression: worst relative mass error %.2e\n", worst_mass_error);
  const double fluid_volume =
      ((box.x_max - box.x_min) * (box.y_max - box.y_min) - disks.area()) * lz;
  const double expected = eos.pressure(m0 / fluid_volume);
  const double rise = expected - kP0;
  EXPECT_GT(rise, 0.8e6); // the set-up really compresses (~1 MPa)
  // Fluid-volume-weighted mean p equals p(M/V_f) up to the EOS curvature times the squared
  // residual non-uniformity (~1e-11 of the rise after relaxation) and the rounding of p recomputed
  // from the cell masses (~1e-6 Pa): 1e-9 of the rise (~1e-3 Pa) covers both.
  EXPECT_NEAR(solver.mean_pressure(), expected, 1e-9 * rise);
  std::printf("compression: rise %.6e Pa, mean - EOS(M/V_f) = %.2e Pa, spread %.2e of the rise\n",
              rise, solver.mean_pressure() - expected, relative_spread(solver));
  EXPECT_LT(relative_spread(solver), 1e-6); // relaxed: uniform pressure
  // Linear undrained estimate Delta p = K_f dV_f/V_f, to the EOS curvature ~ Delta p/(A* + p)
  // ~ 3e-3.
  const double v0 = (width * height - disks.area()) * lz;
  EXPECT_NEAR(rise, eos.bulk_modulus(kP0) * (v0 - fluid_volume) / fluid_volume, 5e-3 * rise);
}

// 1D consolidation of the pore fluid in a rigid skeleton: an nx x ny box of `length` cells along
// the drained axis (y: drained at the top; x: drained at the right), impermeable elsewhere,
// starting at p0 + u0. The degree of consolidation U = 1 - (p_mean - p0)/u0 at each T_v.
constexpr std::array<double, 4> kTerzaghiTimes = {0.05, 0.2, 0.5, 1.0};

std::vector<double> consolidation_degrees(int length, int width, bool along_x) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.nx = along_x ? length : width;
  params.ny = along_x ? width : length;
  params.sides = {SideCondition::no_flow, along_x ? SideCondition::drained : SideCondition::no_flow,
                  SideCondition::no_flow,
                  along_x ? SideCondition::no_flow : SideCondition::drained};
  params.drained_pressure = kP0;
  // A viscous fluid makes the fluid inertia (relaxation time n rho/beta) 2e-5 of the
  // consolidation time and keeps Re ~ 1e-6, so the rigid-skeleton diffusion equation
  // dp/dt = c_v d2p/dz2 is the exact continuum model (physics.md §6.8 (b)).
  params.viscosity = 1000.0;
  const double drained_length = length * kCell, n2 = 0.3, u0 = 1e5;
  const double radius = std::sqrt((1 - n2) / kPi) * kCell; // inside its cell: n = 0.3 everywhere
  const Disks disks = lattice(params.nx, params.ny, kCell, [&](int, int) { return radius; });
  const GridBox box = still_box(params.nx * kCell, params.ny * kCell);
  GridSolver solver(params, eos, 1.0, box, disks.view(), kP0 + u0);
  for (double n : solver.cell_porosity()) EXPECT_NEAR(n, n2, 1e-13);
  // The solver's own coefficients: beta from Ergun at the equivalent-3D porosity and zero slip,
  // as a mixture coefficient (mixture_drag_coefficient), k = mu n^2/beta with the raw porosity of
  // the mass balance, c_v = k K_f/(mu n) = n K_f/beta.
  const double n3 = equivalent_3d_porosity(n2);
  const double beta = mixture_drag_coefficient(
      interphase_coefficient(n3, eos.density(kP0), params.viscosity, 2 * radius, 0.0), n3, n2);
  const double k = params.viscosity * n2 * n2 / beta;
  const double cv = k * eos.bulk_modulus(kP0 + 0.5 * u0) / (params.viscosity * n2);
  const double dtv = 1e-4, dt = dtv * drained_length * drained_length / cv;
  std::vector<double> degrees;
  int step = 0;
  for (double tv : kTerzaghiTimes) {
    const int target = static_cast<int>(std::lround(tv / dtv));
    for (; step < target; ++step) solver.advance(dt, box, disks.view());
    degrees.push_back(1.0 - (solver.mean_pressure() - kP0) / u0);
  }
  return degrees;
}

// (b) A 1 x 30 column consolidates as Terzaghi's series says.
TEST(GridSolver, PressureDiffusionFollowsTerzaghi) {
  const std::vector<double> measured = consolidation_degrees(30, 1, false);
  for (std::size_t k = 0; k < kTerzaghiTimes.size(); ++k) {
    const double tv = kTerzaghiTimes[k], exact = cases::terzaghi_degree(tv); // one face drained
    // 3 %: 30 cells and backward Euler at dT_v = 1e-4 (measured errors are far smaller, see the
    // printed values; the tolerance is the acceptance of the team).
    EXPECT_NEAR(measured[k], exact, 0.03 * exact) << "T_v = " << tv;
    std::printf("Terzaghi T_v = %.2f: U = %.5f, exact %.5f (%.2e relative)\n", tv, measured[k],
                exact, measured[k] / exact - 1);
  }
}

// The pressure Jacobian is factorized as a band along the grid's shorter side (cells renumbered
// when nx > ny): the same consolidation along x on a 30 x 3 grid and along y on a 3 x 30 grid
// is one problem turned by 90 degrees, and must give the same degrees of consolidation. 1e-10:
// the two orders of operations differ in rounding only (7e-14 seen, printed); a wrong renumbering
// of the cells fails it (checked by mutation).
TEST(GridSolver, ConsolidationIsTheSameAlongEitherAxis) {
  const std::vector<double> along_y = consolidation_degrees(30, 3, false);
  const std::vector<double> along_x = consolidation_degrees(30, 3, true);
  for (std::size_t k = 0; k < kTerzaghiTimes.size(); ++k) {
    EXPECT_NEAR(along_x[k], along_y[k], 1e-10 * along_y[k]) << "T_v = " << kTerzaghiTimes[k];
    std::printf("T_v = %.2f: along x %.15f, along y %.15f (%.1e relative)\n", kTerzaghiTimes[k],
                along_x[k], along_y[k], along_x[k] / along_y[k] - 1);
    EXPECT_NEAR(along_y[k], cases::terzaghi_degree(kTerzaghiTimes[k]),
                0.03 * cases::terzaghi_degree(kTerzaghiTimes[k])); // as the 1 x 30 column
  }
}

// (c) Disks moving with the fluid in a closed box that translates as a whole feel no drag.
TEST(GridSolver, ParticlesMovingWithTheFluidFeelNoDrag) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.fluid_inertia = true; // the transient momentum scheme is what this test checks
  params.nx = 6;
  params.ny = 8;
  const double vx = 0.05, vy = -0.03, dt = 1e-5;
  Disks disks =
      lattice(6, 8, kCell, [](int ix, int iy) { return (0.3 + 0.02 * ((ix + iy) % 3)) * kCell; });
  for (std::size_t i = 0; i < disks.x.size(); ++i) disks.vx[i] = vx, disks.vy[i] = vy;
  GridBox box{0.0, 6 * kCell, 0.0, 8 * kCell, {vx, vx, vy, vy}};
  GridSolver solver(params, eos, 1.0, box, disks.view(), kP0);
  const double m0 = solver.fluid_mass();
  std::vector<double> fx(disks.x.size()), fy(disks.x.size());
  for (int k = 0; k < 100; ++k) {
    box.x_min += vx * dt, box.x_max += vx * dt, box.y_min += vy * dt, box.y_max += vy * dt;
    for (std::size_t i = 0; i < disks.x.size(); ++i) disks.x[i] += vx * dt, disks.y[i] += vy * dt;
    solver.advance(dt, box, disks.view());
  }
  solver.particle_forces(disks.view(), fx, fy);
  // Scale: the drag each disk would feel at a slip equal to the box speed.
  const double n = solver.cell_porosity()[0];
  const double n3 = equivalent_3d_porosity(n);
  const double beta = mixture_drag_coefficient(
      interphase_coefficient(n3, 1000.0, 1e-3, 2 * disks.r[0], std::hypot(vx, vy)), n3, n);
  const double scale = beta * std::hypot(vx, vy) * kPi * disks.r[0] * disks.r[0] / (1 - n);
  for (std::size_t i = 0; i < disks.x.size(); ++i) {
    // 1e-5: what remains is rounding. The pressure is recomputed from the mass each step, so it
    // carries K_f eps ~ 5e-7 Pa of noise per cell; V_p dp/dx ~ 2e-4 m^3 x 5e-7 Pa/0.026 m ~ 4e-9 N
    // ~ 5e-7 of the scale. A real slip or pressure gradient would show at order 1.
    EXPECT_LT(std::hypot(fx[i], fy[i]), 1e-5 * scale) << i;
  }
  EXPECT_NEAR(solver.fluid_mass(), m0, 1e-13 * m0);
  EXPECT_LT(solver.max_pressure() - solver.min_pressure(), 1e-6); // [Pa], rounding of K_f drho/rho
}

// Drag on disks crossing still fluid is the §6.4 share beta (U - u_p) V_p/(1 - n), for both
// porosity modes, and the shares of a cell add up to beta slip V_cell.
TEST(GridSolver, DragOnDisksCrossingStillFluid) {
  const material::SeawaterEos eos;
  for (PorosityMode mode : {PorosityMode::equivalent3d, PorosityMode::raw2d}) {
    GridFluidParameters params;
    params.nx = 4;
    params.ny = 4;
    params.drag_porosity = mode;
    const double v = 0.01;
    Disks disks = lattice(4, 4, kCell, [](int, int) { return 0.45 * kCell; });
    for (double& vx : disks.vx) vx = v;
    GridSolver solver(params, eos, 1.0, still_box(4 * kCell, 4 * kCell), disks.view(), kP0);
    std::vector<double> fx(disks.x.size()), fy(disks.x.size());
    solver.particle_forces(disks.view(), fx, fy);
    const double n2 = 1 - kPi * 0.45 * 0.45;
    const double nd = drag_porosity(mode, n2);
    const double beta = mixture_drag_coefficient(
        interphase_coefficient(nd, eos.density(kP0), 1e-3, 0.9 * kCell, v), nd, n2);
    const double volume = kPi * disks.r[0] * disks.r[0];
    for (std::size_t i = 0; i < disks.x.size(); ++i) {
      // 1e-12 relative: the cell porosity is exact (disk inside its cell) up to rounding.
      EXPECT_NEAR(fx[i], -beta * v * volume / (1 - n2), 1e-12 * beta * v * volume / (1 - n2));
      EXPECT_NEAR(fx[i] * (1 - n2) / volume * kCell * kCell, -beta * v * kCell * kCell,
                  1e-12 * beta * v * kCell * kCell); // one disk per cell: the cell total
      EXPECT_EQ(fy[i], 0.0);
    }
  }
}

// (d) The implicit pressure step is stable far beyond the acoustic CFL limit.
TEST(GridSolver, StableAtHundredTimesTheAcousticLimit) {
  const material::SeawaterEos eos;
  GridFluidParameters params;  // 15 x 30 cells of 26 mm, water viscosity: weak drag damping
  params.fluid_inertia = true; // the transient momentum scheme is what this test checks
  const double width = 15 * kCell, height = 30 * kCell;
  // Disk sizes with a checkerboard part (the grid-scale mode an unstable scheme amplifies first)
  // and a lower/upper-half part (the slowest acoustic mode), swapped after construction: each
  // cell's fluid volume jumps by a few per cent, i.e. an undrained jump of ~1e8 Pa.
  const auto radius = [](bool swapped) {
    return [swapped](int ix, int iy) {
      const bool odd = ((ix + iy) % 2 == 1) != swapped, low = (iy < 15) != swapped;
      return (0.40 + 0.01 * odd + 0.01 * low) * kCell;
    };
  };
  const Disks before = lattice(15, 30, kCell, radius(false));
  const Disks after = lattice(15, 30, kCell, radius(true));
  GridSolver solver(params, eos, 1.0, still_box(width, height), before.view(), kP0);
  const double cfl_limit = kCell / eos.sound_speed(kP0); // 1.7e-5 s (physics.md §11)
  const double dt = 100 * cfl_limit;
  const double m0 = solver.fluid_mass();
  const auto amplitude = [&] {
    const double mean = solver.mean_pressure();
    return std::max(solver.max_pressure() - mean, mean - solver.min_pressure());
  };
  solver.advance(dt, still_box(width, height), after.view());
  const double first = amplitude();
  EXPECT_GT(first, 1e3); // a real disturbance is left after the first (strongly damping) step
  double largest_later = 0.0, last = first;
  for (int k = 0; k < 200; ++k) {
    solver.advance(dt, still_box(width, height), after.view());
    last = amplitude();
    largest_later = std::max(largest_later, last);
    ASSERT_TRUE(std::isfinite(last));
  }
  std::printf("100 x CFL: amplitude %.3e Pa after the first step, largest later %.3e, last %.3e\n",
              first, largest_later, last);
  // No growth: never above the first amplitude (the pressure max-norm of a damped wave need not
  // fall every step, its energy does), and gone after 200 steps: 1e-6 of it, above the rounding
  // floor ~1e-4 Pa (ulp(p) ~ 2e-9 Pa in p_hi - p_lo, amplified by dt T/(n V rho/K) ~ 3e4 at
  // this step).
  EXPECT_LE(largest_later, first);
  EXPECT_LT(last, 1e-6 * first);
  EXPECT_NEAR(solver.fluid_mass(), m0, 1e-12 * m0); // rounding only
}

TEST(GridSolver, DrainedModeHoldsThePressure) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.nx = 5;
  params.ny = 10;
  const Disks disks = lattice(5, 10, kCell, [](int, int) { return 0.4 * kCell; });
  GridBox box{0.0, 5 * kCell, 0.0, 10 * kCell, {0.01, -0.01, 0.01, -0.01}};
  GridSolver solver(params, eos, 1.0, box, disks.view(), kP0);
  solver.set_drained(true, kP0);
  const double dt = 1e-5;
  for (int k = 0; k < 100; ++k) {
    box.x_min += 0.01 * dt, box.x_max -= 0.01 * dt, box.y_min += 0.01 * dt, box.y_max -= 0.01 * dt;
    solver.advance(dt, box, disks.view());
  }
  // Exactly p0 in every cell, and the mass is that of the current fluid volume at rho(p0):
  // the compression expelled fluid instead of raising p.
  EXPECT_EQ(solver.min_pressure(), kP0);
  EXPECT_EQ(solver.max_pressure(), kP0);
  const double fluid_volume = (box.x_max - box.x_min) * (box.y_max - box.y_min) - disks.area();
  EXPECT_NEAR(solver.fluid_mass(), eos.density(kP0) * fluid_volume,
              1e-12 * solver.fluid_mass()); // exact porosity, rounding only
  // Undrained from here: the next compression raises the pressure and conserves the mass.
  solver.set_drained(false, kP0);
  const double m0 = solver.fluid_mass();
  for (int k = 0; k < 20; ++k) {
    box.x_min += 0.01 * dt, box.x_max -= 0.01 * dt, box.y_min += 0.01 * dt, box.y_max -= 0.01 * dt;
    solver.advance(dt, box, disks.view());
  }
  EXPECT_GT(solver.mean_pressure(), kP0 + 1e5);
  EXPECT_NEAR(solver.fluid_mass(), m0, 1e-12 * m0);
}

// With gravity the closed box settles to hydrostatics and every disk feels Archimedes' buoyancy.
TEST(GridSolver, GravityGivesHydrostaticPressureAndBuoyancy) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.fluid_inertia = true; // the transient momentum scheme is what this test checks
  params.nx = 3;
  params.ny = 12;
  params.gravity = {0.0, -9.81};
  const double height = 12 * kCell;
  const Disks disks = lattice(3, 12, kCell, [](int, int) { return 0.4 * kCell; });
  GridSolver solver(params, eos, 1.0, still_box(3 * kCell, height), disks.view(), kP0);
  for (int k = 0; k < 400; ++k) solver.advance(1e-3, still_box(3 * kCell, height), disks.view());
  const auto& p = solver.cell_pressure();
  const double rho = eos.density(kP0);
  // Bottom-row minus top-row centres: rho g (H - dy). 1e-4: rho varies by rho g H/K ~ 1e-6 and
  // the relaxation leaves < 1e-6 of the head.
  EXPECT_NEAR(p[0] - p[11 * 3], rho * 9.81 * (height - kCell), 1e-4 * rho * 9.81 * height);
  std::vector<double> fx(disks.x.size()), fy(disks.x.size());
  solver.particle_forces(disks.view(), fx, fy);
  const double volume = kPi * disks.r[0] * disks.r[0];
  // An interior disk (row 5): central gradient of a linear field is exact -> rho g V upward.
  const std::size_t interior = 5 * 3 + 1;
  EXPECT_NEAR(fy[interior], rho * 9.81 * volume, 1e-4 * rho * 9.81 * volume);
  EXPECT_NEAR(fx[interior], 0.0, 1e-9 * rho * 9.81 * volume);
}

TEST(GridSolver, PorosityUsesExactAreasAcrossCells) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.nx = 4;
  params.ny = 3;
  // Disks on cell edges and corners, one poking out of the box.
  Disks disks;
  disks.add(kCell, kCell, 0.3 * kCell);
  disks.add(2 * kCell, 1.5 * kCell, 0.45 * kCell);
  disks.add(3.5 * kCell, 2.2 * kCell, 0.35 * kCell);
  GridSolver solver(params, eos, 1.0, still_box(4 * kCell, 3 * kCell), disks.view(), kP0);
  double solid = 0.0;
  for (double n : solver.cell_porosity()) solid += (1 - n) * kCell * kCell;
  // All disks inside the box: the cell shares add up to their area (1e-12, rounding).
  EXPECT_NEAR(solid, disks.area(), 1e-12 * disks.area());
  // The corner disk puts a quarter in each of four cells.
  const double quarter = kPi * 0.09 * kCell * kCell / 4;
  EXPECT_NEAR((1 - solver.cell_porosity()[0]) * kCell * kCell, quarter, 1e-12 * kCell * kCell);
}

// A copy carries the whole state (GridSolver is copyable and movable for the engine's stage
// objects) and evolves bit for bit like the original: the step is deterministic.
TEST(GridSolver, CopiesEvolveIdentically) {
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.nx = 5;
  params.ny = 7;
  params.sides[3] = SideCondition::drained;
  Disks disks =
      lattice(5, 7, kCell, [](int ix, int iy) { return (0.35 + 0.02 * ((ix * iy) % 4)) * kCell; });
  for (std::size_t i = 0; i < disks.x.size(); ++i) disks.vx[i] = 1e-3 * (i % 3);
  const GridBox box = still_box(5 * kCell, 7 * kCell);
  GridSolver original(params, eos, 1.0, box, disks.view(), kP0 + 2e5);
  for (int k = 0; k < 5; ++k) original.advance(1e-5, box, disks.view());
  GridSolver copy = original;
  GridSolver moved = GridSolver(original);
  for (int k = 0; k < 5; ++k) {
    original.advance(1e-5, box, disks.view());
    copy.advance(1e-5, box, disks.view());
    moved.advance(1e-5, box, disks.view());
  }
  EXPECT_EQ(copy.cell_pressure(), original.cell_pressure()); // bitwise
  EXPECT_EQ(moved.cell_pressure(), original.cell_pressure());
  EXPECT_LT(original.max_pressure(), kP0 + 2e5); // and it is draining
}

// The porosity's bands of rows, the particle forces and the bond-centre pressures are shared
// among threads so that every sum keeps its one-thread order: the same bits on 1, 2 and 3
// threads (3 on this 2-core machine: an uneven split of the 7 rows), with disks over up to 3 x 3
// cells, across band edges and partly outside the grid.
TEST(GridSolver, ResultsDoNotDependOnTheThreadCount) {
  const test::SavedThreadSettings saved;
  set_min_disks_per_thread(1); // a team of the threads asked for, for these few disks
  constexpr int kDisks = 40;
  const material::SeawaterEos eos;
  GridFluidParameters params;
  params.nx = 5;
  params.ny = 7;
  const GridBox box = still_box(5 * kCell, 7 * kCell);
  // 50 disks, the porosity 0.2-0.9 (well above its floor): most over 1-2 cells per axis, every
  // tenth a large one over 3.
  Disks disks;
  for (int k = 0; k < kDisks; ++k) {
    const double u = std::fmod(0.618034 * k, 1.0), v = std::fmod(0.414214 * k, 1.0);
    const double radius = (k % 10 == 0 ? 0.8 : 0.1 + 0.4 * std::fmod(0.732051 * k, 1.0)) * kCell;
    disks.add((-0.2 + 5.4 * u) * kCell, (-0.2 + 7.4 * v) * kCell, radius, 1e-3 * (k % 5),
              -1e-3 * (k % 3));
  }
  std::vector<std::int32_t> a, b;
  for (std::int32_t k = 0; k + 1 < kDisks; k += 2) a.push_back(k), b.push_back(k + 1);
  struct Outcome {
    std::vector<double> porosity, pressure, fx, fy, midpoint_pressure;
  };
  const auto run = [&](int threads) {
    omp_set_num_threads(threads);
    GridSolver solver(params, eos, 1.0, box, disks.view(), kP0);
    Disks moved = disks;
    for (int step = 0; step < 3; ++step) {
      for (std::size_t i = 0; i < moved.x.size(); ++i) moved.x[i] += 1e-4 * kCell * (i % 7);
      solver.advance(1e-5, box, moved.view());
    }
    Outcome o{solver.cell_porosity(), solver.cell_pressure(), std::vector<double>(kDisks),
              std::vector<double>(kDisks), std::vector<double>(a.size())};
    solver.particle_forces(moved.view(), o.fx, o.fy);
    solver.pressure_at_midpoints(moved.x, moved.y, a, b, o.midpoint_pressure);
    return o;
  };
  const Outcome one = run(1);
  // Not trivially equal: nearly every cell's porosity between its floor (0.01) and 1, and
  // pressures that differ.
  const auto partly_solid = std::count_if(one.porosity.begin(), one.porosity.end(),
                                          [](double n) { return n > 0.05 && n < 0.999; });
  EXPECT_GE(partly_solid, 30); // of 35
  EXPECT_GT(*std::max_element(one.pressure.begin(), one.pressure.end()),
            *std::min_element(one.pressure.begin(), one.pressure.end()));
  for (int threads : {2, 3}) {
    const Outcome many = run(threads);
    EXPECT_EQ(many.porosity, one.porosity) << threads; // bitwise
    EXPECT_EQ(many.pressure, one.pressure) << threads;
    EXPECT_EQ(many.fx, one.fx) << threads;
    EXPECT_EQ(many.fy, one.fy) << threads;
    EXPECT_EQ(many.midpoint_pressure, one.midpoint_pressure) << threads;
  }
}

} // namespace
} // namespace mhdem::fluid
