#pragma once
// What one pair or bond applies to its two disks in a step.

namespace mhdem::contact {

// The force on disk i [N] (disk j gets the opposite) and the torques on i and j [N*m]. One
// record per pair (or bond), written by its force pass every step: the gather pass, which adds
// them up per disk, then reads one cache line per entry instead of one per component, and
// picks the torque of its side by index.
struct PairLoad {
  double fx, fy;
  double torque[2]; // [0] on i, [1] on j
};

} // namespace mhdem::contact
