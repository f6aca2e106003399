// The `slosh` job adapter (jobs/slosh_job.cc): every examples/slosh case file parses as RunSpec JSON,
// validates clean and runs (shortened to 0.01 s, fields off, tanks at 8 cells per radius) into a
// MemoryContext with the volume conserved to 1e-8 (spec 7.2 A2); bad specs give every violation with its
// "slosh."-prefixed field path.
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"

namespace fsdyn::jobs {
namespace {

fsdyn::v1::RunSpec parse(const std::string& json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(json, &spec);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return spec;
}

std::set<std::string> violations(const fsdyn::v1::RunSpec& spec) {
  FieldViolations v;
  slosh_job_kind().validate(spec, v);
  std::set<std::string> out;
  for (const auto& x : v.list()) out.insert(x.field);
  return out;
}

TEST(SloshJob, EveryExampleValidatesAndRunsShortened) {
  const JobKind kind = slosh_job_kind();
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FSDYN_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    fsdyn::v1::RunSpec spec = parse(ss.str());
    ASSERT_TRUE(spec.has_slosh()) << entry.path();
    EXPECT_TRUE(violations(spec).empty()) << entry.path() << ": " << *violations(spec).begin();
    auto* s = spec.mutable_slosh();
    s->set_end_time(std::min(s->end_time(), 0.01));
    s->mutable_output()->set_field_interval(0);
    if (!s->has_box()) s->mutable_grid()->set_nx(8);
    ASSERT_TRUE(violations(spec).empty()) << entry.path();
    const ResourceEstimate e = kind.estimate(spec);
    EXPECT_GT(e.cells, 0);
    EXPECT_GT(e.memory_bytes, 0);
    MemoryContext ctx;
    const SolverOutcome out = kind.run(spec, ctx);
    EXPECT_EQ(out.status, SolverStatus::kCompleted) << entry.path() << ": " << out.message;
    EXPECT_NEAR(out.time, s->end_time(), 1e-9) << entry.path();
    ASSERT_GT(ctx.sample_count(), 1u) << entry.path();
    if (s->has_box()) {
      const auto err = ctx.series("volume_error");
      for (double x : err) EXPECT_LT(std::abs(x), 1e-8) << entry.path();
    }
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(SloshJob, BadSpecNamesEveryFieldPath) {
  const auto spec = parse(R"({"slosh": {
    "end_time": -1,
    "box": {"length": 1, "height": 0},
    "grid": {"nx": 1, "ny": 20},
    "liquid": {"density": -1000, "viscosity": 0.001},
    "fill": {"depth": 0.5},
    "motion": {"translation": {"x": {"table": {"times": [0, 2, 1], "values": [0, 1]}}}},
    "probes": [{"name": "Bad Name", "x": 0.5}],
    "numerics": {"cfl": 2}
  }})");
  const auto f = violations(spec);
  for (const char* want : {"slosh.end_time", "slosh.box.height", "slosh.grid.nx", "slosh.liquid.density",
                           "slosh.motion.translation.x.table.times[2]", "slosh.motion.translation.x.table.values",
                           "slosh.probes[0].name", "slosh.numerics.cfl"})
    EXPECT_TRUE(f.count(want)) << want;
  const auto none = parse(R"({"slosh": {"end_time": 1}})");
  EXPECT_TRUE(violations(none).count("slosh.container"));
}

TEST(SloshJob, DivergingRunEndsWithStepAndTime) {
  // A time step forced far above the CFL limit cannot happen (dt is adaptive); a run whose stable step
  // falls below min_dt is the failure the adapter can see: here the step limit.
  auto spec = parse(R"({"slosh": {"end_time": 1, "box": {"length": 1, "height": 1}, "grid": {"nx": 8, "ny": 8},
    "fill": {"depth": 0.5}, "numerics": {"max_steps": 3}}})");
  ASSERT_TRUE(violations(spec).empty());
  MemoryContext ctx;
  const SolverOutcome out = slosh_job_kind().run(spec, ctx);
  EXPECT_EQ(out.status, SolverStatus::kFailed);
  EXPECT_EQ(out.reason, "STEP_LIMIT");
  EXPECT_EQ(out.step, 3);
  EXPECT_GT(out.time, 0);
}

}  // namespace
}  // namespace fsdyn::jobs
