// The defects of issue 14 that only a real fsdynd shows: one server per port and per database, the HTTP
// gateway's answers to a form-encoded body, to traversal and NUL artifact names and under many idle
// connections, and `fsdyn watch` on a pseudo-terminal. Each test states what today's main did instead.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cstring>
#include <regex>
#include <thread>

#include "tests/integration/harness.h"

namespace fsdyn::integration {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Part 2: a second fsdynd on a taken port exits at once, non-zero, naming the port (main: both printed
// "fsdynd ready" and split the calls, SO_REUSEPORT).
TEST(OneServer, ASecondServerOnATakenPortExitsNamingIt) {
  Harness h;
  ASSERT_TRUE(h.start()) << h.server().error();
  const std::string grpc_port = std::to_string(h.server().grpc_port()), http_port = std::to_string(h.server().http_port());
  auto t0 = std::chrono::steady_clock::now();
  auto r = run_command({fsdynd_path(), "--db", h.dir() + "/other.db", "--grpc-port", grpc_port, "--http-port", "0"}, {},
                       std::chrono::milliseconds(20000));
  EXPECT_LT(seconds_since(t0), 15.0);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(r.out.find("fsdynd ready"), std::string::npos);
  EXPECT_NE(r.err.find("--grpc-port " + grpc_port), std::string::npos) << r.err;
  r = run_command({fsdynd_path(), "--db", h.dir() + "/other2.db", "--grpc-port", "0", "--http-port", http_port}, {},
                  std::chrono::milliseconds(20000));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("--http-port " + http_port), std::string::npos) << r.err;
  // The first server still answers every call.
  for (int i = 0; i < 6; ++i) EXPECT_EQ(run_command({fsdyn_cli_path(), "--addr", h.server().grpc_address(), "list"}).exit_code, 0);
}

// Part 2: a second fsdynd on the same database refuses to start, naming the database and the owner's pid
// (main requeued the first server's live run as attempt 2, which then failed on a UNIQUE constraint). The
// lock goes with its owner, however it ends: after a SIGKILL a new server starts at once.
TEST(OneServer, ASecondServerOnTheSameDatabaseRefusesToStart) {
  Harness h;
  ASSERT_TRUE(h.start()) << h.server().error();
  auto r = run_command({fsdynd_path(), "--db", h.db_path(), "--grpc-port", "0", "--http-port", "0"}, {},
                       std::chrono::milliseconds(20000));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("database " + h.db_path() + " is in use"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pid " + std::to_string(h.server().pid())), std::string::npos) << r.err;
  h.server().kill_hard();
  EXPECT_TRUE(h.start()) << h.server().error();
}

class GatewayDefects : public SharedServerSuite {
 protected:
  void SetUp() override {
    SharedServerSuite::SetUp();
    if (IsSkipped()) return;
    http_ = std::make_unique<httplib::Client>("127.0.0.1", h_->server().http_port());
    http_->set_read_timeout(30, 0);
  }
  std::string any_run() {
    if (!have_rig()) return {};
    fsdyn::v1::CreateRunRequest req;
    req.set_example(ex().name());
    return h_->create(req).id();
  }
  std::unique_ptr<httplib::Client> http_;
};

// Part 3: `curl -d` sends application/x-www-form-urlencoded; main refused any such body over 8 KiB with a
// 413 quoting the 64 MiB limit. Now any non-JSON media type gets 415 saying what to send; JSON, or no type,
// is served as before.
TEST_F(GatewayDefects, AFormEncodedBodyGets415NamingTheContentTypeToSend) {
  if (!have_rig()) GTEST_SKIP() << "no rig example";
  const std::string body = R"({"example": ")" + ex().name() + R"(", "spec": null, "labels": {"pad": ")" + std::string(9000, 'x') + "\"}}";
  auto res = http_->Post("/v1/runs", body, "application/x-www-form-urlencoded");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 415) << res->body;
  EXPECT_NE(res->body.find("Content-Type: application/json"), std::string::npos) << res->body;
  EXPECT_EQ(res->body.find("67108864"), std::string::npos);  // not the body-size limit
  const std::string small = R"({"example": ")" + ex().name() + R"(", "validateOnly": true})";
  res = http_->Post("/v1/runs", small, "application/json; charset=utf-8");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
}

// Part 3: traversal and control characters in artifact names are 400 naming the field `name` (main: 404
// "no route" for "..%2F..", and "slosh.pvd%00.txt" opened slosh.pvd).
TEST_F(GatewayDefects, BadArtifactNamesAre400NamingTheField) {
  const std::string id = any_run();
  if (id.empty()) GTEST_SKIP() << "no rig example";
  for (const std::string name : {"..%2F..%2Fetc%2Fpasswd", "slosh.pvd%00.txt", "a%0Ab"}) {
    auto res = http_->Get(("/v1/runs/" + id + "/artifacts/" + name).c_str());
    ASSERT_TRUE(res) << name;
    EXPECT_EQ(res->status, 400) << name << ": " << res->body;
    EXPECT_NE(res->body.find("\"field\":\"name\""), std::string::npos) << name << ": " << res->body;
  }
}

// Part 3: 64 half-open connections stalled /healthz for 4.4 s on main (a fixed pool of 64 threads, each held
// by an idle socket until cpp-httplib's 5 s keep-alive wait ends; measured again here: 128 idle sockets,
// 1.6 s). With 128 idle sockets /healthz answers within 0.5 s.
TEST_F(GatewayDefects, IdleConnectionsDoNotStarveHealthz) {
  std::vector<int> idle;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(h_->server().http_port()));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  for (int i = 0; i < 128; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << std::strerror(errno);
    idle.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // every socket accepted and holding a thread
  httplib::Client c("127.0.0.1", h_->server().http_port());
  c.set_read_timeout(10, 0);
  const auto t0 = std::chrono::steady_clock::now();
  auto res = c.Get("/healthz");
  const double took = seconds_since(t0);
  for (int fd : idle) ::close(fd);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_LT(took, 0.5) << "/healthz took " << took << " s behind 128 idle connections";
  std::printf("/healthz behind 128 idle connections: %.3f s\n", took);
}

// Part 5: `fsdyn watch` on a terminal shows the run's progress as it goes (main drew "[-----] 0.0%  t=0 s"
// until the end: progress was sent only on an idle stream, and a recording run is never idle).
TEST_F(GatewayDefects, WatchOnATerminalShowsTheRunsProgress) {
  if (!have_rig()) GTEST_SKIP() << "no rig example";
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = h_->long_spec(ex(), 4);
  const std::string id = h_->create(req).id();
  int master = -1;
  const std::string cli = fsdyn_cli_path(), addr = h_->server().grpc_address();
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(cli.c_str(), cli.c_str(), "--addr", addr.c_str(), "watch", id.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string screen;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);  // EIO once the child has exited
    if (n <= 0) break;
    screen.append(buf, static_cast<size_t>(n));
  }
  ::close(master);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << screen;
  // Redrawn lines: "\r\033[K[####------...] 42.0%  t=1.23 s  eta 2.1s". At least one between 1 % and 99 %
  // with a simulated time above 0, and the fractions never go back.
  const std::regex line(R"(\] +([0-9.]+)%  t=([0-9.e+-]+) s)");
  int between = 0;
  double last = -1;
  for (auto it = std::sregex_iterator(screen.begin(), screen.end(), line); it != std::sregex_iterator(); ++it) {
    const double f = std::stod((*it)[1]), t = std::stod((*it)[2]);
    if (f >= 1 && f <= 99 && t > 0) ++between;
    EXPECT_GE(f, last);
    last = f;
  }
  EXPECT_GE(between, 1) << screen;
}

}  // namespace
}  // namespace fsdyn::integration
