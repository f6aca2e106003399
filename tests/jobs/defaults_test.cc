// Issue 14: one value per physical meaning, and the validated and the run values agree; the flexible rig's
// default scheme conserves a free spin's angular momentum (docs/flex.md "Schemes").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"
#include "solvers/common/physical_constants.h"
#include "solvers/flex/flex.h"
#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/tank/tank_run.h"
#include "tests/jobs/spec_helpers.h"

namespace fsdyn::jobs {
namespace {

using testing::example;
using testing::parse;

TEST(Defaults, EverySolverDefaultsToStandardGravityAndOneWater) {
  EXPECT_EQ(kStandardGravity, 9.80665);  // CGPM 1901
  EXPECT_EQ(fsdyn::flex::FlexModel{}.gravity, kStandardGravity);
  EXPECT_EQ(fsdyn::slosh::SloshParams{}.motion.gravity[1], -kStandardGravity);
  EXPECT_EQ(fsdyn::slosh::TankRunSpec{}.spin_up.gravity, kStandardGravity);
  EXPECT_EQ(fsdyn::slosh::SloshParams{}.liquid.density, kWaterDensity);
}

// The liquid's weight on the tank wall (the last row's force_z = -m g for a liquid at rest) of a
// tank whose spec leaves gravity unset equals that of the same spec with standard gravity set: the run uses
// the value the spin-up was validated with (jobs/slosh_job.cc tank_gravity). On main the run took 9.81.
TEST(Defaults, TankSpinUpRunsWithTheGravityItWasValidatedWith) {
  const char* tank = R"({"slosh": {"end_time": 0.002, "sphere": {"radius": 0.05, "fill_fraction": 0.5},
                         "grid": {"nx": 6}, "motion": {%s"spin_up": {"kind": "CAPPED", "final_rpm": 0}}}})";
  auto spec_with = [&](const std::string& gravity) {
    char buf[512];
    std::snprintf(buf, sizeof buf, tank, gravity.c_str());
    return parse(buf);
  };
  auto first_force_z = [](const fsdyn::v1::RunSpec& spec) {
    MemoryContext ctx;
    const SolverOutcome out = slosh_job_kind().run(spec, ctx);
    EXPECT_EQ(out.status, SolverStatus::kCompleted) << out.message;
    return ctx.value("force_z", ctx.sample_count() - 1);
  };
  const double unset = first_force_z(spec_with(""));
  const double standard = first_force_z(spec_with(R"("gravity": {"z": -9.80665}, )"));
  const double seed = first_force_z(spec_with(R"("gravity": {"z": -9.81}, )"));
  EXPECT_EQ(unset, standard);
  EXPECT_NE(unset, seed);
  // And it is the weight: m g with the liquid's mass from the grid (to the cut cells' volume, 2 %).
  const double mass = 1260 * 0.5 * 4.0 / 3 * std::numbers::pi * 0.05 * 0.05 * 0.05;
  EXPECT_NEAR(-unset / (mass * kStandardGravity), 1.0, 0.02);
}

// A free, conservative spin (seed S2's rig and 1 degree tilt spinning freely at 60 rpm: no motor, no
// damping, gravity's torque horizontal) at the examples' 5 ms for 10 s: the default scheme (MONOLITHIC) keeps
// the angular momentum about the vertical to 2e-5 (7.8e-6 measured; Newton tolerance 1e-8 a step); the seed's
// STAGGERED_DIRECT loses 8.8 % (tested above 1 %), first order in dt.
TEST(Defaults, FlexDefaultSchemeConservesAFreeSpinsAngularMomentum) {
  auto drift = [](fsdyn::v1::FlexIntegrator::Scheme scheme) {
    fsdyn::v1::RunSpec spec = example("flex/s2_spinup_tilt_1deg");  // seed S2: 1 degree tilt, no collar
    auto* f = spec.mutable_flex();
    f->set_free_spin(true);
    f->mutable_spin()->set_kind(fsdyn::v1::FlexSpinProfile::CONSTANT);
    f->set_stiffness_damping(0);
    f->set_end_time(10);
    f->set_output_interval(0.5);
    f->mutable_integrator()->set_scheme(scheme);
    f->mutable_integrator()->set_dt(0.005);
    MemoryContext ctx;
    const SolverOutcome out = flex_job_kind().run(spec, ctx);
    EXPECT_EQ(out.status, SolverStatus::kCompleted) << out.message;
    const auto h = ctx.series("spin_momentum");
    return std::abs(h.back() - h.front()) / std::abs(h.front());
  };
  const double by_default = drift(fsdyn::v1::FlexIntegrator::SCHEME_UNSPECIFIED);
  const double staggered = drift(fsdyn::v1::FlexIntegrator::STAGGERED_DIRECT);
  std::printf("relative spin_momentum drift over 10 s at 5 ms: default %.3g, STAGGERED_DIRECT %.3g\n", by_default,
              staggered);
  EXPECT_LT(by_default, 2e-5);
  EXPECT_EQ(by_default, drift(fsdyn::v1::FlexIntegrator::MONOLITHIC));
  EXPECT_GT(staggered, 1e-2);
}

}  // namespace
}  // namespace fsdyn::jobs
