// What every integration test needs: a server of its own (temporary database, ephemeral ports), a gRPC
// connection to it through the client library, and the runs to drive it with, taken from the server's own
// built-in examples so the tests do not depend on any one solver's spec fields.
//
// Invariants: a Harness that started has a live server; tests that need a job kind the build lacks skip.
// Thread safety: one Harness per test (or suite); its connection is thread-safe.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "client/connection.h"
#include "fsdyn/v1/runs.grpc.pb.h"
#include "tests/integration/process.h"

namespace fsdyn::integration {

class Harness {
 public:
  explicit Harness(std::vector<std::string> extra_flags = {}, int workers = 2);

  // Starts (or restarts, on the same database) the server; false with a message on failure.
  bool start();
  ServerProcess& server() { return *server_; }
  fsdyn::client::Connection& conn() { return *conn_; }
  const std::string& db_path() const { return db_path_; }
  const std::string& dir() const { return tmp_.path(); }

  // The spec of the first built-in example of `kind` ("rig/seed_nominal" first for rig), or nullopt when the
  // server has none (the kind is not in this build).
  std::optional<fsdyn::v1::Example> example_of(const std::string& kind);

  // The example's spec with its simulated end time multiplied by `factor` (the kind message's "end_time",
  // "t_end" or "duration" field), for runs that last long enough to cancel or kill.
  static fsdyn::v1::RunSpec stretched(const fsdyn::v1::RunSpec& spec, double factor);

  // The example stretched so that it runs for about `wall_seconds` on this machine (its factor measured
  // once from a nominal run), for runs that must still be running when a test acts on them.
  fsdyn::v1::RunSpec long_spec(const fsdyn::v1::Example& example, double wall_seconds);

  // Create/Get/Wait helpers that fail the test on RPC errors.
  fsdyn::v1::Run create(const fsdyn::v1::CreateRunRequest& req);
  fsdyn::v1::Run get(const std::string& id);
  // Waits (WaitRun, repeated) until terminal or `seconds` pass; returns the last state seen.
  fsdyn::v1::Run wait_terminal(const std::string& id, double seconds = 120);
  // Polls GetRun until the state is `state` (or terminal), up to `seconds`.
  fsdyn::v1::Run wait_state(const std::string& id, fsdyn::v1::Run::State state, double seconds = 60);

 private:
  TempDir tmp_;
  std::string db_path_;
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<fsdyn::client::Connection> conn_;
  std::vector<std::string> extra_;
  int workers_;
  double nominal_wall_ = -1;  // s, wall time of the nominal example run
};

// Skips the current test unless the server has an example of `kind`; yields the example.
#define FSDYN_REQUIRE_KIND(harness, kind, var)                                                      \
  auto var##_opt = (harness).example_of(kind);                                                      \
  if (!var##_opt) GTEST_SKIP() << "no " << (kind) << " example on this server: kind not built yet"; \
  const fsdyn::v1::Example& var = *var##_opt

bool is_terminal(fsdyn::v1::Run::State s);


// A test suite whose tests share one fsdynd, started once for the suite, and the server's rig example when it
// has one. GoogleTest runs suites one after another, so the shared statics serve each suite in turn.
class SharedServerSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    h_ = new Harness();
    if (h_->start()) ex_ = new std::optional<fsdyn::v1::Example>(h_->example_of("rig"));
  }
  static void TearDownTestSuite() {
    delete ex_;
    delete h_;
    ex_ = nullptr;
    h_ = nullptr;
  }
  void SetUp() override {
    if (h_ == nullptr || !h_->server().running()) GTEST_SKIP() << "fsdynd did not start";
  }
  bool have_rig() const { return ex_ != nullptr && ex_->has_value(); }
  const fsdyn::v1::Example& ex() const { return **ex_; }

  inline static Harness* h_ = nullptr;
  inline static std::optional<fsdyn::v1::Example>* ex_ = nullptr;
};

}  // namespace fsdyn::integration
