#include "core/thread_team.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>

namespace mhdem {

namespace {
std::atomic<std::int64_t> g_min_disks_per_thread{kDefaultMinDisksPerThread};
}

void set_min_disks_per_thread(std::int64_t disks) {
  g_min_disks_per_thread.store(std::max<std::int64_t>(1, disks), std::memory_order_relaxed);
}

std::int64_t min_disks_per_thread() {
  return g_min_disks_per_thread.load(std::memory_order_relaxed);
}

int thread_team(std::size_t disks, int max_threads, std::int64_t min_disks_per) {
  const std::int64_t by_size =
      static_cast<std::int64_t>(disks) / std::max<std::int64_t>(1, min_disks_per);
  return static_cast<int>(std::clamp<std::int64_t>(by_size, 1, std::max(1, max_threads)));
}

int thread_team(std::size_t disks) {
  return thread_team(disks, omp_get_max_threads(), min_disks_per_thread());
}

} // namespace mhdem
