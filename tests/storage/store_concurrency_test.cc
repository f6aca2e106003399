// Concurrency: several threads inserting (with racing duplicate request_ids), claiming, writing results and
// reading them at once. References: exactly-once claim and insert counts computed in the test; every sample
// read back equals the value the writer computed for it (value_of), and per-run seq numbers are contiguous.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;

class StoreConcurrency : public testing::BackendTest {};

TEST_P(StoreConcurrency, RacingInsertsAndClaimsAreExactlyOnce) {
  auto store = open_store();
  constexpr int kThreads = 4, kPerThread = 150;
  // Threads t and t+1 (mod 4) share request ids: every request is sent twice, concurrently.
  std::vector<std::thread> producers;
  std::atomic<int> failures{0};
  for (int t = 0; t < kThreads; ++t) {
    producers.emplace_back([&, t] {
      for (int i = 0; i < kPerThread; ++i) {
        int pair = t / 2;  // threads 0,1 -> pair 0; 2,3 -> pair 1
        RunRecord r = make_run("run-" + std::to_string(t) + "-" + std::to_string(i), i % 3);
        r.request_id = "req-" + std::to_string(pair) + "-" + std::to_string(i);
        if (!store->insert_run(r, nullptr).ok()) ++failures;
      }
    });
  }
  std::mutex mu;
  std::map<std::string, int> claims;
  std::atomic<bool> producing{true};
  std::vector<std::thread> claimers;
  for (int c = 0; c < 3; ++c) {
    claimers.emplace_back([&] {
      for (;;) {
        const bool producers_done = !producing;  // read before claiming: an empty queue after it is final
        auto r = store->claim_next_run();
        if (!r) {
          if (producers_done) return;
          std::this_thread::yield();
          continue;
        }
        std::lock_guard lock(mu);
        ++claims[r->id];
      }
    });
  }
  for (auto& p : producers) p.join();
  producing = false;
  for (auto& c : claimers) c.join();
  EXPECT_EQ(failures, 0);
  const int unique_requests = 2 * kPerThread;
  EXPECT_EQ(store->list_runs({}).total, unique_requests);
  int total_claims = 0;
  for (const auto& [id, n] : claims) {
    EXPECT_EQ(n, 1) << id;
    total_claims += n;
  }
  EXPECT_EQ(total_claims, unique_requests);
  EXPECT_EQ(store->queued_count(), 0);
}

double value_of(int run, int channel, int64_t row) { return run * 1e6 + channel * 1e4 + static_cast<double>(row); }

TEST_P(StoreConcurrency, WritersAndReadersAtOnce) {
  StoreOptions o;
  o.chunk_samples = 512;
  o.max_queued_bytes = 1 << 20;  // small, so backpressure is exercised
  auto store = open_store(o);
  constexpr int kRuns = 4, kChannels = 3;
  constexpr int64_t kRows = 20'000;
  for (int r = 0; r < kRuns; ++r) ASSERT_TRUE(store->insert_run(make_run("w" + std::to_string(r), 0, r + 1), nullptr).ok());
  std::vector<std::string> ids;
  for (int r = 0; r < kRuns; ++r) ids.push_back(store->claim_next_run()->id);  // w0..w3 in order

  std::atomic<bool> done{false};
  std::atomic<int> bad{0};
  std::atomic<int64_t> reads{0};
  std::vector<std::thread> threads;
  for (int r = 0; r < kRuns; ++r) {
    threads.emplace_back([&, r] {
      auto w = store->begin_results(ids[static_cast<size_t>(r)], {{"a", "", "", 0}, {"b", "", "", 0}, {"c", "", "", 0}});
      double row[kChannels];
      for (int64_t i = 0; i < kRows; ++i) {
        for (int c = 0; c < kChannels; ++c) row[c] = value_of(r, c, i);
        w->append_row(static_cast<double>(i), row, kChannels);
        if (i % 5000 == 0) store->update_progress(ids[static_cast<size_t>(r)], {double(i), double(i) / kRows, i, -1, 0});
      }
      if (!store->finish_run(ids[static_cast<size_t>(r)], RunState::kSucceeded, {}, "").ok()) ++bad;
    });
  }
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      std::vector<int64_t> next_seq(kRuns, 0);
      while (!done) {
        for (int r = 0; r < kRuns; ++r) {
          // Streaming read: chunks after the last seen, contiguous, correct.
          auto chunks = store->read_chunks(ids[static_cast<size_t>(r)], next_seq[static_cast<size_t>(r)], {}, 4096);
          for (const auto& c : chunks) {
            if (c.seq != next_seq[static_cast<size_t>(r)] + 1) ++bad;
            next_seq[static_cast<size_t>(r)] = c.seq;
            for (size_t i = 0; i < c.t.size(); ++i) {
              if (c.v[i] != value_of(r, c.channel_index, static_cast<int64_t>(c.t[i]))) ++bad;
            }
          }
          // Time-range read of whatever is committed so far.
          std::vector<double> t, v;
          double t0 = 1000.0 * k, t1 = t0 + 777;
          if (store->read_series(ids[static_cast<size_t>(r)], 1, t0, t1, &t, &v).ok()) {
            for (size_t i = 0; i < t.size(); ++i) {
              if (t[i] < t0 || t[i] > t1 || v[i] != value_of(r, 1, static_cast<int64_t>(t[i]))) ++bad;
              if (i && t[i] != t[i - 1] + 1) ++bad;
            }
          }
          ++reads;
        }
      }
    });
  }
  for (int r = 0; r < kRuns; ++r) threads[static_cast<size_t>(r)].join();
  done = true;
  for (size_t k = kRuns; k < threads.size(); ++k) threads[k].join();
  EXPECT_EQ(bad, 0);
  EXPECT_GT(reads, 0);
  for (int r = 0; r < kRuns; ++r) {
    const auto& id = ids[static_cast<size_t>(r)];
    auto run = store->get_run(id);
    EXPECT_EQ(run->state, RunState::kSucceeded);
    const int64_t chunks_per_channel = 1 + (kRows - 1 + 511) / 512;  // a 1-row first chunk, then 512-row chunks
    EXPECT_EQ(run->last_seq, chunks_per_channel * kChannels) << id;
    for (const auto& ch : store->channels(id)) EXPECT_EQ(ch.samples, kRows) << id;
    std::vector<double> t, v;
    ASSERT_TRUE(store->read_series(id, 2, 0, kRows, &t, &v).ok());
    ASSERT_EQ(static_cast<int64_t>(t.size()), kRows);
    EXPECT_EQ(v.back(), value_of(r, 2, kRows - 1));
  }
  EXPECT_EQ(store->integrity_check(), "ok");
}

FSDYN_STORE_BACKENDS(StoreConcurrency);

}  // namespace
}  // namespace fsdyn::storage
