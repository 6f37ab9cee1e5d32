// The pair list's layout (contact_store.hpp): the bonded pairs first, in bond order, then the
// others in (i, j) order; a rebuild or a new layout keeps each pair's history, whichever run it
// moves to.

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "contact/contact_store.hpp"

namespace mhdem::contact {
namespace {

using Pairs = std::vector<std::pair<std::int32_t, std::int32_t>>;

Pairs layout(const ContactStore& c) {
  Pairs out;
  for (std::size_t q = 0; q < c.size(); ++q) out.emplace_back(c.i[q], c.j[q]);
  return out;
}

// A history value that names its pair, to follow it through the layouts.
double tag(std::int32_t i, std::int32_t j) {
  return 100.0 * i + j;
}

void tag_history(ContactStore& c) {
  for (std::size_t q = 0; q < c.size(); ++q) {
    c.history.shear_force[q] = tag(c.i[q], c.j[q]);
    c.history.rolling_moment[q] = -tag(c.i[q], c.j[q]);
    c.history.delta_max[q] = 1e-6 * tag(c.i[q], c.j[q]);
    c.history.bond_broken[q] = c.i[q] % 2;
  }
}

void expect_tagged(const ContactStore& c) {
  for (std::size_t q = 0; q < c.size(); ++q) {
    EXPECT_EQ(c.history.shear_force[q], tag(c.i[q], c.j[q])) << "slot " << q;
    EXPECT_EQ(c.history.rolling_moment[q], -tag(c.i[q], c.j[q])) << "slot " << q;
    EXPECT_EQ(c.history.delta_max[q], 1e-6 * tag(c.i[q], c.j[q])) << "slot " << q;
    EXPECT_EQ(c.history.bond_broken[q], c.i[q] % 2) << "slot " << q;
    EXPECT_EQ(c.find(c.i[q], c.j[q]), static_cast<std::int64_t>(q));
  }
}

// Each particle's pair index lists exactly the slots that touch it, in increasing slot order.
void expect_particle_index(const ContactStore& c, std::size_t particles) {
  for (std::size_t m = 0; m < particles; ++m) {
    std::vector<std::int32_t> expected, listed;
    for (std::size_t q = 0; q < c.size(); ++q) {
      if (c.i[q] == static_cast<std::int32_t>(m))
        expected.push_back(static_cast<std::int32_t>(2 * q));
      if (c.j[q] == static_cast<std::int32_t>(m))
        expected.push_back(static_cast<std::int32_t>(2 * q + 1));
    }
    for (std::int32_t e = c.pairs_of_particle_offset[m]; e < c.pairs_of_particle_offset[m + 1]; ++e)
      listed.push_back(c.pairs_of_particle[e]);
    EXPECT_EQ(listed, expected) << "particle " << m;
  }
}

TEST(ContactStore, BondedPairsComeFirstInBondOrderThenTheOthersSorted) {
  ContactStore c;
  // Bond (5, 6) is beyond the neighbour search's reach: still in the list.
  c.rebuild({0, 0, 1, 2, 3}, {1, 2, 2, 3, 4}, 7, {0, 3, 5}, {2, 4, 6});
  EXPECT_EQ(c.bonded_count, 3u);
  EXPECT_EQ(layout(c), (Pairs{{0, 2}, {3, 4}, {5, 6}, {0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(c.find(0, 3), -1);
  EXPECT_EQ(c.find(4, 5), -1);
  EXPECT_EQ(c.slots_in_pair_order(), (std::vector<std::int32_t>{3, 0, 4, 5, 1, 2}));
  expect_particle_index(c, 7);
  // The bonds' order is the bonded run's: bonds out of (i, j) order are a programming error.
  EXPECT_THROW(c.rebuild({0}, {1}, 7, {3, 0}, {4, 2}), std::logic_error);
}

TEST(ContactStore, EveryPairKeepsItsHistoryWhenBondsBreakAndAtRebuilds) {
  ContactStore c;
  c.rebuild({0, 0, 1, 2, 3}, {1, 2, 2, 3, 4}, 7, {0, 3, 5}, {2, 4, 6});
  tag_history(c);
  // Bond (0, 2) broke: its pair joins the others, in its place by (i, j).
  c.lay_out_bonds({3, 5}, {4, 6}, 7);
  EXPECT_EQ(c.bonded_count, 2u);
  EXPECT_EQ(layout(c), (Pairs{{3, 4}, {5, 6}, {0, 1}, {0, 2}, {1, 2}, {2, 3}}));
  expect_tagged(c);
  expect_particle_index(c, 7);
  // A neighbour rebuild: (1, 2) is gone, (2, 4) is new (no history), (5, 6) stays as a bond.
  c.rebuild({0, 0, 2, 2, 3}, {1, 2, 3, 4, 4}, 7, {3, 5}, {4, 6});
  EXPECT_EQ(layout(c), (Pairs{{3, 4}, {5, 6}, {0, 1}, {0, 2}, {2, 3}, {2, 4}}));
  const auto fresh = static_cast<std::size_t>(c.find(2, 4));
  EXPECT_EQ(c.history.shear_force[fresh], 0.0);
  c.history.shear_force[fresh] = tag(2, 4);
  c.history.rolling_moment[fresh] = -tag(2, 4);
  c.history.delta_max[fresh] = 1e-6 * tag(2, 4);
  expect_tagged(c);
  // No bonds left: one sorted run, as in a scene without bonds.
  c.lay_out_bonds({}, {}, 7);
  EXPECT_EQ(c.bonded_count, 0u);
  EXPECT_EQ(layout(c), (Pairs{{0, 1}, {0, 2}, {2, 3}, {2, 4}, {3, 4}, {5, 6}}));
  expect_tagged(c);
  expect_particle_index(c, 7);
}

} // namespace
} // namespace mhdem::contact
