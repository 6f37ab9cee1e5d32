// The strength bound of the bond pass (mh_bond_law.hpp: strength_floor, surely_intact) is safe:
// on bonds driven kinematically to every failure mode, the set of broken bonds and every force
// are bitwise the same with and without the shortcut, and wherever the shortcut calls a bond
// intact, the exact check at the bond's own strain rate does too.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "contact/mh_bond_law.hpp"
#include "material/bond_geometry.hpp"
#include "material/mh_modulus.hpp"
#include "support/uniform_sequence.hpp"

namespace mhdem::contact {
namespace {

constexpr double kSigmaW = 10.0e6;
constexpr double kDt = 1.0e-7;
constexpr int kPairs = 240;

// Pairs of disks far apart from each other, each bonded; disk 2k is fixed, disk 2k+1 moves at a
// fixed velocity (in a third of the pairs sliding, both disks spinning; else straight apart or
// together), speeds spread over three decades, so that the bonds break in tension, compression
// and shear/rolling at different times and strain rates.
struct Bonds {
  ParticleSet p;
  BondStore bonds;
  ContactParameters params;
  BondStrengthLaw law;
  std::vector<double> vx, vy, w;
  std::vector<double> pressure; // per bond (grid mode)

  Bonds(const MhBondParameters& mh, bool strength_bound) {
    law.mh = mh;
    law.strength_bound = strength_bound;
    params.kn = 6e8;
    params.ks = 4e8;
    params.rolling_beta = 0.5;
    params.damping_ratio = 0.1;
    p.resize(2 * kPairs);
    vx.assign(2 * kPairs, 0.0);
    vy.assign(2 * kPairs, 0.0);
    w.assign(2 * kPairs, 0.0);
    test::UniformSequence uniform(12345);
    for (int k = 0; k < kPairs; ++k) {
      const double r = 3.0e-3 + 1.5e-3 * uniform();
      const double gap = (uniform() - 0.5) * 2e-5; // overlapping and apart
      const double angle = 6.283185307179586 * uniform();
      const std::size_t a = 2 * k, b = 2 * k + 1;
      p.r[a] = p.r[b] = r;
      p.x[a] = 0.1 * k;
      p.y[a] = 0.0;
      p.x[b] = p.x[a] + (2 * r + gap) * std::cos(angle);
      p.y[b] = p.y[a] + (2 * r + gap) * std::sin(angle);
      for (std::size_t m : {a, b}) {
        p.id[m] = static_cast<std::int64_t>(m);
        p.set_mass_properties(m, 2650.0, 1.0);
      }
      const double speed = 1e-3 * std::pow(10.0, 3.0 * uniform());
      if (k % 3 == 2) { // mixed: sliding and spinning
        const double dir = 6.283185307179586 * uniform();
        vx[b] = speed * std::cos(dir);
        vy[b] = speed * std::sin(dir);
        w[a] = (uniform() - 0.5) * speed / r;
        w[b] = (uniform() - 0.5) * speed / r;
      } else { // pure opening (tension) or closing (compression)
        const double sign = k % 3 == 0 ? 1.0 : -1.0;
        vx[b] = sign * speed * std::cos(angle);
        vy[b] = sign * speed * std::sin(angle);
      }
      const material::BondGeometry g = material::bond_geometry(r, 0.3 + uniform(), 1e-5);
      const material::BondStiffness st =
          material::bond_stiffness(g, material::young_modulus(kSigmaW, mh), 1.0);
      bonds.add(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b),
                bond_constants(g, st, RollingLengthFactor::bond_width));
      pressure.push_back(kSigmaW * (0.5 + uniform()));
    }
    prepare_bond_dashpots(p, bonds, params);
    p.vx = vx;
    p.vy = vy;
    p.omega = w;
  }

  void step(bool grid) {
    bond_forces<true>({&p, &bonds, &law, kSigmaW, grid ? pressure.data() : nullptr, kDt});
  }
  void move_and_remove_broken(bool grid) {
    for (std::size_t m = 0; m < p.size(); ++m) {
      p.x[m] += vx[m] * kDt;
      p.y[m] += vy[m] * kDt;
    }
    // Keep the per-bond pressures aligned with the bonds that stay.
    std::vector<double> kept;
    for (std::size_t q = 0; q < bonds.size(); ++q)
      if (bonds.broke[q] == BondBreak::intact) kept.push_back(pressure[q]);
    if (grid) pressure = kept;
    bonds.remove_broken();
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The exact §1.6 check of bond q at the rate the kernel uses (bond_normal, time scale 1).
BondBreak exact_failure(const Bonds& s, std::size_t q, double sigma_w) {
  const BondStore& b = s.bonds;
  const double fn = b.kn[q] * b.normal_displacement[q];
  const double rate = b.normal_strain_rate[q] * s.law.rate_to_percent_per_min;
  const material::BondNormalStrength r = material::bond_normal_strength(
      b.width[q], 1.0, material::bond_strength_limits(sigma_w, rate, s.law.mh));
  const double x = material::envelope_factor(fn, r.tension, r.compression);
  return material::classify_bond_failure(fn, b.shear_force[q], b.moment[q], r.tension,
                                         r.compression, b.shear_factor[q] * x,
                                         b.rolling_factor[q] * x);
}

void run_both(const MhBondParameters& mh, bool grid, bool expect_shortcuts) {
  Bonds with(mh, true), without(mh, false);
  std::int64_t broken = 0, shortcuts = 0, checks = 0;
  std::vector<int> modes(4, 0);
  const double log10_min_rate = std::log10(mh.rate.min_rate);
  for (int step = 0; step < 20000 && with.bonds.size() > 0; ++step) {
    with.step(grid);
    without.step(grid);
    ASSERT_EQ(with.bonds.size(), without.bonds.size());
    ASSERT_TRUE(std::memcmp(with.bonds.broke.data(), without.bonds.broke.data(),
                            with.bonds.size() * sizeof(BondBreak)) == 0)
        << "step " << step;
    ASSERT_TRUE(std::memcmp(with.bonds.load.data(), without.bonds.load.data(),
                            with.bonds.size() * sizeof(PairLoad)) == 0)
        << "step " << step;
    for (auto m : {&BondStore::normal_force, &BondStore::shear_force, &BondStore::moment,
                   &BondStore::normal_displacement})
      ASSERT_TRUE(same_bits(with.bonds.*m, without.bonds.*m)) << "step " << step;
    // Soundness of the shortcut itself, bond by bond, on the state just checked.
    for (std::size_t q = 0; q < with.bonds.size(); ++q) {
      const BondStore& b = with.bonds;
      const double sigma_w = grid ? with.pressure[q] : kSigmaW;
      const double fn = b.kn[q] * b.normal_displacement[q];
      ++checks;
      const StrengthFloorScales scales = strength_floor_scales(
          strength_floor(sigma_w, mh, log10_min_rate), material::mohr_coulomb_n_phi(mh));
      if (surely_intact(fn, b.shear_force[q], b.moment[q], b.width[q], b.inv_width[q], scales,
                        b.shear_factor[q], b.rolling_factor[q], envelope_floor_table())) {
        ++shortcuts;
        ASSERT_EQ(exact_failure(with, q, sigma_w), BondBreak::intact) << "bond " << q;
      }
      if (b.broke[q] != BondBreak::intact) {
        ++broken;
        ++modes[static_cast<int>(b.broke[q])];
      }
    }
    with.move_and_remove_broken(grid);
    without.move_and_remove_broken(grid);
  }
  EXPECT_GT(broken, kPairs / 3); // the test does break bonds...
  EXPECT_GT(modes[static_cast<int>(BondBreak::tension)], 0);
  EXPECT_GT(modes[static_cast<int>(BondBreak::compression)], 0);
  EXPECT_GT(modes[static_cast<int>(BondBreak::shear_rolling)], 0);
  if (expect_shortcuts) {
    EXPECT_GT(shortcuts, checks / 2); // ...and takes the shortcut often
  }
}

MhBondParameters study_calibration() { // configs/scenes/undrained_cyclic_mhbs.yaml
  MhBondParameters mh;
  mh.linear_strength.q_ref = 1.5e7;
  mh.rate.sign_fix = true;
  mh.rate.min_rate = 1.0;
  return mh;
}

TEST(StrengthBound, BitwiseSameWithAndWithoutTheShortcutLumped) {
  run_both(study_calibration(), false, true);
}

TEST(StrengthBound, BitwiseSameWithAndWithoutTheShortcutGrid) {
  run_both(study_calibration(), true, true);
}

TEST(StrengthBound, BitwiseSameWithTheDefaultRateLaw) {
  MhBondParameters mh; // xi < 0 at 283 K without the sign fix: the floor is the clamp
  run_both(mh, false, false);
  mh.rate.sign_fix = true; // xi > 0, rate floor 1e-3 %/min
  run_both(mh, true, false);
}

TEST(StrengthBound, FloorIsBelowTheStrengthAtAnyRate) {
  for (const MhBondParameters& mh : {study_calibration(), MhBondParameters{}}) {
    const double log10_min_rate = std::log10(mh.rate.min_rate);
    for (double sigma_w : {1e5, 1e6, 1e7, 3e7})
      for (double rate : {0.0, 1e-6, 1e-3, 1.0, 1e3, 1e6}) {
        const material::StrengthLimits l = material::bond_strength_limits(sigma_w, rate, mh);
        EXPECT_LE(strength_floor(sigma_w, mh, log10_min_rate), l.compression);
      }
  }
}

} // namespace
} // namespace mhdem::contact
