// The `rig` job with a CFD liquid (RigSpec.cfd_liquid, jobs/rig/cfd_liquid_convert.h; docs/rig_cfd.md): every
// examples/rig_cfd case file parses, validates and has an estimate; bad input is refused with every violation
// named by its RigSpec path; the job's conversion gives back the dry structure of the C++ seed case (the
// analogy's non-slosh masses added by spherical_tank and removed again); a short frozen run records its
// channels through the job.
#include <set>
#include <string>

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"
#include "solvers/couple/rig_cfd_cases.h"

namespace fsdyn::jobs {
namespace {

fsdyn::v1::RunSpec parse(std::string_view json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(std::string(json), &spec);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return spec;
}

fsdyn::v1::RunSpec example(const std::string& name) {
  for (const auto& e : fsdyn::examples::embedded_examples())
    if (e.name == name) return parse(e.json);
  ADD_FAILURE() << "no example " << name;
  return {};
}

std::set<std::string> violated(const fsdyn::v1::RunSpec& spec) {
  FieldViolations v;
  find_job_kind(spec.kind_case())->validate(spec, v);
  std::set<std::string> s;
  for (const auto& f : v.list()) s.insert(f.field);
  return s;
}

TEST(RigCfdJob, EveryExampleValidatesAndIsEstimated) {
  int n = 0;
  for (const auto& e : fsdyn::examples::embedded_examples()) {
    if (!std::string(e.name).starts_with("rig_cfd/")) continue;
    ++n;
    const fsdyn::v1::RunSpec spec = parse(e.json);
    ASSERT_TRUE(spec.has_rig() && spec.rig().has_cfd_liquid()) << e.name;
    EXPECT_TRUE(violated(spec).empty()) << e.name << ": " << *violated(spec).begin();
    const ResourceEstimate est = find_job_kind(spec.kind_case())->estimate(spec);
    EXPECT_GT(est.cells, 0) << e.name;
    EXPECT_GT(est.samples, 0) << e.name;
    EXPECT_GT(est.memory_bytes, 45.0 * 8 * est.cells) << e.name;
  }
  EXPECT_GE(n, 5);
}

TEST(RigCfdJob, BadInputNamesEveryField) {
  fsdyn::v1::RunSpec spec = example("rig_cfd/s2_cfd_coarse");
  spec.mutable_rig()->mutable_cfd_liquid()->set_cells_per_radius(2);
  spec.mutable_rig()->mutable_cfd_liquid()->set_coupling_step(0.5);
  spec.mutable_rig()->mutable_cfd_liquid()->set_max_iterations(-1);
  spec.mutable_rig()->mutable_damping()->set_theta1(0.1);
  spec.mutable_rig()->mutable_spin()->set_ramp_time(2);
  const std::set<std::string> got = violated(spec);
  for (const char* want : {"rig.cfd_liquid.cells_per_radius", "rig.cfd_liquid.coupling_step",
                           "rig.cfd_liquid.max_iterations", "rig.damping.theta1", "rig.spin"})
    EXPECT_TRUE(got.count(want)) << want;
  fsdyn::v1::RunSpec no_tank = example("rig_cfd/s2_cfd_coarse");
  no_tank.mutable_rig()->mutable_pendulum()->set_mass(0.5);
  no_tank.mutable_rig()->mutable_pendulum()->set_length(0.05);
  EXPECT_TRUE(violated(no_tank).count("rig.cfd_liquid"));
}

TEST(RigCfdJob, FrozenRunThroughTheJobRecordsTheRig) {
  // The case file's dry structure equals the C++ seed case (couple::s2_cfd_rig, the same numbers to 9
  // digits): the job converts back through the analogy, so a frozen run's lambda after 0.3 s must equal a
  // direct frozen solver run to 1e-6 rad.
  fsdyn::v1::RunSpec spec = example("rig_cfd/s2_cfd_frozen");
  spec.mutable_rig()->set_end_time(0.3);
  MemoryContext ctx;
  const SolverOutcome out = find_job_kind(spec.kind_case())->run(spec, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  ASSERT_GT(ctx.sample_count(), 10u);
  couple::RigCfdParams p = couple::s2_cfd_rig(8);
  p.freeze_liquid = true;
  p.settle_time = 0.5;
  p.end_time = 0.3;
  couple::RigCfdSolver direct(p);
  ASSERT_TRUE(direct.settle());
  while (direct.state().t < 0.3 - 1e-9) ASSERT_TRUE(direct.step());
  EXPECT_NEAR(ctx.series("lambda1").back(), direct.state().q[1], 1e-6);
  EXPECT_NEAR(ctx.series("lambda2").back(), direct.state().q[2], 1e-6);
  EXPECT_NEAR(ctx.summary("dry_mass").number, p.upper_mass, 1e-6 * p.upper_mass);
}

}  // namespace
}  // namespace fsdyn::jobs
