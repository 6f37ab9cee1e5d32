#pragma once
// The default of `mhdem run/bench --min-disks-per-thread`: public, because the run's provenance
// records it (results.hpp) and the engine's thread team applies it (core/thread_team.hpp).

#include <cstdint>

namespace mhdem {

// Below ~2400 disks a second thread loses to the barriers (docs/performance.md, round 9).
inline constexpr std::int64_t kDefaultMinDisksPerThread = 1500;

} // namespace mhdem
