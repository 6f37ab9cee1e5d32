#pragma once
// The pore pressure acting on the outermost disks (paper Eqs. 18–19, physics.md §6.6): the
// fluid pushes the chain of disks along each wall towards the wall, so the walls carry the total
// stress and sigma' = sigma - p.

#include <array>
#include <cstdint>
#include <vector>

#include "contact/contact_store.hpp"
#include "core/particle_set.hpp"
#include "core/walls.hpp"

namespace mhdem {
struct CheckpointAccess; // sim/checkpoint_state.hpp: saves and restores the private state
}

namespace mhdem::fluid {

class BoundaryPressure {
public:
  // Boundary chain of a wall: disks whose gap to the wall is <= gap_fraction x mean diameter.
  explicit BoundaryPressure(double gap_fraction = 0.05)
      : gap_fraction_(gap_fraction) {}

  // Finds the chains (call after the wall candidates change, or every coupling step).
  void find_chains(const ParticleSet& p, const Walls& walls,
                   const std::array<contact::WallContacts, kWallCount>& candidates,
                   double mean_diameter);

  // Adds the force p L_z l_k towards the wall to each chain disk k. l_k is its tributary length
  // along the wall: half the spacing to each chain neighbour, the end disks reaching to the
  // corners, so the chain of a wall of length L takes exactly p L L_z [ASSUMPTION, §6.6 option:
  // the paper's (r_A + r_B) sharing totals p L L_z only for a chain of touching disks]. `pressure`
  // gives p per wall (the adjacent cell in grid mode, the sample pressure in lumped mode).
  template <typename PressureAt>
  void apply(ParticleSet& p, const Walls& walls, double lz, PressureAt&& pressure_at) const {
    for (int w = 0; w < kWallCount; ++w) {
      const Chain& c = chains_[w];
      for (std::size_t k = 0; k < c.particle.size(); ++k) {
        const std::int32_t i = c.particle[k];
        const double force = pressure_at(w, i) * lz * c.length[k];
        const double towards_wall = -kWallInwardSign[w];
        if (kWallIsVertical[w])
          p.fx[i] += towards_wall * force;
        else
          p.fy[i] += towards_wall * force;
      }
    }
    (void)walls;
  }

  std::size_t chain_size(int wall) const { return chains_[wall].particle.size(); }
  const std::vector<std::int32_t>& chain(int wall) const { return chains_[wall].particle; }
  const std::vector<double>& tributary_length(int wall) const { return chains_[wall].length; }

private:
  friend struct ::mhdem::CheckpointAccess;
  struct Chain {
    std::vector<std::int32_t> particle; // sorted along the wall
    std::vector<double> length;         // tributary length [m]
  };
  double gap_fraction_;
  std::array<Chain, kWallCount> chains_;
  std::vector<std::pair<double, std::int32_t>> scratch_;
};

} // namespace mhdem::fluid
