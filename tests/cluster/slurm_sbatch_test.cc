// The sbatch command line of a run, its job id, and the splitting of sweeps into job arrays
// (server/slurm_sbatch.h). References: sbatch(1) of Slurm 22.05 for the option forms (--time in minutes,
// --mem with an M suffix, --signal=B:SIG@SECONDS, --array=FIRST-LAST, --parsable "jobid[;cluster]") and
// MaxArraySize in slurm.conf(5) ("the maximum job array task index value will be one less than MaxArraySize").
#include <gtest/gtest.h>

#include <algorithm>

#include "server/slurm_sbatch.h"

namespace fsdyn::server {
namespace {

BatchJobRequest request() {
  BatchJobRequest r;
  r.run_id = "abc123";
  r.worker = "/opt/fsdyn/bin/fsdyn-worker";
  r.db_path = "/shared/fsdyn.db";
  r.artifact_dir = "/shared/artifacts/abc123";
  r.log_dir = "/shared/logs";
  r.wall_time_ms = 90'000;
  r.cpus = 4;
  r.memory_bytes = 1024.0 * 1024 * 1024;
  return r;
}

bool has(const std::vector<std::string>& argv, const std::string& arg) {
  return std::find(argv.begin(), argv.end(), arg) != argv.end();
}

TEST(SlurmSbatch, RunBecomesOneJobNamedAfterIt) {
  BatchJobRequest r = request();
  r.partition = "short";
  r.account = "proj7";
  const auto argv = sbatch_command(r);
  EXPECT_EQ(argv.front(), "sbatch");
  EXPECT_TRUE(has(argv, "--parsable"));
  EXPECT_TRUE(has(argv, "--job-name=abc123"));
  EXPECT_TRUE(has(argv, "--time=3"));  // 90 s -> 2 minutes, plus one so that fsdyn's own limit acts first
  EXPECT_TRUE(has(argv, "--cpus-per-task=4"));
  EXPECT_TRUE(has(argv, "--mem=1088M"));  // 1024 MiB estimate + 64 MiB for the worker itself
  EXPECT_TRUE(has(argv, "--signal=B:USR1@60"));
  EXPECT_TRUE(has(argv, "--no-requeue"));
  EXPECT_TRUE(has(argv, "--partition=short"));
  EXPECT_TRUE(has(argv, "--account=proj7"));
  EXPECT_TRUE(has(argv, "--output=/shared/logs/abc123-%j.out"));
  EXPECT_FALSE(std::any_of(argv.begin(), argv.end(), [](const std::string& a) { return a.rfind("--array", 0) == 0; }));
  EXPECT_EQ(argv.back(),
            "--wrap=exec '/opt/fsdyn/bin/fsdyn-worker' --db '/shared/fsdyn.db' --artifact-dir "
            "'/shared/artifacts/abc123' --wall-time 90 'abc123'");
}

TEST(SlurmSbatch, NoPartitionOrAccountMeansTheClustersDefaults) {
  const auto argv = sbatch_command(request());
  for (const auto& a : argv) {
    EXPECT_NE(a.rfind("--partition", 0), 0u) << a;
    EXPECT_NE(a.rfind("--account", 0), 0u) << a;
  }
}

TEST(SlurmSbatch, TimeAndMemoryRounding) {
  EXPECT_EQ(batch_time_minutes(60'000), 2);
  EXPECT_EQ(batch_time_minutes(60'001), 3);
  EXPECT_EQ(batch_time_minutes(0), 2);            // never --time=0 (that would mean no limit on some sites)
  EXPECT_EQ(batch_memory_mib(0), 256);            // the floor
  EXPECT_EQ(batch_memory_mib(-5), 256);
  EXPECT_EQ(batch_memory_mib(500.0 * 1024 * 1024), 564);
}

TEST(SlurmSbatch, ArrayTasksEvaluatePointsFromTheOffset) {
  BatchJobRequest r = request();
  r.array_tasks = 250;
  r.point_offset = 1000;
  const auto argv = sbatch_command(r);
  EXPECT_TRUE(has(argv, "--array=0-249"));
  EXPECT_TRUE(has(argv, "--output=/shared/logs/abc123-%A_%a.out"));
  EXPECT_NE(argv.back().find("--point-offset 1000 'abc123'"), std::string::npos) << argv.back();
}

TEST(SlurmSbatch, TasksOfSeveralPointsSayHowMany) {
  BatchJobRequest r = request();
  r.array_tasks = 20;
  r.point_offset = 0;
  r.points_per_task = 50;
  EXPECT_NE(sbatch_command(r).back().find("--point-offset 0 --points-per-task 50 'abc123'"), std::string::npos);
  r.points_per_task = 1;  // the default says nothing
  EXPECT_EQ(sbatch_command(r).back().find("--points-per-task"), std::string::npos);
}

TEST(SlurmSbatch, RanksAboveOneLaunchThroughSrun) {
  BatchJobRequest r = request();
  r.ranks = 8;
  const auto argv = sbatch_command(r);
  EXPECT_TRUE(has(argv, "--ntasks=8"));
  EXPECT_EQ(argv.back().rfind("--wrap=exec srun -n 8 '/opt/fsdyn/bin/fsdyn-worker'", 0), 0u) << argv.back();
}

TEST(SlurmSbatch, WordsAreQuotedForTheShell) {
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("it's $HOME `x`"), "'it'\\''s $HOME `x`'");
  BatchJobRequest r = request();
  r.db_path = "/data/o'brien/fsdyn.db";
  EXPECT_NE(batch_job_command(r).find("--db '/data/o'\\''brien/fsdyn.db'"), std::string::npos);
}

TEST(SlurmSbatch, ParsableOutputGivesTheJobId) {
  EXPECT_EQ(parse_sbatch_job_id("1234\n"), "1234");
  EXPECT_EQ(parse_sbatch_job_id("98765;cluster0\n"), "98765");
  EXPECT_EQ(parse_sbatch_job_id("  42  "), "42");
  EXPECT_EQ(parse_sbatch_job_id(""), "");
  EXPECT_EQ(parse_sbatch_job_id("sbatch: error: Batch job submission failed"), "");
  EXPECT_EQ(parse_sbatch_job_id("12ab"), "");
}

TEST(SlurmSbatch, SweepsSplitUnderMaxArraySize) {
  // 1000 points fit one array under the default MaxArraySize 1001 (task ids 0..999 < 1001).
  auto c = split_array(1000, 1001);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].offset, 0);
  EXPECT_EQ(c[0].tasks, 1000);
  c = split_array(2500, 1001);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].tasks, 1001);
  EXPECT_EQ(c[1].offset, 1001);
  EXPECT_EQ(c[1].tasks, 1001);
  EXPECT_EQ(c[2].offset, 2002);
  EXPECT_EQ(c[2].tasks, 498);
  c = split_array(6, 4);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].offset, 4);
  EXPECT_EQ(c[1].tasks, 2);
  EXPECT_TRUE(split_array(0, 4).empty());
  // Every point is covered exactly once, every task id below the limit.
  for (int64_t n : {1, 7, 1001, 1002, 10000})
    for (int64_t max : {1, 3, 1001}) {
      int64_t next = 0;
      for (const auto& k : split_array(n, max)) {
        EXPECT_EQ(k.offset, next);
        EXPECT_LE(k.tasks, max);
        EXPECT_GT(k.tasks, 0);
        next += k.tasks;
      }
      EXPECT_EQ(next, n);
    }
}

}  // namespace
}  // namespace fsdyn::server
