#pragma once
#include <cstddef>
#include <vector>

namespace mhdem {

// Disks before the run starts: centres and radii [m], from a generator, a CSV file or a snapshot.
struct InitialParticles {
  std::vector<double> x, y, r;
  std::vector<double> vx, vy, omega; // empty = at rest
  std::size_t size() const { return r.size(); }
};

} // namespace mhdem
