#pragma once
// Love–Weber average stress of the disks in the wall box (physics.md §8), compression +:
// sigma = -(1/A) sum over disks p, contacts c of f_c (x) (x_c - x_p), which for a disk pair is
// F_n d n(x)n + ..., and for a wall contact f (x) r e. Wall contacts are included, so at
// equilibrium it equals the wall stress.

#include <array>

namespace mhdem {
class Simulation;
}

namespace mhdem::measure {

struct StressTensor {
  double xx = 0, yy = 0, xy = 0; // [Pa]
};

StressTensor contact_stress(const Simulation& sim);

} // namespace mhdem::measure
