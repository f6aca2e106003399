// Thread policy of the sloshing solver (solvers/slosh/thread_policy.h; docs/slosh.md, Threads): the count
// rule (automatic by grid size, capped by the idle cores so an over-subscribed machine falls back to one
// thread).
#include <gtest/gtest.h>

#include "solvers/slosh/thread_policy.h"

namespace fsdyn::slosh {
namespace {

TEST(ThreadPolicy, AutomaticCountFollowsTheGridSize) {
  EXPECT_EQ(choose_thread_count(0, kAutoThreadsCells - 1, 2, 0.0, 0), 1);
  EXPECT_EQ(choose_thread_count(0, kAutoThreadsCells, 2, 0.0, 0), 2);
  EXPECT_EQ(choose_thread_count(0, kAutoThreadsCells, 8, 0.0, 0), 8);
}

TEST(ThreadPolicy, RequestIsCappedByCoresAndLoad) {
  EXPECT_EQ(choose_thread_count(2, 1000, 2, 0.0, 0), 2);   // quiet machine: as asked
  EXPECT_EQ(choose_thread_count(8, 1000, 2, 0.0, 0), 2);   // never more than the cores
  EXPECT_EQ(choose_thread_count(2, 1000, 2, 6.0, 0), 1);   // over-subscribed (load 6 on 2 cores): one thread
  EXPECT_EQ(choose_thread_count(2, 1000, 2, 1.0, 0), 1);   // one core busy elsewhere
  EXPECT_EQ(choose_thread_count(2, 1000, 2, 2.1, 2), 2);   // the load is this run's own two threads
  EXPECT_EQ(choose_thread_count(4, 1000, 8, 5.0, 1), 4);   // 4 of 8 cores idle
  EXPECT_EQ(choose_thread_count(1, 1000, 2, 0.0, 0), 1);
}

}  // namespace
}  // namespace fsdyn::slosh
