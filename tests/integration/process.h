// Child processes for the integration tests: a real fsdynd on ephemeral loopback ports with a temporary
// database (ServerProcess), and one-shot commands such as the fsdyn CLI (run_command).
//
// Invariants: a started ServerProcess has grpc_port() and http_port() from its ready line
//   "fsdynd ready grpc_port=N http_port=M"; its stderr (JSON log lines) goes to <dir>/fsdynd.<n>.log.
// Thread safety: one ServerProcess per thread; run_command is reentrant.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace fsdyn::integration {

// Paths of the binaries under test, compiled in through generator expressions (tests/integration/CMakeLists.txt);
// the environment variables FSDYN_TEST_FSDYND and FSDYN_TEST_CLI override them.
const char* fsdynd_path();
const char* fsdyn_cli_path();

// A fresh temporary directory, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

class ServerProcess {
 public:
  // Requires: db_path's folder exists. `extra` are further flags (e.g. {"--token", "t"}).
  ServerProcess(std::string db_path, std::vector<std::string> extra = {}, int workers = 2);
  ~ServerProcess();  // SIGTERM, then SIGKILL after 10 s
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  // Starts fsdynd and waits for its ready line. Returns false (with the reason in error()) when the
  // process exits or stays silent for `timeout`.
  bool start(std::chrono::milliseconds timeout = std::chrono::milliseconds(30000));
  // SIGTERM and wait; returns the exit status (the exit code, or 128 + signal), -1 on timeout.
  int stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(15000));
  // SIGKILL and reap: the crash of the crash test.
  void kill_hard();

  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }  // for /proc/<pid> figures (resident memory of the load test)
  int grpc_port() const { return grpc_port_; }
  int http_port() const { return http_port_; }
  std::string grpc_address() const { return "127.0.0.1:" + std::to_string(grpc_port_); }
  const std::string& error() const { return error_; }
  const std::string& log_path() const { return log_path_; }
  std::string log_tail(size_t bytes = 4000) const;

 private:
  std::string db_path_;
  std::vector<std::string> extra_;
  int workers_;
  pid_t pid_ = -1;
  int grpc_port_ = 0, http_port_ = 0;
  std::string error_, log_path_;
  int starts_ = 0;
  int stdout_fd_ = -1;
  void close_stdout();
};

struct CommandResult {
  int exit_code = -1;  // 128 + signal when killed; -1 when it could not start
  std::string out, err;
};

// Runs `argv` with extra environment variables, capturing stdout and stderr; killed after `timeout`.
CommandResult run_command(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {},
                          std::chrono::milliseconds timeout = std::chrono::milliseconds(120000));

}  // namespace fsdyn::integration
