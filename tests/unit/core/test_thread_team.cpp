// The team size of the step's loops: --threads is the bound, one thread per
// min_disks_per_thread disks at most, never fewer than one.

#include <gtest/gtest.h>
#include <omp.h>

#include "core/thread_team.hpp"
#include "support/thread_settings.hpp"

namespace mhdem {
namespace {

TEST(ThreadTeam, OneThreadPerMinDisksUpToTheBound) {
  // The paper specimen's UCM stacks (1200 ... 6000 disks) at the default 1500 disks a thread.
  EXPECT_EQ(thread_team(1200, 2, 1500), 1);
  EXPECT_EQ(thread_team(2999, 2, 1500), 1);
  EXPECT_EQ(thread_team(3000, 2, 1500), 2);
  EXPECT_EQ(thread_team(6000, 2, 1500), 2);
  EXPECT_EQ(thread_team(6000, 8, 1500), 4);
  EXPECT_EQ(thread_team(600000, 8, 1500), 8);
}

TEST(ThreadTeam, NeverBelowOneThread) {
  EXPECT_EQ(thread_team(0, 2, 1500), 1);
  EXPECT_EQ(thread_team(10, 0, 1500), 1);
  EXPECT_EQ(thread_team(10, 2, 0), 2); // a non-positive minimum counts as 1 disk a thread
}

TEST(ThreadTeam, FollowsTheOpenMpBoundAndTheProcessSetting) {
  const test::SavedThreadSettings saved;
  omp_set_num_threads(2);
  set_min_disks_per_thread(1);
  EXPECT_EQ(thread_team(400), 2);
  set_min_disks_per_thread(300);
  EXPECT_EQ(thread_team(400), 1);
  set_min_disks_per_thread(0); // clamped to 1
  EXPECT_EQ(min_disks_per_thread(), 1);
  omp_set_num_threads(1);
  EXPECT_EQ(thread_team(600000), 1);
}

} // namespace
} // namespace mhdem
