// BondStore::sort_by_pair (bond_store.hpp): activation may add bonds in any order, and the pair
// list lays its bonded pairs out in the store's order, which must be (i, j); sorting moves every
// column with its bond and tells the pair list (version) that the layout is stale.

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "contact/bond_store.hpp"

namespace mhdem::contact {
namespace {

// A value that names bond (a, b) and a column, so a misplaced entry shows which one moved wrong.
double tag(std::int32_t a, std::int32_t b, int column) {
  return 1000.0 * a + 10.0 * b + 0.01 * column;
}

// The store's double columns (all but i, j, load, broke and needs_exact_check).
std::vector<std::vector<double>*> state_columns(BondStore& s) {
  return {&s.kn,
          &s.ks,
          &s.kr,
          &s.width,
          &s.mean_thickness,
          &s.min_thickness,
          &s.area,
          &s.shear_factor,
          &s.rolling_factor,
          &s.inv_width,
          &s.normal_displacement,
          &s.shear_force,
          &s.moment,
          &s.normal_force,
          &s.normal_strain_rate,
          &s.shear_strain_rate,
          &s.fn_damp,
          &s.fs_damp,
          &s.m_damp,
          &s.dashpot_normal,
          &s.dashpot_shear,
          &s.dashpot_rolling};
}

TEST(BondStore, SortByPairMovesEveryColumnWithItsBond) {
  // (i, j) out of order, as a caller other than the neighbour search may add them; add() stores
  // the smaller index as i.
  const std::vector<std::pair<std::int32_t, std::int32_t>> added{{7, 3}, {1, 9}, {1, 2},
                                                                 {4, 5}, {0, 8}, {3, 6}};
  BondStore s;
  for (const auto& [a, b] : added) s.add(a, b, BondConstants{}); // columns tagged below
  for (auto* v :
       {&s.fn_damp, &s.fs_damp, &s.m_damp, &s.dashpot_normal, &s.dashpot_shear, &s.dashpot_rolling})
    v->resize(s.size());
  const auto columns = state_columns(s);
  for (std::size_t q = 0; q < s.size(); ++q) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      (*columns[c])[q] = tag(s.i[q], s.j[q], static_cast<int>(c));
    s.load[q] = PairLoad{tag(s.i[q], s.j[q], 100), tag(s.i[q], s.j[q], 101), {0.0, 0.0}};
    s.broke[q] = static_cast<BondBreak>(q % 2 ? 0 : 1);
    s.needs_exact_check[q] = static_cast<std::int32_t>(s.i[q] * 100 + s.j[q]);
  }
  std::vector<BondBreak> broke_of(100);
  for (std::size_t q = 0; q < s.size(); ++q) broke_of[s.i[q] * 10 + s.j[q]] = s.broke[q];
  const std::uint64_t version = s.version;

  s.sort_by_pair();

  const std::vector<std::pair<std::int32_t, std::int32_t>> sorted{{0, 8}, {1, 2}, {1, 9},
                                                                  {3, 6}, {3, 7}, {4, 5}};
  ASSERT_EQ(s.size(), sorted.size());
  for (std::size_t q = 0; q < s.size(); ++q) {
    EXPECT_EQ(s.i[q], sorted[q].first) << q;
    EXPECT_EQ(s.j[q], sorted[q].second) << q;
    for (std::size_t c = 0; c < columns.size(); ++c)
      EXPECT_EQ((*columns[c])[q], tag(s.i[q], s.j[q], static_cast<int>(c)))
          << "column " << c << " of bond " << q;
    EXPECT_EQ(s.load[q].fx, tag(s.i[q], s.j[q], 100)) << q;
    EXPECT_EQ(s.load[q].fy, tag(s.i[q], s.j[q], 101)) << q;
    EXPECT_EQ(s.broke[q], broke_of[s.i[q] * 10 + s.j[q]]) << q;
    EXPECT_EQ(s.needs_exact_check[q], s.i[q] * 100 + s.j[q]) << q;
  }
  EXPECT_NE(s.version, version) << "the pair list would keep a layout for the old order";

  // Already sorted: nothing moves, and the layout stays valid.
  const std::uint64_t sorted_version = s.version;
  s.sort_by_pair();
  EXPECT_EQ(s.version, sorted_version);
  EXPECT_EQ(s.i[4], 3);
  EXPECT_EQ(s.j[4], 7);
}

} // namespace
} // namespace mhdem::contact
