// A single bonded pair driven kinematically through the bond kernel (physics.md §1.3–1.8):
// each break mode at its strength, the §1.6 order, the ellipse of Eq. 5, elastic return under
// small cycles, and the unbonded law with mu^b after breakage.

#include <gtest/gtest.h>

#include <cmath>

#include "contact/mh_bond_law.hpp"
#include "contact/pair_forces.hpp"
#include "material/bond_geometry.hpp"
#include "material/mh_modulus.hpp"

namespace mhdem::contact {
namespace {

constexpr double kRadius = 3.9e-3; // two equal disks: R̄ = r
constexpr double kSigmaW = 10.0e6; // pore pressure [Pa]
constexpr double kDt = 1.0e-7;     // [s]

struct BondedPair {
  ParticleSet p;
  ContactStore pairs;
  BondStore bonds;
  ContactParameters params;
  BondStrengthLaw law;

  explicit BondedPair(double gap = 0.0) {
    p.resize(2);
    p.r = {kRadius, kRadius};
    p.x = {0.0, 2.0 * kRadius + gap};
    p.y = {0.0, 0.0};
    for (std::size_t k = 0; k < 2; ++k) {
      p.id[k] = static_cast<std::int64_t>(k);
      p.set_mass_properties(k, 2650.0, 1.0);
    }
    pairs.rebuild({0}, {1}, 2);
    params.kn = 6e8;
    params.kun = 6e8 / 0.95;
    params.ks = 4e8;
    params.friction = 0.5;
    params.bond_friction = 0.3; // differs from mu^p so the post-break test can tell them apart
    params.rolling_beta = 0.5;
    const material::BondGeometry g = material::bond_geometry(kRadius, 1.05, 1e-5);
    const material::BondStiffness s =
        material::bond_stiffness(g, material::young_modulus(kSigmaW, law.mh), 1.0);
    bonds.add(0, 1, bond_constants(g, s, RollingLengthFactor::bond_width));
  }

  // Disk 1 moves away from disk 0 at `opening` along the current normal n and at `sliding` along
  // t, for one step (so the bond sees exactly these rates); the disks spin at omega0, omega1.
  BondBreak step(double opening, double sliding, double omega0, double omega1) {
    const double dx = p.x[1] - p.x[0], dy = p.y[1] - p.y[0], d = std::hypot(dx, dy);
    const double nx = dx / d, ny = dy / d;
    const double vx = opening * nx - sliding * ny, vy = opening * ny + sliding * nx;
    p.vx = {0.0, vx};
    p.vy = {0.0, vy};
    p.omega = {omega0, omega1};
    bond_forces<false>({&p, &bonds, &law, kSigmaW, nullptr, kDt});
    p.x[1] += vx * kDt;
    p.y[1] += vy * kDt;
    return bonds.size() ? bonds.broke[0] : BondBreak::intact;
  }

  double fn() const { return bonds.kn[0] * bonds.normal_displacement[0]; }

  // R_t, R_c of this bond at the rate the kernel sees for a normal speed v.
  material::BondNormalStrength strength(double normal_speed) const {
    const double rate = std::abs(normal_speed) / bonds.mean_thickness[0] * 6000.0;
    return material::bond_normal_strength(bonds.width[0], 1.0,
                                          material::bond_strength_limits(kSigmaW, rate, law.mh));
  }
};

// The kernel checks after each spring update, so a break is found within one increment of the
// strength: the tolerance is one increment, K u' dt, relative to the strength.
TEST(MhBondLaw, PureTensionBreaksAtTensileStrength) {
  BondedPair b;
  const double v = 1e-3; // opening speed [m/s]: one increment = K_n v dt ~ 0.3 N
  const material::BondNormalStrength r = b.strength(v);
  double last = 0.0;
  int steps = 0;
  while (b.step(v, 0.0, 0.0, 0.0) == BondBreak::intact && steps < 10000000) {
    last = b.fn();
    ++steps;
  }
  ASSERT_EQ(b.bonds.broke[0], BondBreak::tension);
  const double increment = b.bonds.kn[0] * v * kDt;
  EXPECT_NEAR(-last, r.tension, increment);
  EXPECT_GT(-last, r.tension - increment);
}

TEST(MhBondLaw, PureCompressionBreaksAtCompressiveStrength) {
  BondedPair b;
  const double v = -1e-3; // closing
  const material::BondNormalStrength r = b.strength(v);
  double last = 0.0;
  int steps = 0;
  while (b.step(v, 0.0, 0.0, 0.0) == BondBreak::intact && steps < 10000000) {
    last = b.fn();
    ++steps;
  }
  ASSERT_EQ(b.bonds.broke[0], BondBreak::compression);
  EXPECT_NEAR(last, r.compression, b.bonds.kn[0] * 1e-3 * kDt); // one increment (above)
}

// Pure shear with F_n^b = 0: the slip is a sliding of disk 1 along t; R_s(0) = f_s g_s X(0).
TEST(MhBondLaw, PureShearBreaksAtShearResistanceAtZeroNormalForce) {
  BondedPair b;
  const double v = 1e-3;                                  // along +y = t for n = +x
  const material::BondNormalStrength r = b.strength(0.0); // no normal motion: the rate floor
  const double rs =
      b.bonds.shear_factor[0] * material::envelope_factor(0.0, r.tension, r.compression);
  double last = 0.0;
  int steps = 0;
  // Sliding along the current t keeps u_n' = 0; the centre distance still grows to second order
  // (slip^2 / 2d ~ 1e-9 m), so F_n^b stays below 1e-3 R_s and X(F_n^b) within 2e-3 of X(0).
  while (b.step(0.0, v, 0.0, 0.0) == BondBreak::intact && steps < 10000000) {
    last = b.bonds.shear_force[0];
    ++steps;
  }
  ASSERT_EQ(b.bonds.broke[0], BondBreak::shear_rolling);
  EXPECT_LT(std::abs(b.fn()), 1e-3 * rs);
  // Tolerance: one shear increment K_s v dt plus the 1e-3 shift of X through F_n^b.
  EXPECT_NEAR(std::abs(last), rs, b.bonds.ks[0] * v * kDt + 2e-3 * rs);
}

// Shear and rolling together: the bond breaks where (F_s/R_s)^2 + (M/R_r)^2 reaches 1 (Eq. 5).
TEST(MhBondLaw, CombinedShearAndRollingBreaksOnTheEllipse) {
  for (const double mix : {0.25, 1.0, 4.0}) { // relative rate of rolling vs shear loading
    BondedPair b;
    const material::BondNormalStrength r = b.strength(0.0);
    const double x = material::envelope_factor(0.0, r.tension, r.compression);
    const double rs = b.bonds.shear_factor[0] * x, rr = b.bonds.rolling_factor[0] * x;
    // Equal and opposite spins: no slip (omega_i r_i + omega_j r_j = 0), pure relative rotation.
    const double omega = mix * 1e-3 / kRadius;
    double ratio_before = 0.0;
    int steps = 0;
    while (steps < 10000000) {
      const BondBreak f = b.step(0.0, 1e-3, 0.5 * omega, -0.5 * omega);
      if (f != BondBreak::intact) {
        EXPECT_EQ(f, BondBreak::shear_rolling);
        break;
      }
      const double a = b.bonds.shear_force[0] / rs, c = b.bonds.moment[0] / rr;
      ratio_before = a * a + c * c;
      ++steps;
    }
    // Just before the break the state is inside the ellipse and within a few increments of it.
    EXPECT_LT(ratio_before, 1.0);
    EXPECT_GT(ratio_before, 0.995) << "mix " << mix; // 0.5 %: increments + the n rotation
  }
}

// Small cycles of shear and opening well inside the envelope: no break, and back at the start
// the bond carries no force (linear springs, zero reference state).
TEST(MhBondLaw, SmallCyclicShearIsElasticAndReturnsToZero) {
  BondedPair b;
  const double v = 1e-3;
  for (int cycle = 0; cycle < 5; ++cycle)
    for (const double sign : {1.0, -1.0, -1.0, 1.0})
      for (int s = 0; s < 200; ++s)
        ASSERT_EQ(b.step(0.2 * sign * v, sign * v, 0.0, 0.0), BondBreak::intact);
  // Exact return of the displacement up to rounding of 4000 increments of 1e-10 m.
  EXPECT_NEAR(b.fn(), 0.0, 1e-6 * b.bonds.kn[0] * 2e-8);
  EXPECT_NEAR(b.bonds.shear_force[0], 0.0, 1e-6 * b.bonds.ks[0] * 2e-8);
  EXPECT_EQ(b.bonds.breaks.size(), 0u);
}

// Ten times the rate: the compressive strength moves by xi (Eq. 9) per decade.
TEST(MhBondLaw, StrengthAtTenTimesTheRateDiffersByXi) {
  for (const double temperature : {268.0, 274.0, 283.0}) {
    BondedPair b;
    b.law.mh.temperature = temperature;
    const double v = 1e-4;
    const double r1 = b.strength(v).compression, r10 = b.strength(10.0 * v).compression;
    const double xi = material::rate_coefficient(kSigmaW, temperature, b.law.mh.rate);
    // Both rates are above the 1e-3 %/min floor and the strength above its floor: exact up to
    // rounding of log10 and the products.
    EXPECT_NEAR((r10 - r1) / (b.bonds.width[0] * 1.0), xi, 1e-9 * std::abs(xi) + 1e-6);
  }
}

// After a break the pair is an unbonded contact and slides at mu^b F_n^p.
TEST(MhBondLaw, AfterBreakagePairSlidesWithBondFriction) {
  BondedPair b(-1e-5); // overlapping by 10 um: F_n^p = K_n 1e-5 = 6 kN
  b.pairs.history.bond_broken[0] = 1;
  pair_forces<false, false, true>({&b.p, &b.pairs, &b.params, kDt});
  const double fn = b.pairs.normal_force[0];
  EXPECT_NEAR(fn, 6e8 * 1e-5, 1e-9 * fn); // rounding of the centre distance (1e-16 x 8 mm)
  b.p.vy = {0.0, 100.0}; // a slip of 10 um in one step: K_s 1e-5 = 4 kN > mu F_n, it slides
  pair_forces<false, false, true>({&b.p, &b.pairs, &b.params, kDt});
  EXPECT_DOUBLE_EQ(std::abs(b.pairs.shear_force_total[0]), 0.3 * fn); // mu^b, not mu^p = 0.5
  b.pairs.history.bond_broken[0] = 0;
  pair_forces<false, false, true>({&b.p, &b.pairs, &b.params, kDt});
  EXPECT_DOUBLE_EQ(std::abs(b.pairs.shear_force_total[0]), 0.5 * fn);
}

} // namespace
} // namespace mhdem::contact
