// The dashpot coefficients a bond carries while its disks are apart (physics.md §3): the closed
// form 2 r sqrt(m_eff K), the same bits as the pair constants of the same disks, and kept in step
// with the bonds when bonds are added, broken or restored.

#include <gtest/gtest.h>

#include <cmath>

#include "contact/mh_bond_law.hpp"
#include "contact/pair_forces.hpp"

namespace mhdem::contact {
namespace {

struct ThreeDisks {
  ParticleSet p;
  BondStore bonds;
  ContactParameters params;

  ThreeDisks() {
    p.resize(3);
    p.r = {3.0e-3, 4.5e-3, 3.7e-3};
    p.x = {0.0, 7.5e-3, 15.7e-3};
    p.y = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < 3; ++k) {
      p.id[k] = static_cast<std::int64_t>(k);
      p.set_mass_properties(k, 2650.0, 1.0);
    }
    params.kn = 6e8;
    params.ks = 4e8;
    params.rolling_beta = 0.5;
    params.damping_ratio = 0.1;
    BondConstants k;
    k.kn = k.ks = k.kr = k.width = k.mean_thickness = 1.0; // not read here
    bonds.add(0, 1, k);
    bonds.add(1, 2, k);
  }
};

TEST(BondDashpots, AreTheClosedFormAndThePairConstantsOfTheirDisks) {
  ThreeDisks t;
  ASSERT_FALSE(t.bonds.dashpots_prepared()) << "added bonds must wait for their coefficients";
  prepare_bond_dashpots(t.p, t.bonds, t.params);
  ASSERT_TRUE(t.bonds.dashpots_prepared());
  for (std::size_t q = 0; q < t.bonds.size(); ++q) {
    const std::int32_t i = t.bonds.i[q], j = t.bonds.j[q];
    const double mi = t.p.mass[i], mj = t.p.mass[j];
    const double meff = mi * mj / (mi + mj);
    const double rbar = 2.0 * t.p.r[i] * t.p.r[j] / (t.p.r[i] + t.p.r[j]);
    const double beta_r = t.params.rolling_beta * rbar;
    const double cn = 2.0 * t.params.damping_ratio * std::sqrt(meff * t.params.kn);
    // Closed form of physics.md §3, evaluated in another order: equal to a few ulps (4e-16
    // relative per operation, about five operations).
    EXPECT_NEAR(t.bonds.dashpot_normal[q], cn, 2e-15 * cn);
    EXPECT_NEAR(t.bonds.dashpot_shear[q],
                2.0 * t.params.damping_ratio * std::sqrt(meff * t.params.ks), 2e-15 * cn);
    EXPECT_NEAR(t.bonds.dashpot_rolling[q], beta_r * beta_r * cn / 12.0,
                2e-15 * beta_r * beta_r * cn / 12.0);
    // The pair kernel's constants of the same disks, bit for bit: the bond's dashpots while the
    // disks are apart continue the particle kernel's while they overlap without a jump.
    const ContactStore::Constants c = pair_constants(t.p, i, j, t.params);
    EXPECT_EQ(t.bonds.dashpot_normal[q], c.cn);
    EXPECT_EQ(t.bonds.dashpot_shear[q], c.cs);
    EXPECT_EQ(t.bonds.dashpot_rolling[q], c.cm);
  }
}

TEST(BondDashpots, FollowTheirBondsThroughBreaksAndAreRedoneAfterAddsAndRestores) {
  ThreeDisks t;
  prepare_bond_dashpots(t.p, t.bonds, t.params);
  const double second = t.bonds.dashpot_normal[1];
  ASSERT_NE(second, t.bonds.dashpot_normal[0]); // unequal disks: a misplaced value shows
  t.bonds.broke[0] = BondBreak::tension;
  ASSERT_EQ(t.bonds.remove_broken(), 1u);
  ASSERT_TRUE(t.bonds.dashpots_prepared());
  EXPECT_EQ(t.bonds.dashpot_normal[0], second); // bond (1, 2) moved to slot 0 with its value
  t.bonds.add(0, 2, BondConstants{});
  EXPECT_FALSE(t.bonds.dashpots_prepared());
  prepare_bond_dashpots(t.p, t.bonds, t.params);
  EXPECT_TRUE(t.bonds.dashpots_prepared());
  t.bonds.derive(); // as after a checkpoint restore
  EXPECT_FALSE(t.bonds.dashpots_prepared());
}

} // namespace
} // namespace mhdem::contact
