// The `swim` job kind (jobs/swim_job.cc): every examples/swim case file parses, validates and runs, and its
// result equals a direct solver run of the same Table 1 case (reference: solvers/swim/table1.cc, an
// independent transcription of spec 8.2); bad specs name every violated field path; a Newton failure and a
// stop request end the run as documented.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>

#include <set>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"
#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

namespace fsdyn {
namespace {

fsdyn::v1::RunSpec parse(std::string_view json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(std::string(json), &spec);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return spec;
}

std::vector<std::string> paths(const FieldViolations& v) {
  std::vector<std::string> out;
  for (const auto& f : v.list()) out.push_back(f.field);
  return out;
}

TEST(SwimJob, EveryExampleValidatesRunsAndMatchesTheSolver) {
  const jobs::JobKind kind = jobs::swim_job_kind();
  std::set<std::string> seen;
  for (const auto& ex : examples::embedded_examples()) {
    if (ex.name.substr(0, 5) != "swim/") continue;
    const std::string name(ex.name);
    fsdyn::v1::RunSpec spec = parse(ex.json);
    ASSERT_EQ(spec.kind_case(), fsdyn::v1::RunSpec::kSwim) << name;
    FieldViolations v;
    kind.validate(spec, v);
    EXPECT_TRUE(v.empty()) << name << ": " << (v.empty() ? "" : v.list()[0].field + " " + v.list()[0].description);
    const std::string case_name = spec.swim().table1_case();
    EXPECT_EQ(name, "swim/table1_" + case_name);
    seen.insert(case_name);
    const jobs::ResourceEstimate e = kind.estimate(spec);
    EXPECT_GT(e.steps, 0);
    // Shortened run through the adapter...
    spec.mutable_swim()->mutable_time()->set_end_time(0.05);
    spec.mutable_swim()->mutable_output()->set_every_steps(1);
    MemoryContext ctx;
    const SolverOutcome out = kind.run(spec, ctx);
    ASSERT_EQ(out.status, SolverStatus::kCompleted) << name << " " << out.message;
    ASSERT_EQ(ctx.sample_count(), 6u) << name;
    // ...against the solver run on the C++ transcription of the same case: same arithmetic, equal results.
    swim::SwimParams p = *swim::table1_case(case_name);
    p.end_time = 0.05;
    swim::Swimmer sw(p);
    for (int s = 0; s < 5; ++s) ASSERT_TRUE(sw.step());
    const auto r = sw.model().chain.centres(sw.q());
    for (int k = 0; k < p.elements; ++k) {
      const std::string kk = std::to_string(k + 1);
      EXPECT_EQ(ctx.value("x_" + kk, 5), r[k].x()) << name;
      EXPECT_EQ(ctx.value("y_" + kk, 5), r[k].y()) << name;
      EXPECT_EQ(ctx.value("theta_" + kk, 5), sw.q()[2 + k]) << name;
    }
    EXPECT_EQ(ctx.value("work", 5), sw.work()) << name;
  }
  EXPECT_EQ(seen.size(), 12u);
  for (const auto& c : swim::table1_case_names()) EXPECT_TRUE(seen.count(c)) << c;
}

TEST(SwimJob, BadSpecNamesEveryFieldPath) {
  const fsdyn::v1::RunSpec spec = parse(R"({"swim": {
      "table1_case": "xiii",
      "beam": {"length": -1, "elements": 1, "mass_per_length": 0, "stiffness": {"per_joint": {"values": [5, -1]}}},
      "fluid": {"density": -10, "panels_per_element": 3,
                "outline": {"s_over_l": [0, 0.5, 0.4], "half_width": [0, 0.1, -0.1]}},
      "torque": {"joint_mask": [true, false, true]},
      "time": {"time_step": -0.01, "end_time": 0, "newton_tolerance": 0, "newton_max_iterations": 0},
      "output": {"every_steps": 0}}})");
  FieldViolations v;
  jobs::swim_job_kind().validate(spec, v);
  const std::vector<std::string> got = paths(v);
  const std::set<std::string> got_set(got.begin(), got.end());
  for (const char* want :
       {"swim.table1_case", "swim.beam.length", "swim.beam.elements", "swim.beam.mass_per_length",
        "swim.beam.stiffness.per_joint.values[1]", "swim.fluid.density",
        "swim.fluid.panels_per_element", "swim.fluid.outline.s_over_l[2]", "swim.fluid.outline.half_width[2]",
        "swim.torque.joint_mask", "swim.time.time_step", "swim.time.end_time", "swim.time.newton_tolerance",
        "swim.time.newton_max_iterations", "swim.output.every_steps"})
    EXPECT_TRUE(got_set.count(want)) << "missing violation " << want;
  for (const auto& f : v.list()) {
    EXPECT_FALSE(f.description.empty()) << f.field;
    std::printf("  %s: %s\n", f.field.c_str(), f.description.c_str());
  }
  // Element count 1 and a per-joint list: the size rule is named too when N is valid.
  const fsdyn::v1::RunSpec spec2 =
      parse(R"({"swim": {"beam": {"elements": 4, "stiffness": {"per_joint": {"values": [5, 5]}}}}})");
  FieldViolations v2;
  jobs::swim_job_kind().validate(spec2, v2);
  ASSERT_EQ(v2.list().size(), 1u);
  EXPECT_EQ(v2.list()[0].field, "swim.beam.stiffness.per_joint.values");
}

TEST(SwimJob, NewtonFailureEndsDivergedAfterRecording) {
  // Cap of 1 iteration with an unreachable tolerance: step 1 must fail (t = 0.01 s).
  fsdyn::v1::RunSpec spec =
      parse(R"({"swim": {"table1_case": "i", "time": {"end_time": 1, "newton_tolerance": 1e-30,
                "newton_max_iterations": 1}}})");
  FieldViolations v;
  jobs::swim_job_kind().validate(spec, v);
  ASSERT_TRUE(v.empty());
  MemoryContext ctx;
  const SolverOutcome out = jobs::swim_job_kind().run(spec, ctx);
  EXPECT_EQ(out.status, SolverStatus::kDiverged);
  EXPECT_EQ(out.reason, "SOLVER_DIVERGED");
  EXPECT_EQ(out.step, 1);
  EXPECT_DOUBLE_EQ(out.time, 0.01);
  EXPECT_EQ(ctx.sample_count(), 1u);  // the initial state is recorded
}

TEST(SwimJob, StopRequestEndsPromptly) {
  const fsdyn::v1::RunSpec spec = parse(R"({"swim": {"table1_case": "i"}})");
  MemoryContext ctx;
  ctx.request_stop();
  const SolverOutcome out = jobs::swim_job_kind().run(spec, ctx);
  EXPECT_EQ(out.status, SolverStatus::kStopped);
  EXPECT_EQ(out.step, 0);
}

}  // namespace
}  // namespace fsdyn
