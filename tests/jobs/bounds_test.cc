// Issue 14: runs that cannot end or cannot be computed are refused before they are queued. A spec's estimate
// is a finite bound on steps, samples and stored bytes or the spec is refused RESOURCE_EXHAUSTED (413) naming
// the bound (jobs/prepare.h, docs/design.md "Bounded runs"); container sizes have a range
// (SloshParams::kMaxContainerSize, docs/slosh.md "Ranges").
#include <gtest/gtest.h>

#include <cmath>

#include "jobs/kinds.h"
#include "tests/jobs/spec_helpers.h"

namespace fsdyn::jobs {
namespace {

using testing::example;
using testing::parse;

std::set<std::string> fields(const Status& st) {
  std::set<std::string> out;
  for (const auto& v : st.field_violations) out.insert(v.field);
  return out;
}

// On the main of issue 14 this spec was queued: its estimate capped the steps at max_steps (2e6) and the run
// recorded every step until the 24 h wall-time limit.
TEST(Bounds, SloshEndTime1e308WithoutOutputIsRefusedNamingMaxSteps) {
  const auto spec = parse(R"({"slosh": {"end_time": 1e308, "box": {"length": 1, "height": 0.5},
                               "grid": {"nx": 20, "ny": 10}, "fill": {"depth": 0.25}}})");
  const StatusOr<PreparedRun> p = slosh_job_kind().prepare(spec);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code, Status::Code::kResourceExhausted);
  EXPECT_EQ(p.status().exhaustion, Status::Exhaustion::kTooLarge);
  EXPECT_EQ(p.status().quota_subject, "slosh.numerics.max_steps");
  // The same run shortened to what max_steps allows is accepted, with every figure bounded.
  auto shorter = spec;
  shorter.mutable_slosh()->set_end_time(10);
  const StatusOr<PreparedRun> q = slosh_job_kind().prepare(shorter);
  ASSERT_TRUE(q.ok()) << q.status().message;
  EXPECT_LE(q->estimate.steps, 2e6);
  EXPECT_LE(q->estimate.samples, (2e6 + 1) * 27);
  EXPECT_EQ(q->estimate.stored_bytes, 16 * q->estimate.samples);
}

// On main this box was accepted and FAILED at step 1 with a non-finite velocity.
TEST(Bounds, SloshBoxOf1e308IsRefusedNamingTheField) {
  const auto spec = parse(R"({"slosh": {"end_time": 1, "box": {"length": 1e308, "height": 1e308},
                               "grid": {"nx": 20, "ny": 10}, "fill": {"depth": 0.25}}})");
  const StatusOr<PreparedRun> p = slosh_job_kind().prepare(spec);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code, Status::Code::kInvalidArgument);
  const auto f = fields(p.status());
  EXPECT_TRUE(f.count("slosh.box.length"));
  EXPECT_TRUE(f.count("slosh.box.height"));
  // 100 m (the range's end) is accepted.
  auto ok = parse(R"({"slosh": {"end_time": 1, "box": {"length": 100, "height": 50},
                      "grid": {"nx": 20, "ny": 10}, "fill": {"depth": 25}}})");
  EXPECT_TRUE(slosh_job_kind().prepare(ok).ok());
}

// Every kind: an end time of 1e308 s is refused (a violation or a bound), never queued with an estimate.
TEST(Bounds, EveryKindRefusesAnEndlessRun) {
  struct Case {
    const char* example;
    void (*set_end)(fsdyn::v1::RunSpec&);
  };
  const Case cases[] = {
      {"rig/seed_nominal", [](fsdyn::v1::RunSpec& s) { s.mutable_rig()->set_end_time(1e308); }},
      {"flex/spinup_60rpm", [](fsdyn::v1::RunSpec& s) { s.mutable_flex()->set_end_time(1e308); }},
      {"slosh/seed_h1_coarse", [](fsdyn::v1::RunSpec& s) { s.mutable_slosh()->set_end_time(1e308); }},
      {"slosh/broken_dam_80x20", [](fsdyn::v1::RunSpec& s) { s.mutable_slosh()->set_end_time(1e308); }},
      {"swim/table1_i", [](fsdyn::v1::RunSpec& s) { s.mutable_swim()->mutable_time()->set_end_time(1e308); }},
  };
  for (const auto& c : cases) {
    fsdyn::v1::RunSpec spec = example(c.example);
    const JobKind* kind = find_job_kind(spec.kind_case());
    if (!kind) continue;
    ASSERT_TRUE(kind->prepare(spec).ok()) << c.example;
    c.set_end(spec);
    const StatusOr<PreparedRun> p = kind->prepare(spec);
    ASSERT_FALSE(p.ok()) << c.example << " was accepted with " << p->estimate.steps << " steps";
    EXPECT_TRUE(p.status().code == Status::Code::kResourceExhausted || p.status().code == Status::Code::kInvalidArgument)
        << c.example;
    if (p.status().code == Status::Code::kResourceExhausted) {
      EXPECT_FALSE(p.status().quota_subject.empty()) << c.example;
    }
  }
}

// No example is queued with an estimate that is not a finite number.
TEST(Bounds, EstimatesAreFiniteOrRefused) {
  for (const auto& e : examples::embedded_examples()) {
    fsdyn::v1::RunSpec spec = parse(std::string(e.json));
    const JobKind* kind = find_job_kind(spec.kind_case());
    if (!kind) continue;
    const StatusOr<PreparedRun> p = kind->prepare(spec);
    if (!p.ok()) continue;
    for (double x : {p->estimate.steps, p->estimate.samples, p->estimate.stored_bytes, p->estimate.memory_bytes,
                     p->estimate.cells})
      EXPECT_TRUE(std::isfinite(x)) << e.name;
  }
}

}  // namespace
}  // namespace fsdyn::jobs
