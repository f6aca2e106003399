// The rigid SATELL rig with CFD tanks (docs/rig_cfd.md): fast checks of the rigid-body model, the frozen
// limit, the coupling's sub-iterations and the early motion against the pendulum-analogy rig.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/common/memory_context.h"
#include "solvers/couple/rig_cfd.h"
#include "solvers/couple/rig_cfd_cases.h"
#include "solvers/couple/rig_cfd_equivalents.h"
#include "solvers/rig/rig_model.h"
#include "solvers/rig/simulate.h"
#include "tests/couple/rig_cfd_signals.h"

namespace fsdyn::couple {
namespace {

// lambda1, lambda2 of a rig::run_rig run at the coupled solver's times.
struct RigRun {
  std::vector<double> t, l1, l2;
};
RigRun run_pendulum_model(const rig::RigParams& rp) {
  MemoryContext ctx;
  const SolverOutcome out = rig::run_rig(rp, ctx);
  EXPECT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  return {ctx.times(), ctx.series("lambda1"), ctx.series("lambda2")};
}

TEST(RigCfdBody, EquationsMatchTheRigModel) {
  // Reference: solvers/rig/rig_model.h (checked against the SymPy golden state, test K6) with negligible
  // pendulums; its psi/lambda block must equal the Newton-Euler body of rig_cfd_body.h.
  const RigCfdParams p = s2_cfd_rig(8);
  rig::RigParams rp;
  rp.upper_mass = p.upper_mass;
  rp.cg_height = p.cg_height;
  rp.i_xx = p.i_xx;
  rp.i_yy = p.i_yy;
  rp.i_zz = p.i_zz;
  rp.shaft_inertia = p.shaft_inertia;
  rp.hinge_radius = p.tank_arm;
  rp.hinge_height = p.tank_height;
  rp.pendulum_mass = 1e-14;
  rp.pendulum_length = 0.05;
  rp.gravity = p.gravity;
  const rig::RigModel model(rp);
  rig::Vec7 q, qd;
  q << 0.3, 0.05, -0.03, -1.2, 0.1, 1.3, -0.05;
  qd << 10.5, 0.1, -0.2, 0.3, -0.1, 0.05, 0.2;
  rig::Dynamics d;
  model.evaluate(q, qd, &d);
  const RigidMass body = RigidMass::from_centre(p.upper_mass, Vec3(0, 0, p.cg_height),
                                                Vec3(p.i_xx, p.i_yy, p.i_zz).asDiagonal());
  const BodyEquations e = body_equations(body, joint_kinematics(q.head<3>(), qd.head<3>()), p.gravity, p.shaft_inertia);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(e.bias[a], d.bias[a], 1e-10 * d.bias.head<3>().norm()) << a;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.mass(a, c), d.mass(a, c), 1e-12 * d.mass(0, 0)) << a << c;
  }
}

TEST(RigCfdFrozen, FrozenOptionMovesAsTheRigidRig) {
  // Frozen limit (docs/rig_cfd.md "Checks"): the liquid held rigid must give the motion of the rigid rig with
  // the liquid's mass and inertia added, run independently by rig::run_rig (Dormand-Prince, 1e-10).
  // Tolerance 2e-6 rad over 3 s: RK4 at 2.5 ms on a motion of period ~4 s.
  RigCfdParams p = s2_cfd_rig(6);
  p.freeze_liquid = true;
  p.end_time = 3;
  RigCfdSolver solver(p);
  ASSERT_TRUE(solver.settle());
  RigidMass liquid;
  for (const TankLiquid& t : solver.tanks()) liquid += t.rigid_mass();
  rig::RigParams rp;
  ASSERT_TRUE(frozen_rig(p, liquid, &rp));
  rp.end_time = p.end_time;
  rp.sample_rate = 100;
  const RigRun ref = run_pendulum_model(rp);
  double worst = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    ASSERT_TRUE(solver.step());
    const double t = solver.state().t;
    worst = std::max({worst, std::abs(solver.state().q[1] - testing::interpolate(ref.t, ref.l1, t)),
                      std::abs(solver.state().q[2] - testing::interpolate(ref.t, ref.l2, t))});
  }
  EXPECT_LT(worst, 2e-6);
  // The motion is not trivial: lambda1 leaves 0.05 rad by more than 0.03 (the S2 nutation).
  EXPECT_GT(std::abs(solver.state().q[1] - 0.05) + std::abs(solver.state().q[2] - 0.05), 0.03);
}

}  // namespace
}  // namespace fsdyn::couple
