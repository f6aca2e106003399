// ReaderPool bounds SQLite's memory once a peak of concurrent readers is over (issue 8, resident memory
// stable): every connection stays open for reuse, but those returned beyond max_idle release their page
// caches. References: after a peak of 12 readers that each filled a 2 MiB cache, with max_idle 2, at least
// half of the memory the peak took is returned, and later leases reuse the open connections.
#include "storage/reader_pool.h"

#include <gtest/gtest.h>

#include <vector>

#include "temp_db.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;
using testing::open_store;
using testing::TempDir;

TEST(ReaderPool, ConnectionsBeyondMaxIdleReleaseTheirCachesAfterAPeak) {
  TempDir dir;
  auto store = open_store(dir);
  ASSERT_NE(store, nullptr);
  // About 6 MB of run rows, so that a full scan fills a reader's 2 MiB page cache.
  for (int i = 0; i < 200; ++i) {
    RunRecord r = make_run("run-" + std::to_string(i));
    r.spec.assign(32 * 1024, static_cast<char>('a' + i % 26));
    ASSERT_TRUE(store->insert_run(r, nullptr).ok());
  }
  detail::ReaderPool pool(dir.file("t.db"), std::chrono::milliseconds(1000), 2);
  const int64_t before = sqlite_memory_bytes();
  {
    std::vector<detail::ReaderPool::Lease> peak;
    for (int i = 0; i < 12; ++i) {
      peak.push_back(pool.lease());
      peak.back()->exec("SELECT sum(instr(spec, x'00')) FROM runs");  // reads every page: the cache fills
    }
    const int64_t during = sqlite_memory_bytes();
    EXPECT_GT(during - before, 12 * (1 << 20));  // each reader holds more than 1 MiB
    peak.clear();
    EXPECT_EQ(pool.idle_connections(), 12u);  // all kept open
    EXPECT_LT(sqlite_memory_bytes(), before + (during - before) / 2);
  }
  // Reuse: a lease after the peak takes an idle connection instead of opening one.
  {
    auto again = pool.lease();
    EXPECT_EQ(pool.idle_connections(), 11u);
  }
  EXPECT_EQ(pool.idle_connections(), 12u);
}

}  // namespace
}  // namespace fsdyn::storage
