// Contact fabric (physics.md §8): rose, fabric tensor, anisotropy and principal direction of
// regular packings whose answers are known exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/fabric.hpp"

namespace mhdem::measure {
namespace {

// Disk-disk contacts (normals from i to j) of lattice points closer than `reach`; `force` marks
// the contacts whose normal is within 1e-9 of `force_direction` (mod pi), others carry fn = 0.
ContactSnapshot lattice_contacts(const std::vector<double>& x, const std::vector<double>& y,
                                 double reach, double force_direction = NAN) {
  ContactSnapshot c;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b) {
      const double dx = x[b] - x[a], dy = y[b] - y[a], d = std::hypot(dx, dy);
      if (d > reach) continue;
      c.i.push_back(static_cast<std::int64_t>(a));
      c.j.push_back(static_cast<std::int64_t>(b));
      c.nx.push_back(dx / d);
      c.ny.push_back(dy / d);
      const double cross = std::abs(std::sin(std::atan2(dy, dx) - force_direction));
      c.fn.push_back(std::isnan(force_direction) || cross < 1e-9 ? 1.0 : 0.0);
      c.fs.push_back(0.0);
      c.moment.push_back(0.0);
      c.overlap.push_back(0.0);
      c.bonded.push_back(0);
    }
  return c;
}

TEST(Fabric, HexagonalPackingHasThreeEqualDirectionsAndNoAnisotropy) {
  // 12 x 12 hexagonal lattice of unit spacing: every contact normal is at 0, 60 or 120 degrees.
  std::vector<double> x, y;
  for (int row = 0; row < 12; ++row)
    for (int col = 0; col < 12; ++col) {
      x.push_back(col + 0.5 * (row % 2));
      y.push_back(row * std::sqrt(3.0) / 2.0);
    }
  const ContactSnapshot c = lattice_contacts(x, y, 1.0 + 1e-9);
  const FabricSnapshot f = fabric_snapshot(c, 18);
  const double n = static_cast<double>(f.all.contacts);
  ASSERT_GT(n, 300.0);
  // The known 18-bin (10 degree) pattern: contacts only in bins 0, 6 and 12 (0, 60 and 120
  // degrees); mirrored to 360 degrees, the six petals of the hexagon.
  double sum = 0.0;
  for (int b = 0; b < 18; ++b) {
    sum += f.all.counts[b];
    if (b % 6 != 0) {
      EXPECT_EQ(f.all.counts[b], 0.0) << "bin " << b;
    }
  }
  EXPECT_EQ(sum, n);
  EXPECT_EQ(f.all.counts[0], 12.0 * 11.0); // 11 horizontal contacts in each of the 12 rows
  // Equal weights of the three lattice directions (an infinite lattice):
  const std::vector<double> nx = {1.0, 0.5, -0.5},
                            ny = {0.0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 2};
  const FabricSet hex = fabric_of(nx, ny, {}, 6);
  // Six bins of 30 degrees, normals mod pi at 0, 60, 120 degrees: bins 0, 2, 4 hold one each;
  // the mirrored 360 degree rose then has six equal petals.
  EXPECT_EQ(hex.counts, (std::vector<double>{1, 0, 1, 0, 1, 0}));
  // F = I/2 exactly for three directions 60 degrees apart; a = 0 to rounding (1e-15 x a few ops).
  EXPECT_NEAR(hex.tensor[0], 0.5, 1e-15);
  EXPECT_NEAR(hex.tensor[3], 0.5, 1e-15);
  EXPECT_NEAR(hex.tensor[1], 0.0, 1e-15);
  EXPECT_NEAR(hex.anisotropy, 0.0, 1e-14);
  // The finite lattice: the three counts differ only through its boundary rows, which makes a
  // small, at most 2 x the boundary share 1/12.
  EXPECT_LT(f.all.anisotropy, 2.0 / 12.0);
}

TEST(Fabric, RotatedSquarePackingGivesTheRotatedPrincipalDirection) {
  const double alpha = 0.3; // rotation of the lattice [rad]
  std::vector<double> x, y;
  for (int row = 0; row < 10; ++row)
    for (int col = 0; col < 10; ++col) {
      x.push_back(col * std::cos(alpha) - row * std::sin(alpha));
      y.push_back(col * std::sin(alpha) + row * std::cos(alpha));
    }
  // All lattice contacts, but only those along the rotated x axis carry force.
  const ContactSnapshot c = lattice_contacts(x, y, 1.0 + 1e-9, alpha);
  const FabricSnapshot f = fabric_snapshot(c, 18);
  ASSERT_EQ(f.all.contacts, 180u); // 2 x 10 x 9
  // All contacts: 90 along alpha, 90 along alpha + 90 degrees -> F = I/2, a = 0 (to rounding).
  EXPECT_NEAR(f.all.anisotropy, 0.0, 1e-12);
  // Force-carrying ones all along alpha: F = n n, a = 2 (F_1 = 1, F_2 = 0), direction alpha,
  // to rounding of the lattice coordinates (1e-12).
  EXPECT_EQ(f.force.contacts, 90u);
  EXPECT_NEAR(f.force.anisotropy, 2.0, 1e-12);
  EXPECT_NEAR(f.force.principal_direction, alpha, 1e-12);
  // The rose of the force-carrying contacts: all in the bin of 0.3 rad = 17.2 degrees (bin 1).
  EXPECT_EQ(f.force.counts[1], 90.0);
  // A direction past 90 degrees maps into [0, pi).
  const std::array<double, 4> t = {0.2, -0.3, -0.3, 0.8};
  const PrincipalAxes p = principal_axes(t);
  EXPECT_GT(p.direction, std::numbers::pi / 2);
  EXPECT_LT(p.direction, std::numbers::pi);
}

TEST(Fabric, RoseBinsCoverHalfTurn) {
  EXPECT_EQ(rose_bin(1.0, 0.0, 18), 0);
  EXPECT_EQ(rose_bin(-1.0, 0.0, 18), 0); // theta = pi -> 0 (mod pi)
  EXPECT_EQ(rose_bin(-1.0, -0.0, 18), 0);
  EXPECT_EQ(rose_bin(0.0, -1.0, 18), 9); // -90 degrees -> 90
  EXPECT_EQ(rose_bin(std::cos(3.1), std::sin(3.1), 18), 17);
}

} // namespace
} // namespace mhdem::measure
