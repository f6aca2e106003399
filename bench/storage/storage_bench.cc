// Storage throughput against the anchors of issue 2 ("Speed"):
//   ingest       samples through RunWriter into SQLite, sustained   >= 2,000,000 samples/s
//   read_series  1,000,000 samples of one channel (full range)      <= 100 ms
//   read_chunks  all chunks of a run in seq order (feeds streaming) >= 5,000,000 samples/s
// and the storage share of two server anchors:
//   insert_run from 8 threads (CreateRun of tiny runs, over gRPC)   >= 1,000 runs/s
//   first row appended -> a wait_for_change waiter wakes            (CreateRun to first sample <= 20 ms)
// Each figure is printed with its ratio to the anchor (> 1 is better than the anchor).
//
// Run: fsdyn_storage_bench [--rows N] [--channels N] [--dir DIR]
//   default 1,000,000 rows x 20 channels = 20 million float64 samples (about 330 MB on disk, deleted after).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <time.h>
#include <unistd.h>

#include "storage/store.h"

namespace {

using Clock = std::chrono::steady_clock;
using fsdyn::storage::ChannelRecord;
using fsdyn::storage::RunRecord;
using fsdyn::storage::RunState;
using fsdyn::storage::Status;
using fsdyn::storage::Store;
using fsdyn::storage::StoreOptions;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU seconds of the whole process (all threads: the producer and the store's writer thread). On a shared,
// oversubscribed machine wall time measures the neighbours as much as the code; CPU time does not (it
// includes kernel time for file I/O, and is conservative for ingestion, where two threads work in parallel).
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timer {
  Clock::time_point wall = Clock::now();
  double cpu = process_cpu_seconds();
  double wall_s() const { return seconds_since(wall); }
  double cpu_s() const { return process_cpu_seconds() - cpu; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int64_t rows = 1'000'000;
  int channels = 20;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--rows") rows = std::atoll(argv[i + 1]);
    else if (a == "--channels") channels = std::atoi(argv[i + 1]);
    else if (a == "--dir") dir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: %s [--rows N] [--channels N] [--dir DIR]\n", argv[0]);
      return 2;
    }
  }
  const auto path = dir / ("fsdyn_storage_bench_" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  Status st;
  auto store = Store::open(path.string(), StoreOptions{}, &st);
  if (!store) {
    std::fprintf(stderr, "open failed: %s\n", st.message.c_str());
    return 1;
  }
  RunRecord run;
  run.id = "bench";
  run.kind = "rig";
  store->insert_run(run, nullptr);
  store->claim_next_run();
  std::vector<ChannelRecord> decl;
  for (int c = 0; c < channels; ++c) decl.push_back({"ch" + std::to_string(c), "1", "", 0});

  // 1. Ingestion: rows as a solver emits them, until the last chunk is committed.
  std::vector<double> row(static_cast<size_t>(channels));
  Timer t_ingest;
  {
    auto w = store->begin_results("bench", decl);
    for (int64_t i = 0; i < rows; ++i) {
      const double t = 1e-3 * static_cast<double>(i);
      for (int c = 0; c < channels; ++c) row[static_cast<size_t>(c)] = t * (c + 1);
      w->append_row(t, row.data(), channels);
    }
    w->flush(true);
  }
  const double ingest_s = t_ingest.wall_s(), ingest_cpu = t_ingest.cpu_s();
  store->finish_run("bench", RunState::kSucceeded, {}, "");
  const double samples = static_cast<double>(rows) * channels;
  const double ingest_rate = samples / ingest_s, ingest_cpu_rate = samples / ingest_cpu;

  // 2. read_series of one whole channel (rows samples), best and median of 5.
  std::vector<double> series_ms, series_cpu_ms;
  size_t got = 0;
  for (int k = 0; k < 5; ++k) {
    std::vector<double> t, v;
    Timer t0;
    store->read_series("bench", channels / 2, -1e300, 1e300, &t, &v);
    series_ms.push_back(1e3 * t0.wall_s());
    series_cpu_ms.push_back(1e3 * t0.cpu_s());
    got = t.size();
  }

  // 3. read_chunks of the whole run, in pages of at most 1 Mi samples, as StreamRunResults reads them.
  std::vector<double> chunk_rates, chunk_cpu_rates;
  for (int k = 0; k < 3; ++k) {
    Timer t0;
    int64_t after = 0, n = 0;
    for (;;) {
      auto chunks = store->read_chunks("bench", after, {}, 1 << 20);
      if (chunks.empty()) break;
      for (const auto& c : chunks) n += static_cast<int64_t>(c.v.size());
      after = chunks.back().seq;
    }
    chunk_rates.push_back(static_cast<double>(n) / t0.wall_s());
    chunk_cpu_rates.push_back(static_cast<double>(n) / t0.cpu_s());
    if (n != static_cast<int64_t>(samples)) std::fprintf(stderr, "read_chunks returned %lld samples\n", (long long)n);
  }
  // 4. insert_run from 8 threads: each waits for its commit, so concurrent inserts share batches.
  constexpr int kInsertThreads = 8, kInsertsPerThread = 250;
  Timer t_insert;
  {
    std::vector<std::thread> threads;
    for (int k = 0; k < kInsertThreads; ++k) {
      threads.emplace_back([&store, k] {
        for (int i = 0; i < kInsertsPerThread; ++i) {
          RunRecord r;
          r.id = "ins-" + std::to_string(k) + "-" + std::to_string(i);
          r.kind = "rig";
          r.request_id = "req-" + r.id;
          r.spec = std::string(200, 'x');
          r.labels = {{"bench", "insert"}};
          store->insert_run(r, nullptr);
        }
      });
    }
    for (auto& t : threads) t.join();
  }
  const double insert_rate = kInsertThreads * kInsertsPerThread / t_insert.wall_s();

  // 5. First-sample latency: a waiter blocks in wait_for_change; the worker appends the first row.
  std::vector<double> first_ms;
  for (int k = 0; k < 20; ++k) {
    const std::string id = "first-" + std::to_string(k);
    RunRecord r;
    r.id = id;
    r.kind = "rig";
    r.priority = 1000;  // claimed before the queued insert_run runs
    store->insert_run(r, nullptr);
    store->claim_next_run();
    auto w = store->begin_results(id, {{"x", "1", "", 0}});
    Clock::time_point appended, woke;
    std::thread waiter([&] {
      store->wait_for_change(id, 0, Clock::now() + std::chrono::seconds(5));
      woke = Clock::now();
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the waiter is asleep by now
    appended = Clock::now();
    const double v = 1.0;
    w->append_row(0.0, &v, 1);
    waiter.join();
    first_ms.push_back(1e3 * std::chrono::duration<double>(woke - appended).count());
    store->finish_run(id, RunState::kSucceeded, {}, "");
  }

  const double file_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  store->close();
  store.reset();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);

  const double series_median = median(series_ms), series_cpu = median(series_cpu_ms);
  const double chunk_median = median(chunk_rates), chunk_cpu = median(chunk_cpu_rates);
  std::printf("storage benchmark: %lld rows x %d channels = %.0f float64 samples, database %.0f MB\n",
              static_cast<long long>(rows), channels, samples, file_mb);
  std::printf("%-34s %14s %14s %10s %12s\n", "figure", "wall", "per CPU s", "anchor", "ratio (CPU)");
  std::printf("%-34s %12.3g/s %12.3g/s %10s %5.2f (%.2f)\n", "ingest RunWriter->commit samples", ingest_rate,
              ingest_cpu_rate, "2e6/s", ingest_rate / 2e6, ingest_cpu_rate / 2e6);
  std::printf("%-34s %11.1f ms %11.1f ms %10s %5.2f (%.2f)\n",
              ("read_series " + std::to_string(got) + " samples").c_str(), series_median, series_cpu, "100 ms",
              100.0 / series_median, 100.0 / series_cpu);
  std::printf("%-34s %12.3g/s %12.3g/s %10s %5.2f (%.2f)\n", "read_chunks whole run samples", chunk_median,
              chunk_cpu, "5e6/s", chunk_median / 5e6, chunk_cpu / 5e6);
  std::printf("%-34s %12.3g/s %14s %10s %5.2f\n", "insert_run, 8 threads", insert_rate, "-", "1e3/s",
              insert_rate / 1e3);
  std::printf("%-34s %11.2f ms %14s %10s %5.2f\n", "first row -> waiter wakes (median)", median(first_ms), "-",
              "20 ms", 20.0 / median(first_ms));
  std::printf("(medians: read_series of 5, read_chunks of 3, first row of 20; 'per CPU s' = per second of process\n"
              " CPU time; insert_run and first-row are only the storage share of the server's anchors)\n");
  return 0;
}
