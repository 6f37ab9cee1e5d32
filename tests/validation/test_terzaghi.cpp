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
// The set-up is tools/cases/terzaghi_case.hpp (shared with `mhdem-validate terzaghi`). Its
// choices, each forced by a mechanism that otherwise dominates the ~15 um settlement:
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
//   the same measured n, M_c and K_f as c_v: the theory's initial condition. The base pressure at
//   the end of the ramp is not a clean measure of it: it reads ~1 % high there (the base servo
//   overshoots the load by 0.5 % as the ramp ends and the column rings), and 1 % on u0 is +3 % on U
//   at T_v = 0.05 (U = 1 - mean u/u0, mean u/u0 = 0.75 there). Half a ramp later the base, still
//   undrained (the series gives u/u0 = 0.998 there), reads 1.001 u0. The measured end-of-ramp
//   value is checked against Skempton's separately.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cases/terzaghi_case.hpp"

namespace mhdem {
namespace {

using namespace cases;

TEST(Terzaghi, BondedBedConsolidatesLikeTheSeries) {
  const Scene scene = terzaghi_column_scene();
  const Simulation column = terzaghi_bonded_column(scene, 7, stdout);
  const fluid::GridSolver& grid0 = *column.pore_fluid()->grid();
  {
    std::vector<int> bonds_of(column.particles.size(), 0);
    for (std::size_t q = 0; q < column.bonds.size(); ++q)
      ++bonds_of[column.bonds.i[q]], ++bonds_of[column.bonds.j[q]];
    ASSERT_EQ(std::count(bonds_of.begin(), bonds_of.end(), 0), 0) << "a rattler (see the header)";
  }

  // (1) Drained: the constrained modulus under the same load step, and the theory's coefficients.
  const TerzaghiCoefficients c = terzaghi_coefficients(scene, column);
  ASSERT_TRUE(c.drained_settled) << "the drained column still moves after " << c.drained_steps
                                 << " steps";
  const double rho_bulk =
      (1.0 - c.porosity) * scene.particle.density + c.porosity * c.fluid_density;
  const double transit = c.height / std::sqrt(c.constrained_modulus / rho_bulk);
  std::printf("Terzaghi: cell porosity from the base:");
  for (double n : grid0.cell_porosity()) std::printf(" %.3f", n);
  std::printf("\n");
  std::printf("Terzaghi: %zu disks, %zu bonds, H %.4f m, n %.4f, M %.4g Pa, K_f %.4g Pa\n",
              column.particles.size(), column.bonds.size(), c.height, c.porosity,
              c.constrained_modulus, c.fluid_modulus);
  std::printf("Terzaghi: k series %.4g m^2 (bed porosity %.4g), c_v %.4g m^2/s, H^2/c_v %.4g s "
              "= %.0f elastic transits, u0 theory %.5g Pa\n",
              c.permeability.series, c.permeability.bed, c.cv, c.time_scale, c.time_scale / transit,
              c.u0_theory);
  // The skeleton must be quasi-static (issue: consolidation time >= 100 transit times).
  ASSERT_GE(c.time_scale / transit, 100.0);

  // (2) Undrained column, the same load step through the base.
  Simulation sim = column;
  sim.set_drained(false);
  const fluid::GridSolver& grid = *sim.pore_fluid()->grid();
  const double dy = c.height / kTerzaghiCells;
  const std::vector<double> checks = {0.05, 0.2, 0.5, 1.0};
  std::vector<double> degree, degree_theory, isochrone_error;
  const UndrainedRun run = consolidate_undrained(
      sim, c, checks, [](double) {},
      [&](double tv, double t) {
        double mean = 0.0, worst = 0.0;
        for (int k = 0; k < kTerzaghiCells; ++k) {
          const double u = grid.cell_pressure()[k] - c.pore_pressure;
          const double z = (kTerzaghiCells - k - 0.5) * dy / c.height; // from the drained face
          mean += u / kTerzaghiCells;
          worst = std::max(worst, std::abs(u / c.u0_theory - terzaghi_excess(z, tv)));
        }
        degree.push_back(1.0 - mean / c.u0_theory);
        degree_theory.push_back(terzaghi_degree(tv));
        isochrone_error.push_back(worst);
        std::printf("Terzaghi: T_v %.3f (t %.4g s): U %.4f, series %.4f (%+.2f %%), isochrone "
                    "max |u/u0 - series| %.4f\n",
                    tv, t, degree.back(), degree_theory.back(),
                    100.0 * (degree.back() / degree_theory.back() - 1.0), worst);
      });
  std::printf("Terzaghi: drained M from %lld steps; u0 at the base after the ramp %.5g Pa "
              "(Skempton %.5g Pa); load centroid %.3g s after the start\n",
              static_cast<long long>(c.drained_steps), run.u0_at_ramp_end, c.u0_theory,
              run.load_centroid);
  ASSERT_EQ(degree.size(), checks.size());
  EXPECT_TRUE(sim.bonds.breaks.empty()); // an elastic skeleton throughout

  // u0: the base pressure at the end of the ramp (drainage has not reached it: erfc(H/(2
  // sqrt(c_v t))) < 2e-3) is Skempton's undrained share of the load; 3 % as for the lumped test.
  EXPECT_NEAR(run.u0_at_ramp_end, c.u0_theory, 0.03 * c.u0_theory);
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
