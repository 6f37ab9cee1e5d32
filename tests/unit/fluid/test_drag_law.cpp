#include <gtest/gtest.h>

#include <cmath>

#include "fluid/drag_law.hpp"

namespace mhdem::fluid {
namespace {

TEST(DragLaw, ReynoldsNumberOfPaperEq17) {
  // Re = n rho d |slip|/mu = 0.4 * 1000 * 7.8e-3 * 0.01 / 1e-3 = 31.2 (exact in decimal; 1e-12
  // relative is the rounding of four products).
  EXPECT_NEAR(reynolds(0.4, 1000.0, 7.8e-3, -0.01, 1e-3), 31.2, 31.2 * 1e-12);
}

TEST(DragLaw, DragCoefficientBranches) {
  // Re = 1: 24 (1 + 0.15) = 27.6; Re = 100: 0.24 (1 + 0.15 * 100^0.687) = 1.0917311;
  // Re = 2000: 0.44 (Newton regime). 1e-7 relative: hand values to 8 digits.
  EXPECT_NEAR(drag_coefficient(1.0), 27.6, 27.6 * 1e-12);
  EXPECT_NEAR(drag_coefficient(100.0), 1.0917311, 1.1e-7);
  EXPECT_DOUBLE_EQ(drag_coefficient(2000.0), 0.44);
  // Stokes limit: C_D Re -> 24 as Re -> 0, finite where C_D itself diverges.
  EXPECT_DOUBLE_EQ(drag_coefficient_times_reynolds(0.0), 24.0);
  // Continuity note: Schiller-Naumann gives 0.43829 at Re = 1000 against Newton's 0.44, a jump of
  // 0.39 % at the switch (the published law is discontinuous; we keep it as published).
  const double below = drag_coefficient(1000.0), above = drag_coefficient(1000.0 * (1 + 1e-12));
  EXPECT_NEAR(below, 0.4382881, 1e-7);
  EXPECT_NEAR(above / below - 1.0, 0.0039, 0.0001); // 4 digits of the 0.39 % jump
}

TEST(DragLaw, ErgunBelowTheSwitch) {
  // n = 0.4, rho = 1000, mu = 1e-3, d = 1 mm, slip 0.01 m/s:
  // 150 (0.6^2) 1e-3/(0.4 * 1e-6) + 1.75 * 0.6 * 1000 * 0.01/1e-3 = 135000 + 10500 = 145500.
  // 1e-12 relative: a few rounded products.
  EXPECT_NEAR(interphase_coefficient(0.4, 1000.0, 1e-3, 1e-3, 0.01), 145500.0, 145500.0 * 1e-12);
  // physics.md §6.4 magnitudes for d = 7.8 mm at zero slip: 7.9e3 at n2 = 0.2 and 2.4e3 at
  // n3 = 0.387 (two digits quoted: +-0.05e3).
  EXPECT_NEAR(interphase_coefficient(0.2, 1000.0, 1e-3, 7.8e-3, 0.0), 7.9e3, 0.05e3);
  EXPECT_NEAR(interphase_coefficient(equivalent_3d_porosity(0.2), 1000.0, 1e-3, 7.8e-3, 0.0), 2.4e3,
              0.05e3);
}

TEST(DragLaw, WenYuAboveTheSwitch) {
  // n = 0.9, same fluid, d = 1 mm, slip 0.01: Re = 9, C_D Re = 24 (1 + 0.15 * 9^0.687) = 40.28798,
  // beta = 0.75 * 40.28798 * 0.1 * 0.9^-2.65 * 1e-3/1e-6 = 3994.7909 (hand value, 8 digits).
  EXPECT_NEAR(interphase_coefficient(0.9, 1000.0, 1e-3, 1e-3, 0.01), 3994.7909, 1e-4);
  // Equivalent form of §6.4: 0.75 C_D n (1-n) rho |slip| n^-2.65/d, to rounding.
  const double cd = drag_coefficient(9.0);
  EXPECT_NEAR(interphase_coefficient(0.9, 1000.0, 1e-3, 1e-3, 0.01),
              0.75 * cd * 0.9 * 0.1 * 1000.0 * 0.01 * std::pow(0.9, -2.65) / 1e-3, 1e-9);
  // No solid, no drag.
  EXPECT_EQ(interphase_coefficient(1.0, 1000.0, 1e-3, 1e-3, 0.01), 0.0);
}

TEST(DragLaw, SwitchAtPointEightIsTheKnownGidaspowJump) {
  // At n = 0.8 and zero slip Ergun gives 150 * 0.04/0.8 = 7.5 mu/d^2 and Wen-Yu
  // 0.75 * 24 * 0.2 * 0.8^-2.65 = 6.503 mu/d^2: the switch is discontinuous by -13.3 % (a
  // property of the published law, not a bug). 1e-4: ratio quoted to 4 digits.
  const double ergun = interphase_coefficient(0.8, 1000.0, 1e-3, 1e-3, 0.0);
  const double wen_yu = interphase_coefficient(0.8 + 1e-12, 1000.0, 1e-3, 1e-3, 0.0);
  EXPECT_NEAR(ergun, 7.5e3, 7.5e3 * 1e-12);
  EXPECT_NEAR(wen_yu / ergun, 0.8671, 1e-4);
}

TEST(DragLaw, EquivalentThreeDimensionalPorosity) {
  // physics.md §6.3: 0.20 -> 0.387 (three digits quoted: +-0.0005); exact 0.3865068.
  EXPECT_NEAR(equivalent_3d_porosity(0.20), 0.387, 0.0005);
  EXPECT_NEAR(equivalent_3d_porosity(0.20), 0.3865068384, 1e-10);
  EXPECT_DOUBLE_EQ(equivalent_3d_porosity(1.0), 1.0); // no solid stays no solid
  EXPECT_DOUBLE_EQ(drag_porosity(PorosityMode::raw2d, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(drag_porosity(PorosityMode::equivalent3d, 0.2), equivalent_3d_porosity(0.2));
}

TEST(DragLaw, ParticleSharesAddUpToTheCellDrag) {
  // Three disks fill 1 - n of a cell of volume 1e-3 m^3: their shares beta slip V_i/(1 - n) must
  // add up to beta slip V_cell (what the fluid receives). Rounding only: 1e-12 relative.
  const double volumes[] = {1e-4, 2.5e-4, 0.5e-4};
  const double cell = 1e-3, porosity = 1.0 - (1e-4 + 2.5e-4 + 0.5e-4) / cell;
  const double beta = 2400.0, slip = 0.03;
  double total = 0.0;
  for (double v : volumes) total += particle_drag(beta, slip, v, porosity);
  EXPECT_NEAR(total, beta * slip * cell, 1e-12 * beta * slip * cell);
}

// The per-slip drag of a cell's disks (what GridSolver::particle_forces uses) against the share
// particle_drag(mixture_drag_coefficient(interphase_coefficient)) it replaces, per unit volume
// and slip: the same law regrouped, so equal to rounding (1e-14 relative: a few products and
// quotients, each 1e-16). Both porosity modes, both sides of Ergun's limit, zero to large slip.
TEST(DragLaw, PerSlipDragIsTheParticleShare) {
  const double rho = 1025.0, mu = 1.4e-3, d = 7.8e-3, volume = 2.0e-6;
  int split = 0, whole = 0;
  for (double n : {0.05, 0.2, 0.5, 0.75, 0.81, 0.9, 0.99})
    for (PorosityMode mode : {PorosityMode::equivalent3d, PorosityMode::raw2d})
      for (double slip : {0.0, 1e-6, 1e-3, 0.3, 20.0}) {
        const double nd = drag_porosity(mode, n);
        // The share at this slip magnitude per unit volume and slip component (a component of
        // 1 m/s: at a given magnitude the share is linear in the component).
        const double beta =
            mixture_drag_coefficient(interphase_coefficient(nd, rho, mu, d, slip), nd, n);
        const double expected = particle_drag(beta, 1.0, volume, n) / volume;
        const ParticleDragPerSlip k = particle_drag_per_slip(nd, n, rho, mu, d);
        const double per_slip_at = particle_drag_per_slip_at(nd, n, rho, mu, d, slip);
        EXPECT_NEAR(per_slip_at, expected, 1e-14 * expected) << n << " " << slip;
        EXPECT_EQ(k.split, nd <= kErgunMaxPorosity) << n;
        if (k.split) {
          EXPECT_NEAR(k.linear + k.quadratic * slip, per_slip_at, 1e-14 * per_slip_at) << n;
          ++split;
        } else {
          ++whole;
        }
      }
  // Both branches were exercised (Ergun and Wen-Yu cells).
  EXPECT_GT(split, 20);
  EXPECT_GT(whole, 5);
  // No solid in the cell: no drag, whatever the slip.
  EXPECT_EQ(particle_drag_per_slip_at(1.0, 1.0, rho, mu, d, 0.1), 0.0);
  const ParticleDragPerSlip empty = particle_drag_per_slip(1.0, 1.0, rho, mu, d);
  EXPECT_TRUE(empty.split);
  EXPECT_EQ(empty.linear + empty.quadratic, 0.0);
}

} // namespace
} // namespace mhdem::fluid
