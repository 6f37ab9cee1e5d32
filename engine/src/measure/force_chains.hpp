#pragma once
// Force chains (physics.md §8, paper Sec. 5.2): one entry per contact carrying force, from the
// contact list of a snapshot.

#include "mhdem/results.hpp"

namespace mhdem::measure {

// Every contact of `s.contacts` with fn != 0, in their order (disk-disk first, then disk-wall):
// the disk centres from `s.particles` (indexed by id), and for a wall contact the contact point on
// the wall (the wall position across, the disk centre along it).
ForceChainSnapshot force_chains(const Snapshot& s);

} // namespace mhdem::measure
