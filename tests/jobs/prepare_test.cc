// JobKind::prepare (jobs/job_kind.h): one call converts, validates and estimates; its PreparedRun runs the
// input that was validated. Asserted against the kind's own conveniences and a direct run (same arithmetic:
// exact equality).
#include <gtest/gtest.h>

#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"
#include "tests/jobs/spec_helpers.h"

namespace fsdyn::jobs {
namespace {

using testing::example;
using testing::parse;

TEST(Prepare, EveryExamplePreparesWithAFiniteEstimate) {
  int n = 0;
  for (const auto& e : examples::embedded_examples()) {
    const fsdyn::v1::RunSpec spec = parse(std::string(e.json));
    const JobKind* kind = find_job_kind(spec.kind_case());
    if (!kind) continue;  // a kind this build lacks
    const StatusOr<PreparedRun> p = kind->prepare(spec);
    ASSERT_TRUE(p.ok()) << e.name << ": " << p.status().message;
    EXPECT_TRUE(static_cast<bool>(p->run)) << e.name;
    EXPECT_GT(p->estimate.samples, 0) << e.name;
    // stored bytes: a time and a value per sample (jobs/prepare.h)
    EXPECT_EQ(p->estimate.stored_bytes, 16 * p->estimate.samples) << e.name;
    EXPECT_EQ(kind->name, kind_name(spec)) << e.name;
    ++n;
  }
  EXPECT_GE(n, 40);
}

TEST(Prepare, InvalidSpecGivesEveryViolationInOneStatus) {
  const auto spec = parse(R"({"slosh": {"end_time": -1, "box": {"length": 1, "height": 0},
                               "grid": {"nx": 1, "ny": 20}}})");
  const StatusOr<PreparedRun> p = slosh_job_kind().prepare(spec);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code, Status::Code::kInvalidArgument);
  std::set<std::string> fields;
  for (const auto& v : p.status().field_violations) fields.insert(v.field);
  for (const char* want : {"slosh.end_time", "slosh.box.height", "slosh.grid.nx"}) EXPECT_TRUE(fields.count(want)) << want;
}

TEST(Prepare, ThePreparedRunEqualsTheKindsRun) {
  fsdyn::v1::RunSpec spec = example("rig/seed_nominal");
  spec.mutable_rig()->set_end_time(0.5);
  const JobKind* kind = find_job_kind(spec.kind_case());
  ASSERT_NE(kind, nullptr);
  StatusOr<PreparedRun> p = kind->prepare(spec);
  ASSERT_TRUE(p.ok()) << p.status().message;
  MemoryContext a, b;
  ASSERT_EQ(p->run(a).status, SolverStatus::kCompleted);
  ASSERT_EQ(kind->run(spec, b).status, SolverStatus::kCompleted);
  ASSERT_EQ(a.sample_count(), b.sample_count());
  EXPECT_EQ(a.series("lambda1"), b.series("lambda1"));
}

TEST(Prepare, KindNamesComeFromTheSpec) {
  EXPECT_EQ(kind_name(parse(R"({"sweep": {}})")), "sweep");
  EXPECT_EQ(kind_name(fsdyn::v1::RunSpec()), "");
}

}  // namespace
}  // namespace fsdyn::jobs
