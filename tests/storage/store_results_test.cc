// Time histories: RunWriter chunking, seq numbering, read_chunks (streaming reads), read_series (time-range
// reads with trimmed edge chunks), flush on interval and at finish, retired writers, wait_for_change.
// Reference for every read: the samples the test wrote, filtered independently in the test (brute force).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;
using Clock = std::chrono::steady_clock;

double value_of(int channel, int64_t row) { return channel * 1000.0 + std::sin(0.01 * static_cast<double>(row)); }

class StoreResults : public testing::BackendTest {
 protected:
  void SetUp() override {
    StoreOptions o;
    o.chunk_samples = 100;
    o.first_chunk_samples = 0;  // exact 100-row chunks; the short first chunk has its own test
    store_ = open_store(o);
    ASSERT_TRUE(store_->insert_run(make_run("r"), nullptr).ok());
    ASSERT_TRUE(store_->claim_next_run());
  }
  std::unique_ptr<RunWriter> begin(int channels) {
    std::vector<ChannelRecord> decl;
    for (int c = 0; c < channels; ++c) decl.push_back({"ch" + std::to_string(c), "m", "channel", 0});
    Status st;
    auto w = store_->begin_results("r", decl, &st);
    EXPECT_TRUE(st.ok()) << st.message;
    return w;
  }
  // Appends rows [from, to) with t = time(row).
  void write(RunWriter& w, int channels, int64_t from, int64_t to, double (*time)(int64_t)) {
    std::vector<double> row(static_cast<size_t>(channels));
    for (int64_t i = from; i < to; ++i) {
      for (int c = 0; c < channels; ++c) row[static_cast<size_t>(c)] = value_of(c, i);
      w.append_row(time(i), row.data(), channels);
    }
  }
  static double linear(int64_t i) { return 0.01 * static_cast<double>(i); }
  // Three samples per time value: repeated times across chunk boundaries.
  static double stepped(int64_t i) { return 0.1 * static_cast<double>(i / 3); }

  std::unique_ptr<Store> store_;
};

TEST_P(StoreResults, RowsAreCutIntoChunksWithIncreasingSeq) {
  auto w = begin(3);
  write(*w, 3, 0, 250, linear);
  EXPECT_EQ(w->samples_written(), 750);
  w->flush(true);
  auto chunks = store_->read_chunks("r", 0, {}, 1 << 20);
  ASSERT_EQ(chunks.size(), 9u);  // rows 0-99, 100-199, 200-249, x 3 channels
  int64_t row0 = 0;
  for (size_t k = 0; k < chunks.size(); ++k) {
    const Chunk& c = chunks[k];
    EXPECT_EQ(c.seq, static_cast<int64_t>(k) + 1);
    EXPECT_EQ(c.channel_index, static_cast<int>(k % 3));
    const size_t n = k < 6 ? 100 : 50;
    ASSERT_EQ(c.t.size(), n);
    ASSERT_EQ(c.v.size(), n);
    for (size_t i = 0; i < n; ++i) {
      EXPECT_EQ(c.t[i], linear(row0 + static_cast<int64_t>(i)));
      EXPECT_EQ(c.v[i], value_of(c.channel_index, row0 + static_cast<int64_t>(i)));
    }
    if (k % 3 == 2) row0 += static_cast<int64_t>(n);
  }
  EXPECT_EQ(store_->get_run("r")->last_seq, 9);
  auto channels = store_->channels("r");
  ASSERT_EQ(channels.size(), 3u);
  EXPECT_EQ(channels[1].name, "ch1");
  EXPECT_EQ(channels[1].unit, "m");
  EXPECT_EQ(channels[1].description, "channel");
  for (const auto& ch : channels) EXPECT_EQ(ch.samples, 250);
}

TEST_P(StoreResults, ReadChunksHonoursAfterSeqFilterAndSampleBudget) {
  auto w = begin(3);
  write(*w, 3, 0, 250, linear);
  w->flush(true);
  auto after = store_->read_chunks("r", 3, {}, 1 << 20);
  ASSERT_EQ(after.size(), 6u);
  EXPECT_EQ(after.front().seq, 4);
  auto only2 = store_->read_chunks("r", 0, {2}, 1 << 20);
  ASSERT_EQ(only2.size(), 3u);
  for (const auto& c : only2) EXPECT_EQ(c.channel_index, 2);
  EXPECT_EQ(only2[2].seq, 9);
  auto budget = store_->read_chunks("r", 0, {}, 250);  // 100 + 100, a third would exceed 250
  EXPECT_EQ(budget.size(), 2u);
  auto tiny = store_->read_chunks("r", 0, {}, 0);  // at least one chunk
  EXPECT_EQ(tiny.size(), 1u);
  EXPECT_TRUE(store_->read_chunks("r", 9, {}, 1000).empty());
  EXPECT_TRUE(store_->read_chunks("unknown", 0, {}, 1000).empty());
  EXPECT_TRUE(store_->read_chunks("r", 0, {7, -1}, 1000).empty());  // no such channels
}

void expect_series_matches(Store& store, int channel, double t0, double t1, int64_t rows, double (*time)(int64_t)) {
  std::vector<double> t, v;
  Status st = store.read_series("r", channel, t0, t1, &t, &v);
  ASSERT_TRUE(st.ok()) << st.message;
  std::vector<double> et, ev;
  for (int64_t i = 0; i < rows; ++i) {
    if (time(i) >= t0 && time(i) <= t1) {
      et.push_back(time(i));
      ev.push_back(value_of(channel, i));
    }
  }
  EXPECT_EQ(t, et) << "window [" << t0 << ", " << t1 << "]";
  EXPECT_EQ(v, ev) << "window [" << t0 << ", " << t1 << "]";
}

TEST_P(StoreResults, ReadSeriesEqualsBruteForceOverRandomWindows) {
  auto w = begin(2);
  write(*w, 2, 0, 1234, linear);
  w->flush(true);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 13.0);
  for (int k = 0; k < 200; ++k) {
    double a = u(rng), b = u(rng);
    expect_series_matches(*store_, k % 2, std::min(a, b), std::max(a, b), 1234, linear);
  }
  // Exact chunk boundaries (chunk 2 starts at t = 1.00) and the whole range.
  expect_series_matches(*store_, 0, 0.99, 1.00, 1234, linear);
  expect_series_matches(*store_, 0, 1.00, 1.00, 1234, linear);
  expect_series_matches(*store_, 1, -INFINITY, INFINITY, 1234, linear);
}

TEST_P(StoreResults, ReadSeriesKeepsRepeatedTimesAcrossChunkBoundaries) {
  auto w = begin(1);
  write(*w, 1, 0, 1000, stepped);  // t = 0.1 * floor(i / 3): rows 99 and 100 share t = 3.3
  w->flush(true);
  for (double t0 : {3.3, 3.2, 6.6, 0.0}) expect_series_matches(*store_, 0, t0, t0 + 0.15, 1000, stepped);
  expect_series_matches(*store_, 0, 3.3, 3.3, 1000, stepped);
}

TEST_P(StoreResults, ReadSeriesErrorsNameTheProblem) {
  auto w = begin(1);
  write(*w, 1, 0, 10, linear);
  w->flush(true);
  std::vector<double> t, v;
  EXPECT_EQ(store_->read_series("zz", 0, 0, 1, &t, &v).code, Status::Code::kNotFound);
  Status st = store_->read_series("r", 3, 0, 1, &t, &v);
  EXPECT_EQ(st.code, Status::Code::kNotFound);
  EXPECT_NE(st.message.find("channel index 3"), std::string::npos);
  EXPECT_EQ(store_->read_series("r", 0, 2, 1, &t, &v).code, Status::Code::kInvalidArgument);
  EXPECT_EQ(store_->read_series("r", 0, NAN, 1, &t, &v).code, Status::Code::kInvalidArgument);
}

TEST_P(StoreResults, FirstRowIsCommittedAtOnceThenPartialChunksAfterFlushInterval) {
  StoreOptions o;  // defaults: first_chunk_samples = 1, chunk_samples = 8192
  o.flush_interval = std::chrono::milliseconds(300);
  auto store = open_store(o);
  ASSERT_TRUE(store->insert_run(make_run("live"), nullptr).ok());
  ASSERT_TRUE(store->claim_next_run());
  auto w = store->begin_results("live", {{"x", "", "", 0}});
  const double v = 4.0;
  w->append_row(0.0, &v, 1);  // the first row is a chunk of its own, committed without any flush
  EXPECT_EQ(store->wait_for_change("live", 0, Clock::now() + std::chrono::seconds(5)), 1);
  // The next rows are far below chunk_samples: only the flush interval commits them, and not before it.
  const auto start = Clock::now();
  for (int i = 1; i <= 3; ++i) w->append_row(0.1 * i, &v, 1);
  int64_t seq = store->wait_for_change("live", 1, start + std::chrono::seconds(5));
  const double waited = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(seq, 2);
  EXPECT_GE(waited, 0.3);  // flush_interval: the rows were held for batching
  auto chunks = store->read_chunks("live", 0, {}, 100);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].t, std::vector<double>{0.0});
  EXPECT_EQ(chunks[1].t, (std::vector<double>{0.1, 0.2, 0.30000000000000004}));
}

TEST_P(StoreResults, FinishRunCommitsTheOpenWritersSamplesFirst) {
  auto w = begin(2);
  write(*w, 2, 0, 130, linear);  // one full chunk per channel + 30 rows pending
  ASSERT_TRUE(store_->finish_run("r", RunState::kSucceeded, {}, "").ok());
  for (const auto& ch : store_->channels("r")) EXPECT_EQ(ch.samples, 130);
  EXPECT_EQ(store_->get_run("r")->last_seq, 4);
  // Samples after the end are dropped, not stored against a finished run.
  write(*w, 2, 130, 140, linear);
  w->flush(true);
  EXPECT_EQ(store_->get_run("r")->last_seq, 4);
}

TEST_P(StoreResults, DroppingTheWriterFlushesIt) {
  {
    auto w = begin(1);
    write(*w, 1, 0, 5, linear);
  }
  EXPECT_EQ(store_->channels("r")[0].samples, 5);
}

TEST_P(StoreResults, RowsWithTooFewOrTooManyValues) {
  auto w = begin(2);
  const double vals[3] = {1, 2, 3};
  w->append_row(0.0, vals, 3);  // extra value ignored
  w->append_row(0.1, vals, 1);  // missing value -> NaN
  w->flush(true);
  auto chunks = store_->read_chunks("r", 0, {1}, 100);
  ASSERT_EQ(chunks.size(), 1u);
  ASSERT_EQ(chunks[0].v.size(), 2u);
  EXPECT_EQ(chunks[0].v[0], 2.0);
  EXPECT_TRUE(std::isnan(chunks[0].v[1]));
}

TEST_P(StoreResults, SecondBeginResultsRetiresTheFirstWriter) {
  auto w1 = begin(1);
  write(*w1, 1, 0, 150, linear);
  w1->flush(true);
  auto w2 = begin(2);  // new declaration: old chunks go
  EXPECT_TRUE(store_->read_chunks("r", 0, {}, 1000).empty());
  ASSERT_EQ(store_->channels("r").size(), 2u);
  write(*w1, 1, 150, 160, linear);
  w1->flush(true);  // dropped: w1 is retired
  write(*w2, 2, 0, 10, linear);
  w2->flush(true);
  auto chunks = store_->read_chunks("r", 0, {}, 1000);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].seq, 3);  // after the two of w1's first attempt
  EXPECT_EQ(chunks[0].t.size(), 10u);
}

TEST_P(StoreResults, BeginResultsValidatesChannels) {
  Status st;
  EXPECT_FALSE(store_->begin_results("r", {}, &st));
  EXPECT_EQ(st.code, Status::Code::kInvalidArgument);
  EXPECT_FALSE(store_->begin_results("r", {{"a", "", "", 0}, {"", "", "", 0}, {"a", "", "", 0}}, &st));
  EXPECT_EQ(st.code, Status::Code::kInvalidArgument);
  EXPECT_NE(st.message.find("channels[1].name: must not be empty"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("channels[2].name: duplicate"), std::string::npos) << st.message;
  EXPECT_FALSE(store_->begin_results("zz", {{"a", "", "", 0}}, &st));
  EXPECT_EQ(st.code, Status::Code::kNotFound);
}

TEST_P(StoreResults, DeleteRemovesChunksFromTheFile) {
  auto w = begin(4);
  write(*w, 4, 0, 500, linear);
  ASSERT_TRUE(store_->finish_run("r", RunState::kSucceeded, {}, "").ok());
  ASSERT_TRUE(store_->delete_run("r").ok());
  EXPECT_TRUE(store_->read_chunks("r", 0, {}, 1 << 20).empty());
  // Independent check through a separate connection to the database: no chunk or channel row is left.
  for (const char* sql : {"SELECT count(*) FROM chunks", "SELECT count(*) FROM channels", "SELECT count(*) FROM runs"}) {
    EXPECT_EQ(db().query_int(sql), 0) << sql;
  }
}

TEST_P(StoreResults, WaitForChangeWakesOnStateChangeAndTimesOut) {
  EXPECT_EQ(store_->wait_for_change("zz", 0, Clock::now() + std::chrono::seconds(5)), -1);
  // No change: returns at the deadline, not before.
  auto start = Clock::now();
  EXPECT_EQ(store_->wait_for_change("r", 0, start + std::chrono::milliseconds(150)), 0);
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(150));
  // A state change from another thread wakes it long before the deadline.
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(store_->request_cancel("r", nullptr).ok());
  });
  start = Clock::now();
  store_->wait_for_change("r", 0, start + std::chrono::seconds(10));
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
  canceller.join();
  EXPECT_EQ(store_->get_run("r")->state, RunState::kCancelling);
  ASSERT_TRUE(store_->finish_run("r", RunState::kCancelled, {}, "").ok());
  // Terminal: returns at once.
  start = Clock::now();
  store_->wait_for_change("r", 0, start + std::chrono::seconds(10));
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(1));
}

TEST_P(StoreResults, MalformedChunkIsDataLossForSeriesAndEmptyForStreams) {
  auto w = begin(1);
  write(*w, 1, 0, 250, linear);
  w->flush(true);
  // Damage chunk seq 2 behind the store's back: its v blob loses a byte.
  db().exec("UPDATE chunks SET v = substr(v, 2) WHERE seq = 2");
  std::vector<double> t, v;
  Status st = store_->read_series("r", 0, 0.0, 100.0, &t, &v);
  EXPECT_EQ(st.code, Status::Code::kDataLoss);
  EXPECT_NE(st.message.find("seq 2"), std::string::npos) << st.message;
  EXPECT_TRUE(t.empty() && v.empty());
  // A window that avoids the damaged chunk still reads.
  EXPECT_TRUE(store_->read_series("r", 0, 0.0, 0.5, &t, &v).ok());
  EXPECT_EQ(t.size(), 51u);
  auto chunks = store_->read_chunks("r", 0, {}, 1000);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[1].seq, 2);
  EXPECT_TRUE(chunks[1].t.empty() && chunks[1].v.empty());
  EXPECT_EQ(chunks[2].v.size(), 50u);
}

TEST(StoreStates, NamesAndTerminality) {
  const std::vector<std::pair<RunState, std::string>> names = {
      {RunState::kQueued, "QUEUED"},       {RunState::kRunning, "RUNNING"}, {RunState::kCancelling, "CANCELLING"},
      {RunState::kSucceeded, "SUCCEEDED"}, {RunState::kFailed, "FAILED"},   {RunState::kCancelled, "CANCELLED"}};
  for (const auto& [s, name] : names) {
    EXPECT_EQ(to_string(s), name);
    EXPECT_EQ(is_terminal(s), s == RunState::kSucceeded || s == RunState::kFailed || s == RunState::kCancelled);
  }
  // Same numbers as fsdyn.v1.Run.State (runs.proto): persisted, must not change.
  EXPECT_EQ(static_cast<int>(RunState::kQueued), 1);
  EXPECT_EQ(static_cast<int>(RunState::kCancelled), 6);
}

TEST_P(StoreResults, WritesAfterCloseAreRefused) {
  auto w = begin(1);
  store_->close();
  EXPECT_EQ(store_->insert_run(make_run("late"), nullptr).code, Status::Code::kFailedPrecondition);
  write(*w, 1, 0, 3, linear);
  w->flush(true);  // must not hang or crash
  EXPECT_EQ(store_->channels("r")[0].samples, 0);  // reads still work
}

FSDYN_STORE_BACKENDS(StoreResults);

}  // namespace
}  // namespace fsdyn::storage
