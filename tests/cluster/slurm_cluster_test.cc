// fsdynd --executor slurm on a real single-node Slurm 22.05 (started by tests/cluster/start_slurm.sh as a
// CTest fixture; SLURM_CONF points at it): runs submitted through the `fsdyn` CLI execute as batch jobs named
// after the run, stream live from the shared store, and end; a sweep runs as job arrays; `fsdyn cancel` ends
// the job; a killed worker or an operator's scancel never leaves a run stuck. References: the state mapping of
// docs/operations.md "Cluster", Slurm's own view of the job (squeue), and the worker's completion marker in
// the database.
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/integration/harness.h"

namespace fsdyn::integration {
namespace {

using nlohmann::json;

// A Slurm program by its name on PATH (the harness's run_command takes a path).
std::string tool(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
  return name;
}

// runs.batch_job and runs.batch_marker of a run, read from the database file itself.
std::pair<std::string, std::string> batch_columns(const std::string& db_path, const std::string& id) {
  sqlite3* db = nullptr;
  std::pair<std::string, std::string> out;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 5000);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT batch_job, batch_marker FROM runs WHERE id = ?", -1, &s, nullptr);
    sqlite3_bind_text(s, 1, id.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(s) == SQLITE_ROW) {
      out.first = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
      out.second = reinterpret_cast<const char*>(sqlite3_column_text(s, 1));
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return out;
}

// "JOBID|STATE" lines of every job (and array task) named `name`, as Slurm lists them.
std::vector<std::pair<std::string, std::string>> slurm_jobs_named(const std::string& name) {
  const CommandResult r = run_command({tool("squeue"), "--noheader", "--array", "--states=all", "--name=" + name, "--format=%i|%T"});
  std::vector<std::pair<std::string, std::string>> jobs;
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    const auto bar = line.find('|');
    if (bar != std::string::npos) jobs.emplace_back(line.substr(0, bar), line.substr(bar + 1));
  }
  return jobs;
}

class SlurmClusterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The fixture (tests/cluster/CMakeLists.txt) started the cluster; without it these tests fail, not skip.
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "SLURM_CONF is unset: run through ctest (fixture cluster.slurm)";
    h_ = new Harness({"--executor", "slurm", "--poll-interval", "0.2", "--slurm-max-array-size", "4"});
    ASSERT_TRUE(h_->start());
    ex_ = new std::optional<fsdyn::v1::Example>(h_->example_of("rig"));
    ASSERT_TRUE(ex_->has_value()) << "no rig example";
  }
  static void TearDownTestSuite() {
    delete ex_;
    delete h_;
  }
  CommandResult cli(std::vector<std::string> args) {
    std::vector<std::string> argv = {fsdyn_cli_path(), "--addr", h_->server().grpc_address()};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_command(argv);
  }
  // A rig run lasting about `seconds` of wall time, submitted through the CLI; its id.
  std::string submit_long(double seconds) {
    const fsdyn::v1::RunSpec spec = h_->long_spec(**ex_, seconds);
    std::string text;
    google::protobuf::util::MessageToJsonString(spec, &text);
    const std::string path = h_->dir() + "/long.json";
    std::ofstream(path) << text;
    const CommandResult r = cli({"submit", path, "-o", "json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out)["id"];
  }
  static std::string server_log() { return h_->server().log_tail(6000); }

  inline static Harness* h_ = nullptr;
  inline static std::optional<fsdyn::v1::Example>* ex_ = nullptr;
};

TEST_F(SlurmClusterTest, CliSubmitRunsAsASlurmJobAndCompletesWithTheWorkersMarker) {
  const CommandResult r = cli({"submit", "--example", (*ex_)->name(), "--wait", "-o", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << server_log();
  const json run = json::parse(r.out);
  EXPECT_EQ(run["state"], "SUCCEEDED");
  const std::string id = run["id"];
  const auto [job, marker] = batch_columns(h_->db_path(), id);
  ASSERT_FALSE(job.empty());
  EXPECT_EQ(marker, "SUCCEEDED by job " + job);  // the worker ended the run, not the server
  const auto jobs = slurm_jobs_named(id);       // job name = run id
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].first, job);
  EXPECT_EQ(jobs[0].second, "COMPLETED");
  EXPECT_GT(std::stoll(run["channels"][0]["samples"].get<std::string>()), 100);  // int64 is a JSON string
}

TEST_F(SlurmClusterTest, SamplesStreamLiveFromTheNodeWhileTheJobRuns) {
  const std::string id = submit_long(10);
  fsdyn::v1::Run r = h_->wait_state(id, fsdyn::v1::Run::RUNNING, 30);
  ASSERT_EQ(r.state(), fsdyn::v1::Run::RUNNING) << server_log();
  // Samples written by the worker process appear through fsdynd while the job runs.
  // The first samples are seen while the run is RUNNING; if it still runs half a second later (the
  // stretched rig may end early at its collar contact), the count has grown meanwhile.
  int64_t first = 0, second = 0;
  fsdyn::v1::Run::State state_at_first = fsdyn::v1::Run::STATE_UNSPECIFIED;
  for (int i = 0; i < 100 && first == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    r = h_->get(id);
    if (r.channels_size() > 0) first = r.channels(0).samples(), state_at_first = r.state();
  }
  EXPECT_GT(first, 0);
  EXPECT_EQ(state_at_first, fsdyn::v1::Run::RUNNING);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  r = h_->get(id);
  if (r.channels_size() > 0) second = r.channels(0).samples();
  if (r.state() == fsdyn::v1::Run::RUNNING) EXPECT_GT(second, first);
  // `fsdyn watch` follows the stream to its end.
  const CommandResult w = cli({"watch", id, "-o", "json"});
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(json::parse(w.out)["state"], "SUCCEEDED");
}

TEST_F(SlurmClusterTest, ASweepRunsAsJobArraysSplitUnderMaxArraySize) {
  const CommandResult ex = cli({"examples", "show", "rig/sweep_s3_iyy"});
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  json spec = json::parse(ex.out);
  spec["sweep"]["axes"][0]["count"] = 6;  // 6 points, at most 4 tasks per array: arrays of 4 and 2
  const std::string path = h_->dir() + "/sweep.json";
  std::ofstream(path) << spec.dump();
  const CommandResult r = cli({"submit", path, "--wait", "-o", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << server_log();
  const json run = json::parse(r.out);
  EXPECT_EQ(run["state"], "SUCCEEDED");
  const std::string id = run["id"];
  const auto [jobs, marker] = batch_columns(h_->db_path(), id);
  const auto comma = jobs.find(',');
  ASSERT_NE(comma, std::string::npos) << jobs;
  EXPECT_EQ(marker.rfind("SUCCEEDED by job ", 0), 0u);
  const auto tasks = slurm_jobs_named(id);
  ASSERT_EQ(tasks.size(), 6u);  // one task per point
  for (const auto& [task, state] : tasks) EXPECT_EQ(state, "COMPLETED") << task;
  // The gathered map has every point, in order, as the local executor records it (one row per point).
  const CommandResult hist = cli({"history", id, "--channels", "param1,max_real_part", "--format", "csv"});
  ASSERT_EQ(hist.exit_code, 0) << hist.err;
  int rows = 0;
  std::istringstream in(hist.out);
  std::string line;
  while (std::getline(in, line)) rows += !line.empty() && std::isdigit(static_cast<unsigned char>(line[0]));
  EXPECT_EQ(rows, 6) << hist.out;
  bool points_summary = false;
  for (const auto& e : run["summary"])
    if (e["key"] == "points") points_summary = e["number"].get<double>() == 6;
  EXPECT_TRUE(points_summary) << run["summary"].dump();
}

TEST_F(SlurmClusterTest, CancelEndsTheJob) {
  const std::string id = submit_long(30);
  ASSERT_EQ(h_->wait_state(id, fsdyn::v1::Run::RUNNING, 30).state(), fsdyn::v1::Run::RUNNING) << server_log();
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult c = cli({"cancel", id});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const fsdyn::v1::Run r = h_->wait_terminal(id, 20);
  EXPECT_EQ(r.state(), fsdyn::v1::Run::CANCELLED) << server_log();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10);
  // Slurm ended the job too (the worker stopped at once, so it may even have ended COMPLETED).
  for (int i = 0; i < 50; ++i) {
    const auto jobs = slurm_jobs_named(id);
    if (!jobs.empty() && jobs[0].second != "RUNNING" && jobs[0].second != "COMPLETING") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const auto jobs = slurm_jobs_named(id);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_TRUE(jobs[0].second == "CANCELLED" || jobs[0].second == "COMPLETED") << jobs[0].second;
}

TEST_F(SlurmClusterTest, AKilledWorkerEndsTheRunFailedWithTheSlurmState) {
  const std::string id = submit_long(30);
  ASSERT_EQ(h_->wait_state(id, fsdyn::v1::Run::RUNNING, 30).state(), fsdyn::v1::Run::RUNNING) << server_log();
  const std::string job = batch_columns(h_->db_path(), id).first;
  // The worker is the job's batch process (exec): SIGKILL it, as the OOM killer or a crash would.
  const CommandResult pids = run_command({tool("scontrol"), "listpids", job});
  pid_t worker = 0;
  std::istringstream in(pids.out);
  std::string pid_text, rest;
  while (in >> pid_text && std::getline(in, rest))
    if (std::isdigit(static_cast<unsigned char>(pid_text[0])) && rest.find("batch") != std::string::npos)
      worker = static_cast<pid_t>(std::stol(pid_text));
  ASSERT_GT(worker, 0) << pids.out << pids.err;
  ASSERT_EQ(::kill(worker, SIGKILL), 0);
  const fsdyn::v1::Run r = h_->wait_terminal(id, 20);
  EXPECT_EQ(r.state(), fsdyn::v1::Run::FAILED) << server_log();
  EXPECT_EQ(r.error().message().find("batch job " + job), 0u) << r.error().message();
  bool slurm_reason = false;
  for (const auto& d : r.error().details()) slurm_reason |= d.value().find("SLURM_FAILED") != std::string::npos;
  EXPECT_TRUE(slurm_reason || r.error().message().find("FAILED") != std::string::npos) << r.error().DebugString();
}

TEST_F(SlurmClusterTest, ScancelKillOfARunningJobRequeuesOrFailsTheRunNeverStuck) {
  const std::string id = submit_long(30);
  ASSERT_EQ(h_->wait_state(id, fsdyn::v1::Run::RUNNING, 30).state(), fsdyn::v1::Run::RUNNING) << server_log();
  const std::string job = batch_columns(h_->db_path(), id).first;
  ASSERT_EQ(run_command({tool("scancel"), "--signal=KILL", job}).exit_code, 0);
  // Within a few poll cycles the run is either FAILED with the reason or back as a new attempt (new job).
  fsdyn::v1::Run r;
  bool settled = false;
  for (int i = 0; i < 100 && !settled; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    r = h_->get(id);
    const std::string now_job = batch_columns(h_->db_path(), id).first;
    settled = r.state() == fsdyn::v1::Run::FAILED || (r.attempt() >= 2 && now_job != job);
  }
  ASSERT_TRUE(settled) << r.DebugString() << server_log();
  if (r.state() == fsdyn::v1::Run::FAILED) {
    EXPECT_NE(r.error().message().find("batch job " + job), std::string::npos) << r.error().message();
  } else {
    ASSERT_EQ(cli({"cancel", id}).exit_code, 0);  // the new attempt runs: end it
    EXPECT_EQ(h_->wait_terminal(id, 20).state(), fsdyn::v1::Run::CANCELLED);
  }
}

TEST_F(SlurmClusterTest, ARestartedServerFollowsTheJobsItLeftRunning) {
  const std::string id = submit_long(3);
  ASSERT_EQ(h_->wait_state(id, fsdyn::v1::Run::RUNNING, 30).state(), fsdyn::v1::Run::RUNNING) << server_log();
  ASSERT_EQ(h_->server().stop(), 0);
  ASSERT_TRUE(h_->start());  // same database: the run is not requeued, its job runs on
  const fsdyn::v1::Run r = h_->wait_terminal(id, 30);
  EXPECT_EQ(r.state(), fsdyn::v1::Run::SUCCEEDED) << r.error().message() << server_log();
  EXPECT_EQ(r.attempt(), 1);
}

}  // namespace
}  // namespace fsdyn::integration
