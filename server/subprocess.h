// run_command runs a program (looked up on PATH) with arguments, no shell, and collects its exit code and
// output: how the Slurm executor calls sbatch, squeue, sacct, scancel and scontrol (server/slurm_executor.h).
// posix_spawn, not fork, since the server is multi-threaded. Thread-safe.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace fsdyn::server {

struct CommandResult {
  bool started = false;  // false: the program could not be run (error says why)
  int exit_code = -1;    // exit status; 128 + signal when killed by one
  bool timed_out = false;
  std::string out, err;
  std::string error;
  bool ok() const { return started && !timed_out && exit_code == 0; }
  // "sbatch: error: ..." or "could not run sbatch: ...": for messages.
  std::string describe(const std::string& program) const;
};

// Runs argv[0] with argv; the child is killed (SIGKILL) after `timeout`.
CommandResult run_command(const std::vector<std::string>& argv,
                          std::chrono::milliseconds timeout = std::chrono::seconds(30));

}  // namespace fsdyn::server
