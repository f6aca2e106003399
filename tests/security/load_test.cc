// Bounded loopback load test (issue 8 "Tests: Load"; `make loadtest`, label
// `load`, not in `make test`): 50 concurrent clients, each over its own gRPC
// channel and user token, for 60 s (FSDYN_LOAD_SECONDS to change it) submit a
// small rig run, stream its results to the end, poll GetRun while it runs and
// list their runs. Passes when no call failed other than intended refusals
// (RESOURCE_EXHAUSTED), the p99 GetRun latency is under 50 ms, and the server's
// resident memory is stable: sampled every 5 s, it grows by less than 10 % (+ 8
// MB) over the second half of the run. (It rises during the first half: fsdynd
// keeps freed heap blocks mapped for reuse, solvers/common/heap_reuse.h, so RSS
// climbs to the peak of concurrent stream buffers and stays there; a leak would
// keep climbing.) Prints its figures.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <thread>

#include "tests/integration/harness.h"
#include "tests/security/secure_server.h"

namespace fsdyn::security {
namespace {

using fsdyn::integration::Harness;
using fsdyn::integration::TempDir;
using Clock = std::chrono::steady_clock;

double rss_mb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

// The server's own memory split from /metrics (server/process_memory.h), in MB:
// resident, heap in use, heap kept free, SQLite. Tells a leak (heap in use
// climbing) from retained free heap and page caches.
struct MemorySample {
  double resident = -1, heap_in_use = -1, heap_free = -1, sqlite = -1;
};

MemorySample scrape_memory(int http_port) {
  const auto all = read_metrics(http_port);
  auto mb = [&](const char* name) {
    const auto it = all.find(name);
    return it == all.end() ? -1.0 : it->second / 1048576.0;
  };
  return {mb("fsdyn_resident_bytes"), mb("fsdyn_heap_in_use_bytes"), mb("fsdyn_heap_free_bytes"),
          mb("fsdyn_sqlite_memory_bytes")};
}

struct Tally {
  std::mutex mu;
  std::vector<double> get_ms;
  int64_t runs = 0, streamed_chunks = 0, lists = 0, refusals = 0, errors = 0;
  std::vector<std::string> first_errors;
  void error(const std::string& what, const grpc::Status& s) {
    std::lock_guard lock(mu);
    if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
      ++refusals;
      return;
    }
    ++errors;
    if (first_errors.size() < 5) first_errors.push_back(what + ": " + s.error_message());
  }
};

TEST(LoadTest, FiftyClientsForAMinute) {
  const char* env = std::getenv("FSDYN_LOAD_SECONDS");
  const double seconds = env ? std::stod(env) : 60.0;
  constexpr int kClients = 50;
  TempDir tokens_dir;
  // 50 users, one token each, plus the admin of the harness.
  const std::string token_file = tokens_dir.path() + "/tokens";
  {
    std::ofstream out(token_file);
    for (int i = 0; i < kClients; ++i) out << "load-token-" << i << "-0123456789abcdef user" << i << " user\n";
  }
  ::chmod(token_file.c_str(), 0600);
  Harness h({"--token-file", token_file, "--token", kAdminToken, "--max-streams-per-client", "4"}, 2);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  fsdyn::v1::RunSpec spec = ex.spec();
  spec.mutable_rig()->set_end_time(0.5);  // a small run: ~50 rows of every channel

  Tally tally;
  std::atomic<bool> stop{false};
  auto client = [&](int i) {
    fsdyn::client::ConnectionOptions o;
    o.address = h.server().grpc_address();
    o.token = "load-token-" + std::to_string(i) + "-0123456789abcdef";
    fsdyn::client::Connection conn(o);
    while (!stop) {
      fsdyn::v1::CreateRunRequest cr;
      *cr.mutable_spec() = spec;
      fsdyn::v1::Run run;
      auto cctx = conn.context();
      if (auto s = conn.runs().CreateRun(cctx.get(), cr, &run); !s.ok()) {
        tally.error("CreateRun", s);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      // Stream it to its end on a thread of this client, polling GetRun
      // meanwhile.
      std::atomic<bool> streamed{false};
      std::thread streamer([&] {
        fsdyn::v1::StreamRunResultsRequest sr;
        sr.set_id(run.id());
        auto sctx = conn.context(std::chrono::milliseconds(60000));
        auto reader = conn.runs().StreamRunResults(sctx.get(), sr);
        fsdyn::v1::ResultChunk c;
        int64_t n = 0;
        while (reader->Read(&c)) ++n;
        if (auto s = reader->Finish(); !s.ok()) tally.error("StreamRunResults", s);
        std::lock_guard lock(tally.mu);
        tally.streamed_chunks += n;
        streamed = true;
      });
      while (!streamed) {
        fsdyn::v1::GetRunRequest g;
        g.set_id(run.id());
        fsdyn::v1::Run got;
        auto gctx = conn.context();
        const auto t0 = Clock::now();
        const grpc::Status s = conn.runs().GetRun(gctx.get(), g, &got);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!s.ok()) tally.error("GetRun", s);
        {
          std::lock_guard lock(tally.mu);
          tally.get_ms.push_back(ms);
        }
        if (fsdyn::integration::is_terminal(got.state())) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      streamer.join();
      fsdyn::v1::ListRunsRequest lr;
      lr.set_page_size(10);
      fsdyn::v1::ListRunsResponse list;
      auto lctx = conn.context();
      if (auto s = conn.runs().ListRuns(lctx.get(), lr, &list); !s.ok()) tally.error("ListRuns", s);
      std::lock_guard lock(tally.mu);
      ++tally.runs;
      ++tally.lists;
    }
  };

  std::vector<std::thread> threads;
  for (int i = 0; i < kClients; ++i) threads.emplace_back(client, i);
  const double rss_start = rss_mb(h.server().pid());
  std::vector<double> rss;  // every 5 s
  std::vector<MemorySample> split;
  const auto begin = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - begin).count() < seconds) {
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(5.0, seconds / 12)));
    rss.push_back(rss_mb(h.server().pid()));
    split.push_back(scrape_memory(h.server().http_port()));
  }
  stop = true;
  for (auto& t : threads) t.join();
  const double rss_half = rss[rss.size() / 2 - 1], rss_after = rss.back();

  std::sort(tally.get_ms.begin(), tally.get_ms.end());
  auto pct = [&](double p) {
    return tally.get_ms.empty() ? -1 : tally.get_ms[static_cast<size_t>(p * (tally.get_ms.size() - 1))];
  };
  std::printf(
      "load: clients=%d duration=%.0f s runs=%lld (%.1f/s) "
      "chunks_streamed=%lld getrun_calls=%zu p50=%.2f ms p99=%.2f ms "
      "max=%.2f ms lists=%lld refusals=%lld errors=%lld rss_start=%.1f MB "
      "rss_half=%.1f MB rss_after=%.1f MB (anchor: p99 < 50 ms)\n",
      kClients, seconds, static_cast<long long>(tally.runs), tally.runs / seconds,
      static_cast<long long>(tally.streamed_chunks), tally.get_ms.size(), pct(0.5), pct(0.99), pct(1.0),
      static_cast<long long>(tally.lists), static_cast<long long>(tally.refusals), static_cast<long long>(tally.errors),
      rss_start, rss_half, rss_after);
  std::printf("load: rss every %.0f s:", std::min(5.0, seconds / 12));
  for (double r : rss) std::printf(" %.0f", r);
  std::printf(" MB\n");
  std::printf(
      "load: memory split every %.0f s (resident/heap in use/heap "
      "free/sqlite MB):",
      std::min(5.0, seconds / 12));
  for (const auto& m : split) std::printf(" %.0f/%.0f/%.0f/%.1f", m.resident, m.heap_in_use, m.heap_free, m.sqlite);
  std::printf("\n");
  for (const auto& e : tally.first_errors) std::printf("load: error %s\n", e.c_str());
  EXPECT_EQ(tally.errors, 0);
  EXPECT_GT(tally.runs, kClients);
  EXPECT_LT(pct(0.99), 50.0);
  EXPECT_LT(rss_after, rss_half * 1.10 + 8.0);
}

}  // namespace
}  // namespace fsdyn::security
