// Rig checks G2, G3 and C6 of docs/reference/flexible-rig.md 6.4-6.5. References: the spec's section 5.6 [D]
// plausibility numbers from an independent FE of the same idealization (rigid arm, 5 mm rods, rigid 1.96 kg
// box tank, tilt shared): flare 3.36 Hz, twist 5.7 Hz (bending only), sway 8.98 Hz, static 60 rpm tank-centre
// displacement 23.1 mm; the experiment (seed 2.3): 19 mm at 60 rpm, tolerance 30 %. C6: exact mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/flex/flex.h"
#include "solvers/flex/modal.h"
#include "solvers/flex/seed_rig.h"

namespace fsdyn::flex {
namespace {

FlexModel idealized_rig() {
  SeedRigOptions o;
  o.rigid_arm = true;
  o.rod_elements = 8;
  o.tank_mass = 1.96;
  FlexModel m = seed_rig(o);
  return m;
}

bool has_mode_near(const ModalResult& r, double hz, double tol) {
  for (const auto& md : r.modes)
    if (std::abs(md.frequency_hz - hz) <= tol * hz) return true;
  return false;
}

TEST(Rig, G2CollarNonSpinningModes) {
  FlexModel m = idealized_rig();
  m.gravity = 0;
  const AssembledModel am = assemble(m);
  const ModalResult r = modal_analysis(am, 0.0, {true, true, true});
  std::printf("G2 lowest modes (Hz):");
  for (int i = 0; i < 8; ++i) std::printf(" %.3f", r.modes[i].frequency_hz);
  std::printf("\n");
  EXPECT_NEAR(r.modes[0].frequency_hz, 3.36, 0.02 * 3.36);
  EXPECT_TRUE(has_mode_near(r, 5.7, 0.02)) << "twist";
  EXPECT_TRUE(has_mode_near(r, 8.98, 0.02)) << "sway";
}

TEST(Rig, G3SteadySixtyRpmTankDisplacement) {
  FlexModel m = idealized_rig();
  const AssembledModel am = assemble(m);
  const ModalResult r = modal_analysis(am, 2 * std::numbers::pi, {true, true, true});
  const int tank = am.body_index("tank1");
  const double radial = (am.bodies[tank].frame.translation * r.equilibrium.tail(am.n)).x();
  std::printf("G3 tank-centre radial displacement at 60 rpm: %.2f mm (spec [D] 23.1, experiment 19)\n", 1e3 * radial);
  EXPECT_NEAR(radial, 0.019, 0.3 * 0.019);
  EXPECT_NEAR(radial, 0.0231, 0.05 * 0.0231);  // the spec's independent FE, 5 %
}

TEST(Rig, C6SymmetricRigStaysSymmetric) {
  FlexParams p;
  p.model = seed_rig({});
  p.spin = {SpinProfile::Kind::kCosineRamp, 2 * std::numbers::pi, 1.0};
  p.tanks.resize(2);
  p.tanks[0].body = "tank1";
  p.tanks[1].body = "tank2";
  p.integrator.dt = 0.005;
  p.end_time = 2.0;
  MemoryContext ctx;
  ASSERT_EQ(run(p, ctx).status, SolverStatus::kCompleted);
  double l = 0, d = 0, rmax = 0;
  for (std::size_t i = 0; i < ctx.sample_count(); ++i) {
    l = std::max({l, std::abs(ctx.value("lambda1", i)), std::abs(ctx.value("lambda2", i))});
    for (const char* c : {".radial", ".tangential", ".vertical"})
      d = std::max(d, std::abs(ctx.value(std::string("tank1") + c, i) - ctx.value(std::string("tank2") + c, i)));
    rmax = std::max(rmax, std::abs(ctx.value("tank1.radial", i)));
  }
  EXPECT_LT(l, 1e-9);
  EXPECT_LT(d, 1e-9);
  EXPECT_GT(rmax, 1e-3);  // the tanks did move
}

}  // namespace
}  // namespace fsdyn::flex

namespace fsdyn::flex {
namespace {

// G4: an elastic arm (placeholder flat bar, spec 7 item 1) adds compliance: flare frequency down, 60 rpm static
// deflection up, monotonically as the arm gets thinner (sensitivity to the illegible section A_1).
TEST(Rig, G4ElasticArmAddsComplianceMonotonically) {
  double last_f = 0, last_u = 1e9;
  std::printf("G4 arm height [mm] -> flare Hz, 60 rpm radial mm:");
  for (double h : {0.0, 0.0254, 0.0127, 0.008}) {  // 0 = rigid arm
    SeedRigOptions o;
    o.rigid_arm = h == 0;
    o.arm_height = h == 0 ? 0.0127 : h;
    o.arm_elements = 2;
    o.rod_elements = 4;
    const AssembledModel am = assemble(seed_rig(o));
    const ModalResult r0 = modal_analysis(am, 0.0, {true, true, true});
    const ModalResult r6 = modal_analysis(am, 2 * std::numbers::pi, {true, true, true});
    const double f = r0.modes[0].frequency_hz;
    const double u = (am.bodies[am.body_index("tank1")].frame.translation * r6.equilibrium.tail(am.n)).x();
    std::printf(" %.1f -> %.3f, %.2f;", 1e3 * h, f, 1e3 * u);
    if (last_f > 0) {
      EXPECT_LT(f, last_f) << h;
      EXPECT_GT(u, last_u) << h;
    }
    last_f = f;
    last_u = u;
  }
  std::printf("\n");
}

TEST(Rig, StopAndDivergenceAreReported) {
  FlexParams p;
  p.model = seed_rig({});
  p.spin = {SpinProfile::Kind::kCosineRamp, 2 * std::numbers::pi, 1.0};
  p.end_time = 1.0;
  MemoryContext stopped;
  stopped.request_stop();
  const SolverOutcome s = run(p, stopped);
  EXPECT_EQ(s.status, SolverStatus::kStopped);
  EXPECT_GE(stopped.sample_count(), 1u);  // the initial state is recorded
  // Seed mode spin-up beam above its first chordwise frequency grows without bound (R4): run long enough to
  // leave the physical range and expect SOLVER_DIVERGED with the step and time, after recording.
  FlexParams b;
  BeamMember bm;
  bm.name = "beam";
  bm.length = 10;
  bm.section = {7e10, 3000, 4e-4, 2e-7, 2e-7};
  bm.elements = 4;
  b.model.beams.push_back(bm);
  b.model.joints.push_back({JointType::kClamp, "beam", {kHub}});
  b.model.gravity = 0;
  b.collar = true;
  b.spin = {SpinProfile::Kind::kCosineRamp, 8.0, 1.0};  // the angular acceleration seeds the chordwise mode
  b.integrator.dt = 0.01;
  b.end_time = 200;
  MemoryContext c;
  const SolverOutcome d = run(b, c);
  EXPECT_EQ(d.status, SolverStatus::kDiverged);
  EXPECT_EQ(d.reason, "SOLVER_DIVERGED");
  EXPECT_GT(d.step, 0);
  EXPECT_NEAR(d.time, d.step * 0.01, 1e-9);
  EXPECT_GT(c.sample_count(), 10u);
  EXPECT_GT(std::abs(c.series("beam.tip_v").back()), 100.0);
}

}  // namespace
}  // namespace fsdyn::flex
