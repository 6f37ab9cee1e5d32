// Averaged pure rotation rate (physics.md §8): zero for gear-like rolling, Omega for a rigid
// rotation of a cluster; the area-weighted spin alongside.

#include <gtest/gtest.h>

#include <cmath>

#include "measure/apr.hpp"

namespace mhdem::measure {
namespace {

Snapshot box_snapshot(double x0, double x1, double y0, double y1) {
  Snapshot s;
  s.walls.position = {x0, x1, y0, y1};
  return s;
}

void add_disk(Snapshot& s, double x, double y, double r, double vx, double vy, double w) {
  ParticleSnapshot& p = s.particles;
  p.id.push_back(static_cast<std::int64_t>(p.id.size()));
  p.x.push_back(x);
  p.y.push_back(y);
  p.r.push_back(r);
  p.vx.push_back(vx);
  p.vy.push_back(vy);
  p.omega.push_back(w);
  p.fx.push_back(0.0);
  p.fy.push_back(0.0);
  p.torque.push_back(0.0);
}

// Contacts between every pair of disks whose gap is below `tol`.
void add_contacts(Snapshot& s, double tol) {
  const ParticleSnapshot& p = s.particles;
  for (std::size_t a = 0; a < p.x.size(); ++a)
    for (std::size_t b = a + 1; b < p.x.size(); ++b) {
      const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a], d = std::hypot(dx, dy);
      if (d > p.r[a] + p.r[b] + tol) continue;
      ContactSnapshot& c = s.contacts;
      c.i.push_back(static_cast<std::int64_t>(a));
      c.j.push_back(static_cast<std::int64_t>(b));
      c.fn.push_back(1.0);
      c.fs.push_back(0.0);
      c.moment.push_back(0.0);
      c.overlap.push_back(p.r[a] + p.r[b] - d);
      c.nx.push_back(dx / d);
      c.ny.push_back(dy / d);
      c.bonded.push_back(0);
    }
}

TEST(Apr, GearLikeRollingPairHasZeroPureRotation) {
  // R_1 w_1 = -R_2 w_2: 0.002 x 30 = -(0.004 x -15).
  // Zero up to the rounding of R w (0.06 m rad/s): 1e-14 rad/s against spins of 15-30 rad/s.
  EXPECT_NEAR(pure_rotation_rate(0.002, 30.0, 0.004, -15.0), 0.0, 1e-14);
  Snapshot s = box_snapshot(0.0, 0.02, 0.0, 0.02);
  add_disk(s, 0.008, 0.01, 0.002, 0.0, 0.0, 30.0);
  add_disk(s, 0.014, 0.01, 0.004, 0.0, 0.0, -15.0);
  add_contacts(s, 1e-12);
  const AprSnapshot a = apr_map(s, 1, 1);
  ASSERT_EQ(a.count[0], 1.0);
  EXPECT_NEAR(a.rate[0], 0.0, 1e-14); // as above: rounding of the two products only
  // The plain spin is not zero: area-weighted (4 x 30 + 16 x -15)/20 = -6 rad/s.
  EXPECT_NEAR(a.spin[0], -6.0, 1e-12);
}

TEST(Apr, RigidRotationOfAClusterGivesOmegaInEveryCell) {
  const double omega = 2.5; // [rad/s]
  Snapshot s = box_snapshot(-0.05, 0.05, -0.05, 0.05);
  // A 6 x 6 square cluster of touching disks of two sizes (rows alternate), rotating rigidly
  // about the origin: v = Omega x r, w = Omega for every disk.
  double y = -0.03;
  for (int row = 0; row < 6; ++row) {
    const double r = row % 2 ? 0.004 : 0.006;
    for (int col = 0; col < 6; ++col) {
      const double x = -0.03 + col * 2.0 * r;
      add_disk(s, x, y, r, -omega * y, omega * x, omega);
    }
    y += row % 2 ? 0.010 : 0.010; // 0.006 + 0.004: rows touch
  }
  add_contacts(s, 1e-9);
  const AprSnapshot a = apr_map(s, 4, 4);
  double contacts = 0.0;
  for (std::size_t k = 0; k < a.rate.size(); ++k) {
    contacts += a.count[k];
    if (a.count[k] > 0.0) {
      EXPECT_NEAR(a.rate[k], omega, 1e-12) << "cell " << k;
    } else {
      EXPECT_TRUE(std::isnan(a.rate[k]));
    }
    if (!std::isnan(a.spin[k])) {
      EXPECT_NEAR(a.spin[k], omega, 1e-12);
    }
  }
  EXPECT_EQ(contacts, static_cast<double>(s.contacts.i.size()));
  EXPECT_GT(contacts, 30.0);
}

} // namespace
} // namespace mhdem::measure
