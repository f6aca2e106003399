#include "tests/integration/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

namespace fsdyn::integration {

// FSDYN_TEST_FSDYND / FSDYN_TEST_CLI in the environment override the built binaries (to test another build
// or an installed server).
const char* fsdynd_path() {
  const char* v = std::getenv("FSDYN_TEST_FSDYND");
  return v != nullptr && *v != '\0' ? v : FSDYN_TEST_FSDYND;
}
const char* fsdyn_cli_path() {
  const char* v = std::getenv("FSDYN_TEST_CLI");
  return v != nullptr && *v != '\0' ? v : FSDYN_TEST_CLI;
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "fsdyn_it_XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

namespace {

int status_to_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Waits for `pid` up to `timeout`; returns the exit code or -1 (still running).
int wait_for(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status_to_code(status);
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() > deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<char*> c_argv(std::vector<std::string>& args) {
  std::vector<char*> v;
  for (auto& a : args) v.push_back(a.data());
  v.push_back(nullptr);
  return v;
}

}  // namespace

ServerProcess::ServerProcess(std::string db_path, std::vector<std::string> extra, int workers)
    : db_path_(std::move(db_path)), extra_(std::move(extra)), workers_(workers) {}

ServerProcess::~ServerProcess() {
  if (pid_ > 0 && stop() < 0) kill_hard();
}

bool ServerProcess::start(std::chrono::milliseconds timeout) {
  int out[2];
  if (pipe(out) != 0) return error_ = "pipe failed", false;
  log_path_ = db_path_ + ".fsdynd." + std::to_string(starts_++) + ".log";
  std::vector<std::string> args = {fsdynd_path(), "--db", db_path_, "--grpc-port", "0", "--http-port", "0",
                                   "--workers", std::to_string(workers_), "--host", "127.0.0.1"};
  args.insert(args.end(), extra_.begin(), extra_.end());
  const pid_t pid = fork();
  if (pid < 0) return error_ = "fork failed", false;
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    const int log = open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) dup2(log, STDERR_FILENO);
    close(out[0]);
    close(out[1]);
    auto argv = c_argv(args);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  pid_ = pid;
  // Read stdout until the ready line.
  const std::regex ready(R"(fsdynd ready grpc_port=(\d+) http_port=(-?\d+))");
  std::string buffer;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool ok = false;
  while (!ok) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      error_ = "no ready line within the timeout";
      break;
    }
    pollfd p{out[0], POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 200))) <= 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        error_ = "fsdynd exited with " + std::to_string(status_to_code(status)) + " before ready";
        pid_ = -1;
        break;
      }
      continue;
    }
    char chunk[512];
    const ssize_t n = read(out[0], chunk, sizeof chunk);
    if (n <= 0) {
      error_ = "fsdynd closed stdout before ready";
      break;
    }
    buffer.append(chunk, static_cast<size_t>(n));
    std::smatch m;
    if (std::regex_search(buffer, m, ready)) {
      grpc_port_ = std::stoi(m[1]);
      http_port_ = std::stoi(m[2]);
      ok = true;
    }
  }
  // Keep the read end open (and unread): a server that prints again must not die of SIGPIPE.
  stdout_fd_ = out[0];
  if (!ok && pid_ > 0) kill_hard();
  if (!ok) error_ += "; log: " + log_tail();
  return ok;
}

int ServerProcess::stop(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGTERM);
  const int code = wait_for(pid_, timeout);
  if (code >= 0) {
    pid_ = -1;
    close_stdout();
  }
  return code;
}

void ServerProcess::kill_hard() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  close_stdout();
}

void ServerProcess::close_stdout() {
  if (stdout_fd_ >= 0) close(stdout_fd_);
  stdout_fd_ = -1;
}

std::string ServerProcess::log_tail(size_t bytes) const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return s.size() > bytes ? s.substr(s.size() - bytes) : s;
}

CommandResult run_command(const std::vector<std::string>& argv_in, const std::map<std::string, std::string>& env,
                          std::chrono::milliseconds timeout) {
  CommandResult r;
  int out[2], err[2];
  if (pipe(out) != 0 || pipe(err) != 0) return r;
  std::vector<std::string> args = argv_in;
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
    close(out[0]);
    close(out[1]);
    close(err[0]);
    close(err[1]);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    auto argv = c_argv(args);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int open_fds = 2;
  while (open_fds > 0 && std::chrono::steady_clock::now() < deadline) {
    if (poll(fds, 2, 100) <= 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      char buf[4096];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      } else {
        (i == 0 ? r.out : r.err).append(buf, static_cast<size_t>(n));
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  r.exit_code = wait_for(pid, std::max(left, std::chrono::milliseconds(100)));
  if (r.exit_code < 0) {
    ::kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    r.exit_code = 128 + SIGKILL;
    r.err += "\n[killed: timeout]";
  }
  return r;
}

}  // namespace fsdyn::integration
