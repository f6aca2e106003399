// ReaderPool keeps at most max_idle connections once a peak of concurrent
// readers is over (issue 8, resident memory stable): the connections beyond the
// bound are closed, and SQLite's memory falls back with them. References: the
// idle count equals the bound; sqlite_memory_bytes after the peak is below its
// value during it.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "storage/reader_pool.h"
#include "temp_db.h"

namespace fsdyn::storage {
namespace {

using testing::open_store;
using testing::TempDir;

TEST(ReaderPool, KeepsAtMostMaxIdleConnectionsAfterAPeak) {
  TempDir dir;
  auto store = open_store(dir); // creates the schema the readers open
  ASSERT_NE(store, nullptr);
  detail::ReaderPool pool(dir.file("t.db"), std::chrono::milliseconds(1000), 2);
  const int64_t before = sqlite_memory_bytes();
  {
    std::vector<detail::ReaderPool::Lease> peak;
    for (int i = 0; i < 12; ++i) {
      peak.push_back(pool.lease());
      peak.back()->exec("SELECT count(*) FROM runs"); // reads the schema: each
                                                      // connection holds memory
    }
    EXPECT_EQ(pool.idle_connections(), 0u);
    const int64_t during = sqlite_memory_bytes();
    EXPECT_GT(during, before);
    peak.clear();
    EXPECT_EQ(pool.idle_connections(), 2u);
    // Ten of twelve connections closed: at least half of the memory they took
    // is returned.
    EXPECT_LT(sqlite_memory_bytes(), before + (during - before) / 2);
  }
  // Reuse: a lease after the peak takes an idle connection instead of opening
  // one.
  {
    auto again = pool.lease();
    EXPECT_EQ(pool.idle_connections(), 1u);
  }
  EXPECT_EQ(pool.idle_connections(), 2u);
}

} // namespace
} // namespace fsdyn::storage
