// SQLite and PostgreSQL side by side, the same workload through the same Store interface (docs/storage.md
// "PostgreSQL: figures"), against the goals of issue 16:
//   ingest       samples through RunWriter until committed          >= 1,000,000 samples/s
//   read_series  1,000,000 samples of one channel (full range)      <= 100 ms
// and read_chunks of the whole run (the storage side of streaming). Each figure is printed with its ratio to
// the goal and PostgreSQL's to SQLite's. CPU seconds are given beside wall seconds because the machine is
// shared (wall time measures the neighbours too); for PostgreSQL the server's CPU (its processes, from /proc)
// is added to the client's, so the CPU figure is the whole cost of the operation.
//
// Run: fsdyn_storage_backends_bench [--rows N] [--channels N] [--pg URL]
//   default 1,000,000 rows x 2 channels = 2 million samples per backend. Without --pg (or FSDYN_BENCH_PG_URL)
//   it starts a durable throwaway cluster with tests/cluster/start_postgres.sh and stops it afterwards.
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <malloc.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "storage/store.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace fsdyn::storage;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU seconds of a PostgreSQL server: the postmaster, its live children, and its reaped children.
double server_cpu_seconds(int postmaster) {
  if (postmaster <= 0) return 0;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  auto read_stat = [](int pid, int* ppid, double* own, double* reaped) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t close = text.rfind(')');
    if (close == std::string::npos) return false;
    std::istringstream f(text.substr(close + 2));
    std::string state;
    long long v[16] = {};
    f >> state;
    for (long long& x : v) f >> x;  // fields 4..19: ppid ... cstime
    *ppid = static_cast<int>(v[0]);
    *own = static_cast<double>(v[10] + v[11]);     // utime + stime (fields 14, 15)
    *reaped = static_cast<double>(v[12] + v[13]);  // cutime + cstime
    return true;
  };
  double total = 0;
  int ppid = 0;
  double own = 0, reaped = 0;
  if (read_stat(postmaster, &ppid, &own, &reaped)) total += own + reaped;
  if (DIR* d = opendir("/proc")) {
    while (dirent* e = readdir(d)) {
      const int pid = std::atoi(e->d_name);
      if (pid > 0 && pid != postmaster && read_stat(pid, &ppid, &own, &reaped) && ppid == postmaster) total += own;
    }
    closedir(d);
  }
  return total / tick;
}

struct Figures {
  double ingest_wall = 0, ingest_cpu = 0;           // samples/s
  double series_wall_ms = 0, series_cpu_ms = 0;     // median of 5
  double chunks_wall = 0, chunks_cpu = 0;           // samples/s, median of 3
  size_t series_samples = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool measure(Store& store, int64_t rows, int channels, int postmaster, Figures* f) {
  auto cpu = [postmaster] { return process_cpu_seconds() + server_cpu_seconds(postmaster); };
  RunRecord run;
  run.id = "bench";
  run.kind = "rig";
  if (!store.insert_run(run, nullptr).ok() || !store.claim_next_run()) return false;
  std::vector<ChannelRecord> decl;
  for (int c = 0; c < channels; ++c) decl.push_back({"ch" + std::to_string(c), "1", "", 0});
  std::vector<double> row(static_cast<size_t>(channels));
  const double samples = static_cast<double>(rows) * channels;
  {
    const auto w0 = Clock::now();
    const double c0 = cpu();
    auto w = store.begin_results("bench", decl);
    for (int64_t i = 0; i < rows; ++i) {
      const double t = 1e-3 * static_cast<double>(i);
      for (int c = 0; c < channels; ++c) row[static_cast<size_t>(c)] = t * (c + 1);
      w->append_row(t, row.data(), channels);
    }
    w->flush(true);
    f->ingest_wall = samples / std::chrono::duration<double>(Clock::now() - w0).count();
    f->ingest_cpu = samples / (cpu() - c0);
  }
  store.finish_run("bench", RunState::kSucceeded, {}, "");
  std::vector<double> wall, cpus;
  for (int k = 0; k < 5; ++k) {
    std::vector<double> t, v;
    const auto w0 = Clock::now();
    const double c0 = cpu();
    if (!store.read_series("bench", 0, -1e300, 1e300, &t, &v).ok()) return false;
    wall.push_back(1e3 * std::chrono::duration<double>(Clock::now() - w0).count());
    cpus.push_back(1e3 * (cpu() - c0));
    f->series_samples = t.size();
  }
  f->series_wall_ms = median(wall);
  f->series_cpu_ms = median(cpus);
  wall.clear();
  cpus.clear();
  for (int k = 0; k < 3; ++k) {
    const auto w0 = Clock::now();
    const double c0 = cpu();
    int64_t after = 0, n = 0;
    for (;;) {
      auto chunks = store.read_chunks("bench", after, {}, 1 << 20);
      if (chunks.empty()) break;
      for (const auto& c : chunks) n += static_cast<int64_t>(c.v.size());
      after = chunks.back().seq;
    }
    if (n != static_cast<int64_t>(samples)) return false;
    wall.push_back(static_cast<double>(n) / std::chrono::duration<double>(Clock::now() - w0).count());
    cpus.push_back(static_cast<double>(n) / (cpu() - c0));
  }
  f->chunks_wall = median(wall);
  f->chunks_cpu = median(cpus);
  return true;
}

std::string read_line(const std::string& path) {
  std::string s;
  std::getline(std::ifstream(path), s);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  // As fsdynd does at start-up (server/main.cc): freed read buffers stay in the process instead of being
  // trimmed back to the kernel and faulted in again by the next read (docs/storage.md "Figures").
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  int64_t rows = 1'000'000;
  int channels = 2;
  std::string pg_url = std::getenv("FSDYN_BENCH_PG_URL") ? std::getenv("FSDYN_BENCH_PG_URL") : "";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--rows") rows = std::atoll(argv[i + 1]);
    else if (a == "--channels") channels = std::atoi(argv[i + 1]);
    else if (a == "--pg") pg_url = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: %s [--rows N] [--channels N] [--pg URL]\n", argv[0]);
      return 2;
    }
  }
  const auto tmp = std::filesystem::temp_directory_path() / ("fsdyn_backends_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const std::string state = (tmp / "pg").string();
  const std::string script_dir = std::string(FSDYN_SOURCE_DIR) + "/tests/cluster/";
  int postmaster = 0;
  const bool own_cluster = pg_url.empty();
  if (own_cluster) {
    const std::string cmd = "FSDYN_PG_DURABLE=1 " + script_dir + "start_postgres.sh " + state + " >/dev/null";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "cannot start PostgreSQL (%s); install postgresql-15 (make deps) or pass --pg URL\n", cmd.c_str());
      return 1;
    }
    pg_url = read_line(state + "/url");
    postmaster = std::atoi(read_line(read_line(state + "/cluster") + "/data/postmaster.pid").c_str());
  }
  StoreOptions o;
  o.open_check = StoreOptions::OpenCheck::kNone;
  Figures sq, pg;
  bool ok = true;
  {
    Status st;
    auto s = Store::open((tmp / "bench.db").string(), o, &st);
    ok = s && measure(*s, rows, channels, 0, &sq);
    if (!s) std::fprintf(stderr, "SQLite: %s\n", st.message.c_str());
  }
  {
    Status st;
    auto s = Store::open_url(pg_url, o, &st);
    ok = ok && s && measure(*s, rows, channels, postmaster, &pg);
    if (!s) std::fprintf(stderr, "PostgreSQL: %s\n", st.message.c_str());
  }
  if (own_cluster) std::system((script_dir + "stop_postgres.sh " + state).c_str());
  std::filesystem::remove_all(tmp);
  if (!ok) {
    std::fprintf(stderr, "benchmark failed\n");
    return 1;
  }
  std::printf("storage backends: %lld rows x %d channels = %.0f samples each; PostgreSQL %s\n",
              static_cast<long long>(rows), channels, static_cast<double>(rows) * channels,
              own_cluster ? "15, local durable cluster (fsync on)" : "at --pg");
  std::printf("%-30s %-10s %12s %12s %9s %13s %12s\n", "figure", "backend", "wall", "per CPU s", "goal",
              "ratio to goal", "PG / SQLite");
  auto rate_line = [](const char* name, const char* goal_text, double goal, double s_wall, double s_cpu, double p_wall,
                      double p_cpu) {
    std::printf("%-30s %-10s %10.3g/s %10.3g/s %9s %6.2f (%.2f)\n", name, "sqlite", s_wall, s_cpu, goal_text,
                s_wall / goal, s_cpu / goal);
    std::printf("%-30s %-10s %10.3g/s %10.3g/s %9s %6.2f (%.2f) %6.2f (%.2f)\n", name, "postgresql", p_wall, p_cpu,
                goal_text, p_wall / goal, p_cpu / goal, p_wall / s_wall, p_cpu / s_cpu);
  };
  rate_line("ingest RunWriter->commit", "1e6/s", 1e6, sq.ingest_wall, sq.ingest_cpu, pg.ingest_wall, pg.ingest_cpu);
  const std::string series = "read_series " + std::to_string(pg.series_samples) + " samples";
  std::printf("%-30s %-10s %9.1f ms %9.1f ms %9s %6.2f (%.2f)\n", series.c_str(), "sqlite", sq.series_wall_ms,
              sq.series_cpu_ms, "100 ms", 100 / sq.series_wall_ms, 100 / sq.series_cpu_ms);
  std::printf("%-30s %-10s %9.1f ms %9.1f ms %9s %6.2f (%.2f) %6.2f (%.2f)\n", series.c_str(), "postgresql",
              pg.series_wall_ms, pg.series_cpu_ms, "100 ms", 100 / pg.series_wall_ms, 100 / pg.series_cpu_ms,
              pg.series_wall_ms / sq.series_wall_ms, pg.series_cpu_ms / sq.series_cpu_ms);
  rate_line("read_chunks whole run", "5e6/s", 5e6, sq.chunks_wall, sq.chunks_cpu, pg.chunks_wall, pg.chunks_cpu);
  std::printf("(medians: read_series of 5, read_chunks of 3; 'per CPU s' counts the client process and, for\n"
              " PostgreSQL, its server processes; ratio to goal > 1 is better; PG / SQLite: time ratio for read_series,\n"
              " rate ratio otherwise, so > 1 means PostgreSQL is faster for rates and slower for read_series)\n");
  return 0;
}
