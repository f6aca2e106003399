// Crash safety (docs/reference/service-conventions.md 3.4: WAL transactions are durable across application crashes whatever
// the synchronous setting): a child process writes results continuously and is SIGKILLed at an arbitrary
// moment; the database must then pass PRAGMA integrity_check, and every committed chunk must be readable,
// numbered 1..last_seq without gaps, hold exactly the values the child computed, and agree with the channel
// sample counts. The killed run is found RUNNING and requeued.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "storage/store.h"
#include "temp_db.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;
using testing::TempDir;

constexpr int kChannels = 4;
double value_of(int channel, int64_t row) { return static_cast<double>(row) * (channel + 1) + 0.25; }

[[noreturn]] void child_writes_forever(const std::string& path) {
  StoreOptions o;
  o.chunk_samples = 256;
  o.flush_interval = std::chrono::milliseconds(10);
  Status st;
  auto store = Store::open(path, o, &st);
  if (!store) _exit(2);
  if (!store->insert_run(make_run("crash"), nullptr).ok() || !store->claim_next_run()) _exit(3);
  std::vector<ChannelRecord> channels;
  for (int c = 0; c < kChannels; ++c) channels.push_back({std::string("c").append(std::to_string(c)), "", "", 0});
  auto w = store->begin_results("crash", channels);
  if (!w) _exit(4);
  const auto stop = std::chrono::steady_clock::now() + std::chrono::seconds(30);  // never outlive the test
  double row[kChannels];
  for (int64_t i = 0; std::chrono::steady_clock::now() < stop; ++i) {
    for (int c = 0; c < kChannels; ++c) row[c] = value_of(c, i);
    w->append_row(static_cast<double>(i), row, kChannels);
    if (i % 1000 == 0) {
      store->update_progress("crash", {double(i), 0.5, i, -1, 0});
      store->insert_run(make_run(std::string("side").append(std::to_string(i))), nullptr);  // other writes interleaved
    }
  }
  _exit(0);
}

int64_t committed_chunks(const std::string& path) {
  sqlite3* db = nullptr;
  int64_t n = 0;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 1000);
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM chunks", -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      n = sqlite3_column_int64(s, 0);
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return n;
}

TEST(StoreCrash, SigkilledWriterLeavesAnIntactReadableDatabase) {
  // Kill at different moments: early (few chunks), mid-stream, and with a larger backlog.
  for (int64_t kill_after : {40, 400, 1600}) {
    TempDir dir;
    const std::string path = dir.file("crash.db");
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) child_writes_forever(path);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (committed_chunks(path) < kill_after && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after % 7));  // land anywhere in a commit
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int wstatus = 0;
    ASSERT_EQ(waitpid(pid, &wstatus, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(wstatus)) << "child exited early with " << WEXITSTATUS(wstatus);

    Status st;
    StoreOptions full;
    full.open_check = StoreOptions::OpenCheck::kFull;
    auto store = Store::open(path, full, &st);
    ASSERT_TRUE(store) << st.message;
    EXPECT_EQ(store->integrity_check(), "ok");
    auto run = store->get_run("crash");
    ASSERT_TRUE(run);
    EXPECT_EQ(run->state, RunState::kRunning);
    EXPECT_GE(run->last_seq, kill_after);
    auto chunks = store->read_chunks("crash", 0, {}, int64_t{1} << 40);
    ASSERT_EQ(static_cast<int64_t>(chunks.size()), run->last_seq);
    std::vector<int64_t> samples(kChannels, 0);
    int64_t bad = 0;
    for (size_t k = 0; k < chunks.size(); ++k) {
      const Chunk& c = chunks[k];
      if (c.seq != static_cast<int64_t>(k) + 1) ++bad;
      if (c.t.empty() || c.t.size() != c.v.size()) ++bad;
      for (size_t i = 0; i < c.t.size(); ++i) {
        // Rows arrive in order: this channel's next row is the count stored so far.
        if (c.t[i] != static_cast<double>(samples[static_cast<size_t>(c.channel_index)] + static_cast<int64_t>(i))) ++bad;
        if (c.v[i] != value_of(c.channel_index, static_cast<int64_t>(c.t[i]))) ++bad;
      }
      samples[static_cast<size_t>(c.channel_index)] += static_cast<int64_t>(c.t.size());
    }
    EXPECT_EQ(bad, 0) << "kill_after " << kill_after;
    auto channels = store->channels("crash");
    ASSERT_EQ(channels.size(), static_cast<size_t>(kChannels));
    for (int c = 0; c < kChannels; ++c) {
      EXPECT_EQ(channels[static_cast<size_t>(c)].samples, samples[static_cast<size_t>(c)]);
      EXPECT_EQ(samples[static_cast<size_t>(c)], samples[0]);  // a row's chunks commit together
    }
    EXPECT_EQ(store->requeue_interrupted_runs(), std::vector<std::string>{"crash"});
  }
}

}  // namespace
}  // namespace fsdyn::storage
