#pragma once
// How many OpenMP threads the step's loops use. `--threads N` (omp_set_num_threads) is the upper
// bound; a system too small to keep N threads busy gets fewer, because every parallel loop ends
// at a barrier, and on a small system a step (~30 us at 1200 disks) is shorter than what the
// barriers and the cache lines moving between the threads cost (the paper specimen's UCM stacks:
// 1200 disks 34.4e3 steps/s on one thread, 22.5e3 on two; 2400 even; 3600 1.2x faster on two;
// docs/performance.md, round 9). The team size changes nothing in the results: every
// reduction is summed in a thread-independent order.

#include <cstddef>
#include <cstdint>

#include "mhdem/thread_defaults.hpp"

namespace mhdem {

// Disks each thread needs at least (>= 1). Process-wide, like the OpenMP thread count it limits;
// set once by `mhdem run/bench --min-disks-per-thread` or by a test before the run.
void set_min_disks_per_thread(std::int64_t disks);
std::int64_t min_disks_per_thread();

// min(max_threads, disks / min_disks_per), at least 1.
int thread_team(std::size_t disks, int max_threads, std::int64_t min_disks_per);

// The team for loops over `disks` disks under the current OpenMP bound (omp_get_max_threads()).
int thread_team(std::size_t disks);

} // namespace mhdem
