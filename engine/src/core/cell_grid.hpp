#pragma once
// Cell-list neighbour search: all pairs whose gap is below the skin, and disks near each wall.

#include <array>
#include <cstdint>
#include <vector>

#include "core/particle_set.hpp"
#include "core/walls.hpp"

namespace mhdem {

struct NeighbourPairs {
  std::vector<std::int32_t> i, j; // i < j, sorted by (i, j)
};

// Pairs with |x_i - x_j| - r_i - r_j < skin. Deterministic for any thread count.
NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double skin);

// Disks whose gap to the wall is below the skin, sorted by index.
std::array<std::vector<std::int32_t>, kWallCount>
find_wall_candidates(const ParticleSet& particles, const Walls& walls, double skin);

// Reference for tests: the same pairs by brute force.
NeighbourPairs find_neighbour_pairs_brute_force(const ParticleSet& particles, double skin);

// A permutation that orders disks cell by cell (better memory locality in the force loops).
std::vector<std::int32_t> spatial_order(const ParticleSet& particles);

} // namespace mhdem
