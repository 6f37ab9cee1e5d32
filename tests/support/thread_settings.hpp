#pragma once
// The process's thread settings (the OpenMP bound, core/thread_team's disks per thread) saved
// and restored around a test that changes them, so that no later test in the same process
// inherits them.

#include <cstdint>

#include <omp.h>

#include "core/thread_team.hpp"

namespace mhdem::test {

class SavedThreadSettings {
public:
  SavedThreadSettings()
      : max_threads_(omp_get_max_threads())
      , min_disks_per_thread_(min_disks_per_thread()) {}
  ~SavedThreadSettings() {
    omp_set_num_threads(max_threads_);
    set_min_disks_per_thread(min_disks_per_thread_);
  }
  SavedThreadSettings(const SavedThreadSettings&) = delete;
  SavedThreadSettings& operator=(const SavedThreadSettings&) = delete;

private:
  int max_threads_;
  std::int64_t min_disks_per_thread_;
};

} // namespace mhdem::test
