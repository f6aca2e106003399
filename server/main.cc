// fsdynd: the fsdyn simulation server. Flags, or a config file of the same keys (--config FILE, TOML/INI as
// CLI11 reads it), choose ports, database, workers and limits. Prints one line when ready:
//   fsdynd ready grpc_port=N http_port=M
// and JSON log lines on stderr. SIGTERM or SIGINT drains gracefully and exits 0.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <malloc.h>
#include <pthread.h>

#include <CLI/CLI.hpp>

#include "solvers/common/heap_reuse.h"
#include "server/log.h"
#include "server/server_app.h"

int main(int argc, char** argv) {
  fsdyn::keep_large_allocations_mapped();  // big history answers reuse warm heap (solvers/common/heap_reuse.h)
  using namespace fsdyn::server;
  ServerConfig cfg;
  CLI::App app{"fsdynd: fluid-structure dynamics simulation server"};
  app.set_config("--config", "", "Read options from a config file (key = value, same names as the flags)");
  app.add_option("--db", cfg.db_path, "SQLite database file (default: $XDG_DATA_HOME/fsdyn/fsdyn.db)");
  app.add_option("--store", cfg.store_url, "Store URL instead of --db: postgresql://user@host:port/db (several fsdynd on one database; docs/storage.md)");
  app.add_option("--host", cfg.host, "Address to listen on")->capture_default_str();
  app.add_option("--grpc-port", cfg.grpc_port, "gRPC port (0 = any free port)")->capture_default_str()->check(CLI::Range(0, 65535));
  app.add_option("--http-port", cfg.http_port, "HTTP/JSON port (0 = any free port, -1 = off)")->capture_default_str()->check(CLI::Range(-1, 65535));
  app.add_option("--workers", cfg.workers, "Worker threads (0 = hardware threads)")->capture_default_str()->check(CLI::Range(0, 1024));
  app.add_option("--token", cfg.token, "A single admin bearer token required on every call (default: $FSDYN_TOKEN, or none)")->envname("FSDYN_TOKEN");
  app.add_option("--token-file", cfg.token_file, "Bearer tokens, one 'token user role' line each (role user|admin); docs/operations.md");
  app.add_option("--tls-cert", cfg.tls_cert, "PEM certificate chain: serve gRPC and HTTP over TLS");
  app.add_option("--tls-key", cfg.tls_key, "PEM private key of --tls-cert");
  app.add_option("--tls-client-ca", cfg.tls_client_ca, "PEM CA certificates: require client certificates signed by them (mTLS)");
  app.add_option("--db-max-bytes", cfg.db_max_bytes, "Size cap of the database file, bytes (0 = none; past it runs fail DISK_FULL)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-request-bytes", cfg.max_message_bytes, "Largest gRPC request message or HTTP body, bytes")->capture_default_str()->check(CLI::Range(size_t{1024}, size_t{1} << 30));
  app.add_option("--artifact-dir", cfg.artifact_dir, "Folder for field output of runs (default: next to the database)");
  double default_wall = 3600, max_wall = 86400;
  app.add_option("--default-wall-time", default_wall, "Wall-time limit of a run that sets none, s")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-wall-time", max_wall, "Largest wall-time limit a run may ask for, s")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-queued", cfg.limits.max_queued, "Queued runs before CreateRun answers RESOURCE_EXHAUSTED")->capture_default_str();
  app.add_option("--max-queued-per-user", cfg.limits.max_queued_per_user, "Queued runs of one user (0 = no limit)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-running-per-user", cfg.limits.max_running_per_user, "Running runs of one user; the rest wait queued (0 = no limit)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-streams-per-client", cfg.limits.max_streams_per_client, "Concurrent result streams of one client (0 = no limit)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--max-cells", cfg.limits.max_cells, "Grid cells or degrees of freedom of one run")->capture_default_str();
  app.add_option("--max-steps", cfg.limits.max_steps, "Time steps of one run")->capture_default_str();
  app.add_option("--max-samples", cfg.limits.max_samples, "Stored samples of one run")->capture_default_str();
  app.add_option("--max-memory", cfg.limits.max_memory_bytes, "Estimated memory of one run, bytes")->capture_default_str();
  app.add_option("--executor", cfg.executor, "Where runs execute: local (worker threads) or slurm (batch jobs; docs/operations.md)")->capture_default_str()->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--partition", cfg.slurm.partition, "--executor slurm: sbatch --partition (default: the cluster's)");
  app.add_option("--account", cfg.slurm.account, "--executor slurm: sbatch --account");
  double poll_interval = 2;
  app.add_option("--poll-interval", poll_interval, "--executor slurm: seconds between job state queries")->capture_default_str()->check(CLI::Range(0.05, 3600.0));
  app.add_option("--slurm-worker", cfg.slurm.worker, "--executor slurm: fsdyn-worker path on the nodes (default: next to fsdynd)");
  app.add_option("--slurm-log-dir", cfg.slurm.log_dir, "--executor slurm: folder of the jobs' output files (default: next to the database)");
  app.add_option("--slurm-max-array-size", cfg.slurm.max_array_size, "--executor slurm: tasks per job array (default: the cluster's MaxArraySize)")->check(CLI::NonNegativeNumber);
  app.add_option("--slurm-points-per-task", cfg.slurm.points_per_task, "--executor slurm: sweep points per job array task")->capture_default_str()->check(CLI::Range(int64_t{1}, int64_t{1000000}));
  app.add_option("--slurm-max-attempts", cfg.slurm.max_attempts, "--executor slurm: attempts of a run before it fails TOO_MANY_ATTEMPTS")->capture_default_str()->check(CLI::Range(1, 100));
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "debug, info, warn or error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  LogLevel level;
  if (!parse_log_level(log_level, &level)) {
    std::cerr << "fsdynd: --log-level must be debug, info, warn or error\n";
    return 2;
  }
  set_log_level(level);
  cfg.default_wall_time = std::chrono::milliseconds(static_cast<int64_t>(default_wall * 1000));
  cfg.limits.max_wall_time = std::chrono::milliseconds(static_cast<int64_t>(max_wall * 1000));
  cfg.slurm.poll_interval = std::chrono::milliseconds(static_cast<int64_t>(poll_interval * 1000));

  // Result streams and history reads allocate large sample buffers batch after batch; keep freed memory in
  // the process instead of trimming it back to the kernel each time (docs/storage.md, read figures).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // SIGTERM and SIGINT are blocked in every thread (set before any starts) and taken by sigwait below.
  std::signal(SIGPIPE, SIG_IGN);
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  ServerApp server(cfg);
  std::string error;
  if (!server.start(&error)) {
    log_event(LogLevel::kError, "start_failed", {{"error", error}});
    std::cerr << "fsdynd: " << error << "\n";
    return 1;
  }
  std::printf("fsdynd ready grpc_port=%d http_port=%d\n", server.grpc_port(), server.http_port());
  std::fflush(stdout);
  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  log_event(LogLevel::kInfo, "signal", {{"signal", signal_number == SIGTERM ? "SIGTERM" : "SIGINT"}});
  server.shutdown();
  return 0;
}
