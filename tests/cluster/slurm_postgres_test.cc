// Slurm + PostgreSQL (docs/operations.md "Cluster", docs/storage.md "Batch jobs"): two fsdynd front-ends
// --executor slurm --store postgresql://... on one database (a schema of its own in the test cluster of the
// CTest fixture "postgres") and the single-node Slurm of the fixture cluster.slurm. A run submitted through
// the `fsdyn` CLI to front-end A runs as a Slurm job whose worker writes to PostgreSQL; front-end B sees it
// RUNNING with samples, streams it to its end (`fsdyn watch`), and both report the same completed run.
// References: the worker's completion marker and job id in the database (read behind the servers' back),
// Slurm's own view of the job (squeue), and the API contracts of proto/fsdyn/v1/runs.proto.
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/integration/harness.h"
#include "tests/storage/backend.h"

namespace fsdyn::integration {
namespace {

using nlohmann::json;

std::string tool(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
  return name;
}

CommandResult cli(Harness& h, std::vector<std::string> args) {
  std::vector<std::string> argv = {fsdyn_cli_path(), "--addr", h.server().grpc_address()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv);
}

TEST(SlurmPostgres, CliRunExecutesAsASlurmJobIntoPostgresAndIsSeenFromASecondFrontEnd) {
  // The fixtures (tests/cluster/CMakeLists.txt) started both services; without them this fails, not skips.
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "SLURM_CONF is unset: run through ctest (fixture cluster.slurm)";
  storage::testing::PostgresTestDatabase db;
  const std::vector<std::string> flags = {"--executor", "slurm", "--poll-interval", "0.2", "--store", db.url()};
  Harness a(flags), b(flags);
  ASSERT_TRUE(a.start());
  ASSERT_TRUE(b.start());
  FSDYN_REQUIRE_KIND(a, "rig", ex);

  std::string text;
  google::protobuf::util::MessageToJsonString(a.long_spec(ex, 10), &text);
  const std::string path = a.dir() + "/long.json";
  std::ofstream(path) << text;
  const CommandResult sub = cli(a, {"submit", path, "-o", "json"});
  ASSERT_EQ(sub.exit_code, 0) << sub.err << a.server().log_tail(4000);
  const std::string id = json::parse(sub.out)["id"];

  // Running on the node, its samples reach B through the database while the job runs.
  fsdyn::v1::Run r = b.wait_state(id, fsdyn::v1::Run::RUNNING, 60);
  ASSERT_EQ(r.state(), fsdyn::v1::Run::RUNNING) << a.server().log_tail(4000);
  for (int i = 0; i < 200 && (r.channels_size() == 0 || r.channels(0).samples() == 0); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    r = b.get(id);
  }
  EXPECT_EQ(r.state(), fsdyn::v1::Run::RUNNING);
  ASSERT_GT(r.channels_size(), 0);
  EXPECT_GT(r.channels(0).samples(), 0);

  // `fsdyn watch` through B streams it to its end.
  const CommandResult w = cli(b, {"watch", id, "-o", "json"});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(json::parse(w.out)["state"], "SUCCEEDED");

  // The worker ended it (its marker, by the job Slurm ran), and both front-ends report the same run.
  storage::detail::PgConn pg(db.url());
  storage::detail::PgResult row =
      pg.exec("SELECT batch_job, batch_marker FROM runs WHERE id = $1", storage::detail::PgParams().text(id));
  ASSERT_EQ(row.rows(), 1);
  const std::string job = row.text(0, 0);
  ASSERT_FALSE(job.empty());
  EXPECT_EQ(row.text(0, 1), "SUCCEEDED by job " + job);
  // The worker's process exits a moment after its marker commits: Slurm says COMPLETED then.
  CommandResult q;
  for (int i = 0; i < 150; ++i) {
    q = run_command({tool("squeue"), "--noheader", "--states=all", "--job=" + job, "--format=%j|%T"});
    if (q.out.find("|RUNNING") == std::string::npos && q.out.find("|COMPLETING") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(q.out, id + "|COMPLETED\n") << q.err;
  const fsdyn::v1::Run on_a = a.get(id), on_b = b.get(id);
  EXPECT_EQ(on_a.state(), fsdyn::v1::Run::SUCCEEDED);
  EXPECT_EQ(on_a.attempt(), 1);
  ASSERT_EQ(on_a.channels_size(), on_b.channels_size());
  ASSERT_GT(on_a.channels_size(), 0);
  EXPECT_EQ(on_a.channels(0).samples(), on_b.channels(0).samples());
  EXPECT_GT(on_a.channels(0).samples(), r.channels(0).samples());
}

}  // namespace
}  // namespace fsdyn::integration
