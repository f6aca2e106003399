// Shared by the service benchmarks: start a real fsdynd on loopback with a temporary database (the
// integration tests' ServerProcess), find the tiny run to submit (the rig example), make runs of a chosen
// size, and print a figure with its ratio to the issue-2 target.
//
// Invariants: a BenchServer that constructed has a live server, stopped by its destructor.
// Thread safety: the connection is thread-safe; the rest is for the main thread.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "client/connection.h"
#include "fsdyn/v1/runs.grpc.pb.h"
#include "tests/integration/process.h"

namespace fsdyn::bench {

class BenchServer {
 public:
  // Exits the process with a message when fsdynd does not start.
  explicit BenchServer(int workers = 2, std::vector<std::string> extra = {});
  fsdyn::client::Connection& conn() { return *conn_; }
  std::string address() const { return server_->grpc_address(); }

  // The rig example, or exits with code 0 and a "skipped" message when this build has no rig kind.
  fsdyn::v1::Example rig_example();
  // Creates `spec` and waits for it to end; exits on failure.
  fsdyn::v1::Run run_to_end(const fsdyn::v1::RunSpec& spec);
  // The example stretched so that its first channel stores at least `samples` samples.
  fsdyn::v1::RunSpec spec_with_samples(const fsdyn::v1::Example& ex, double samples);

 private:
  integration::TempDir tmp_;
  std::unique_ptr<integration::ServerProcess> server_;
  std::unique_ptr<fsdyn::client::Connection> conn_;
};

// The example's spec with its simulated end time scaled (see tests/integration/harness.h).
fsdyn::v1::RunSpec scale_end_time(const fsdyn::v1::RunSpec& spec, double factor);

// Prints "<name>: <value> <unit>  (target <target> <unit>; ratio <value/target>, <meets|misses> the target)".
// higher_is_better chooses the direction of "meets".
void print_figure(const std::string& name, double value, const std::string& unit, double target,
                  bool higher_is_better);

}  // namespace fsdyn::bench
