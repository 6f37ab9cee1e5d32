#include <gtest/gtest.h>

#include <random>

#include "core/cell_grid.hpp"

namespace mhdem {
namespace {

ParticleSet random_disks(int n, double r_min, double ratio, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet p;
  p.resize(static_cast<std::size_t>(n));
  const double r_mean = 0.5 * r_min * (1.0 + ratio);
  const double side = std::sqrt(n * 3.14159 * r_mean * r_mean / 0.7); // dense-ish, overlaps allowed
  for (int k = 0; k < n; ++k) {
    p.x[k] = side * u(rng);
    p.y[k] = 0.5 * side * u(rng);
    p.r[k] = r_min * (1.0 + (ratio - 1.0) * u(rng));
  }
  return p;
}

class NeighbourSearch : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(NeighbourSearch, SameAsBruteForce) {
  const auto [n, ratio] = GetParam();
  const ParticleSet p = random_disks(n, 1e-3, ratio, 7u + static_cast<unsigned>(n));
  const double skin = 0.3e-3;
  const NeighbourPairs fast = find_neighbour_pairs(p, skin);
  const NeighbourPairs slow = find_neighbour_pairs_brute_force(p, skin);
  ASSERT_GT(slow.i.size(), static_cast<std::size_t>(n)); // a real test: many pairs
  EXPECT_EQ(fast.i, slow.i);
  EXPECT_EQ(fast.j, slow.j);
}

INSTANTIATE_TEST_SUITE_P(RandomPackings, NeighbourSearch,
                         ::testing::Combine(::testing::Values(1000, 4000, 10000),
                                            ::testing::Values(1.0, 2.0, 5.0)));

TEST(WallCandidates, DisksWithinSkinOfEachWall) {
  ParticleSet p;
  p.resize(3);
  p.r = {1.0, 1.0, 1.0};
  p.x = {1.05, 5.0, 8.95};
  p.y = {5.0, 1.2, 5.0};
  Walls w;
  w.position = {0.0, 10.0, 0.0, 10.0};
  const auto c = find_wall_candidates(p, w, 0.1);
  EXPECT_EQ(c[kLeft], std::vector<std::int32_t>{0});
  EXPECT_EQ(c[kRight], std::vector<std::int32_t>{2});
  EXPECT_TRUE(c[kBottom].empty()); // gap 0.2 > skin 0.1
  EXPECT_TRUE(c[kTop].empty());
}

} // namespace
} // namespace mhdem
