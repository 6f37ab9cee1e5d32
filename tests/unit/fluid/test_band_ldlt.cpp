#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "fluid/band_ldlt.hpp"

namespace mhdem::fluid {
namespace {

// The 1D Poisson matrix tridiag(-1, 2, -1) of size n has the closed-form solution
// x_i = (i + 1)(n - i) / 2 for a right-hand side of ones (the discrete parabola).
TEST(BandLdlt, TridiagonalPoissonGivesTheParabola) {
  const int n = 50;
  BandLdlt a(n, 1);
  for (int i = 0; i < n; ++i) {
    a.lower(i, i) = 2.0;
    if (i > 0) a.lower(i, i - 1) = -1.0;
  }
  a.factorize();
  std::vector<double> x(n, 1.0);
  a.solve(x);
  for (int i = 0; i < n; ++i)
    // The exact answer is an integer or half-integer up to 650; the factorization of this
    // well-conditioned (kappa ~ 1e3) matrix loses ~3 digits of the 16: 1e-10 relative.
    EXPECT_NEAR(x[i], 0.5 * (i + 1) * (n - i), 1e-10 * 650) << "row " << i;
}

// The gridded fluid's Jacobian: diag c + dt sum T, off-diagonal -dt T for the four neighbours of
// an nx x ny grid numbered ix fastest (half-width nx), the couplings 20x the compressibility as
// at the DEM's time steps. Checked by the residual of the solve against the matrix itself.
struct Stencil {
  int nx, ny;
  std::vector<double> diagonal, east, north; // east: (c, c+1), north: (c, c+nx)
};

Stencil random_stencil(int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const int n = nx * ny;
  Stencil s{nx, ny, std::vector<double>(n), std::vector<double>(n, 0.0),
            std::vector<double>(n, 0.0)};
  for (int c = 0; c < n; ++c) s.diagonal[c] = 1e-9 * u(rng);
  for (int c = 0; c < n; ++c) {
    if (c % nx + 1 < nx) s.east[c] = -2e-8 * u(rng);
    if (c + nx < n) s.north[c] = -2e-8 * u(rng);
  }
  for (int c = 0; c < n; ++c) {
    s.diagonal[c] -= s.east[c] + s.north[c];
    if (c % nx > 0) s.diagonal[c] -= s.east[c - 1];
    if (c >= nx) s.diagonal[c] -= s.north[c - nx];
  }
  return s;
}

std::vector<double> multiply(const Stencil& s, const std::vector<double>& x) {
  const int n = s.nx * s.ny;
  std::vector<double> y(n);
  for (int c = 0; c < n; ++c) {
    double v = s.diagonal[c] * x[c];
    if (c % s.nx + 1 < s.nx) v += s.east[c] * x[c + 1];
    if (c % s.nx > 0) v += s.east[c - 1] * x[c - 1];
    if (c + s.nx < n) v += s.north[c] * x[c + s.nx];
    if (c >= s.nx) v += s.north[c - s.nx] * x[c - s.nx];
    y[c] = v;
  }
  return y;
}

TEST(BandLdlt, FivePointStencilSolvesToRounding) {
  // Even and odd counts (the passes take columns in pairs), half-widths 1, 2, 7, 30.
  for (const auto& [nx, ny] :
       {std::pair{30, 60}, std::pair{7, 3}, std::pair{1, 9}, std::pair{2, 5}, std::pair{2, 4}}) {
    const Stencil s = random_stencil(nx, ny, 11u + static_cast<unsigned>(nx));
    const int n = nx * ny;
    BandLdlt a(n, nx);
    for (int c = 0; c < n; ++c) {
      a.lower(c, c) = s.diagonal[c];
      if (c % nx + 1 < nx) a.lower(c + 1, c) = s.east[c];
      if (c + nx < n) a.lower(c + nx, c) = s.north[c];
    }
    a.factorize();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> rhs(n);
    for (double& v : rhs) v = 1e-6 * u(rng); // kg: a step's mass residuals
    std::vector<double> x = rhs;
    a.solve(x);
    const std::vector<double> back = multiply(s, x);
    double worst = 0.0, scale = 0.0;
    for (int c = 0; c < n; ++c) {
      worst = std::max(worst, std::abs(back[c] - rhs[c]));
      scale = std::max(scale, std::abs(rhs[c]));
    }
    // Backward stable: the residual is ~ n eps |A| |x|, here ~1e-13 of the right-hand side
    // for 1800 cells; 1e-11 leaves two digits of margin and still fails for a wrong factor.
    EXPECT_LT(worst, 1e-11 * scale) << nx << " x " << ny;
  }
}

TEST(BandLdlt, RefactorizingNewValuesGivesTheirSolution) {
  BandLdlt a(3, 2);
  a.lower(0, 0) = 4.0, a.lower(1, 1) = 4.0, a.lower(2, 2) = 4.0;
  a.factorize();
  a.set_zero();
  EXPECT_FALSE(a.factorized());
  // [[4,2,0],[2,5,1],[0,1,3]] x = [6,8,4] has x = [1,1,1].
  a.lower(0, 0) = 4.0, a.lower(1, 0) = 2.0, a.lower(1, 1) = 5.0, a.lower(2, 1) = 1.0;
  a.lower(2, 2) = 3.0;
  a.factorize();
  std::vector<double> x = {6.0, 8.0, 4.0};
  a.solve(x);
  for (double v : x) EXPECT_NEAR(v, 1.0, 1e-15); // exact up to a rounding or two
}

// Half-width 0 (a 1 x 1 grid has it): a diagonal matrix, x_i = rhs_i / a_ii, exactly.
TEST(BandLdlt, DiagonalMatrixDividesExactly) {
  BandLdlt a(3, 0);
  a.lower(0, 0) = 2.0, a.lower(1, 1) = 4.0, a.lower(2, 2) = 8.0;
  a.factorize();
  std::vector<double> x = {1.0, 1.0, 1.0};
  a.solve(x);
  EXPECT_EQ(x, (std::vector<double>{0.5, 0.25, 0.125}));
}

TEST(BandLdlt, RefusesAnIndefiniteMatrixAndASolveWithoutFactors) {
  BandLdlt a(2, 1);
  std::vector<double> x = {1.0, 1.0};
  EXPECT_THROW(a.solve(x), std::logic_error);
  a.lower(0, 0) = 1.0, a.lower(1, 0) = 2.0, a.lower(1, 1) = 1.0; // eigenvalues 3 and -1
  EXPECT_THROW(a.factorize(), std::runtime_error);
  EXPECT_FALSE(a.factorized());
}

} // namespace
} // namespace mhdem::fluid
