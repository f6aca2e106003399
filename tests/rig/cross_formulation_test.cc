// Spec 6.6 (the seed's SATELL-vs-CAMS check): the production Newton-Euler model against the independent
// particle/dual-number formulation of tests/rig/particle_oracle.h. For S2 and 3S over 10 s from the scenario
// IC, lambda1, lambda2, theta1, phi1 and beta agree to 1e-7 rad.
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solvers/common/dormand_prince.h"
#include "solvers/rig/rig_model.h"
#include "solvers/rig/simulate.h"
#include "tests/rig/particle_oracle.h"
#include "tests/rig/run_helpers.h"
#include "tests/rig/seed_cases.h"

namespace fsdyn::rig {
namespace {

TEST(RigCrossFormulation, MassMatrixAndBiasAgreeAtRandomStates) {
  for (const RigParams& p : {test::s_run(2), test::cams_run(true)}) {
    const RigModel model(p);
    const test::ParticleOracle oracle(p);
    std::array<double, 7> q = {0.3, 0.05, -0.03, -1.2, 0.1, 1.3, -0.05}, qd = {10.5, 0.1, -0.2, 0.3, -0.1, 0.05, 0.2};
    for (int trial = 0; trial < 5; ++trial) {
      for (int i = 0; i < 7; ++i) {
        q[i] += 0.13 * std::sin(3.7 * trial + i);
        qd[i] += 0.4 * std::cos(1.3 * trial + 2 * i);
      }
      Eigen::Matrix<double, 7, 7> mo;
      Eigen::Matrix<double, 7, 1> bo;
      oracle.evaluate(q, qd, &mo, &bo);
      Dynamics d;
      model.evaluate(Vec7(q.data()), Vec7(qd.data()), &d);
      EXPECT_LT((mo - d.mass).cwiseAbs().maxCoeff(), 1e-12 * mo.cwiseAbs().maxCoeff());
      EXPECT_LT((bo - d.bias).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, bo.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(RigCrossFormulation, TrajectoriesAgreeOverTenSeconds) {
  for (bool three_s : {false, true}) {
    RigParams p = three_s ? test::cams_run(true) : test::s_run(2);
    p.end_time = 10;
    p.sample_rate = 20;
    p.rtol = 1e-12;
    p.atol = 1e-14;
    const auto prod = test::run(p);
    ASSERT_EQ(prod->outcome.status, SolverStatus::kCompleted);

    const test::ParticleOracle oracle(p);
    std::array<double, 7> q0, qd0;
    initial_state(p, q0.data(), qd0.data());
    auto rhs = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
      std::array<double, 7> q, qd;
      q[0] = p.spin.rate * t;
      qd[0] = p.spin.rate;
      for (int i = 0; i < 6; ++i) { q[i + 1] = x[i]; qd[i + 1] = x[i + 6]; }
      Eigen::Matrix<double, 7, 7> m;
      Eigen::Matrix<double, 7, 1> b;
      oracle.evaluate(q, qd, &m, &b);
      Eigen::Matrix<double, 6, 1> f;
      for (int i = 0; i < 6; ++i) f[i] = -b[i + 1] - p.damping.c[i + 1] * qd[i + 1];
      const Eigen::Matrix<double, 6, 1> a = m.bottomRightCorner<6, 6>().ldlt().solve(f);
      for (int i = 0; i < 6; ++i) { dx[i] = x[i + 6]; dx[i + 6] = a[i]; }
    };
    OdeOptions opt;
    opt.rtol = 1e-12;
    opt.atol = 1e-14;
    DormandPrince ode(rhs, opt);
    Eigen::VectorXd x0(12);
    for (int i = 0; i < 6; ++i) { x0[i] = q0[i + 1]; x0[i + 6] = qd0[i + 1]; }
    ode.reset(0, x0);
    double err = 0;
    Eigen::VectorXd x(12);
    for (std::size_t k = 1; k < prod->ctx.sample_count(); ++k) {
      const double t = prod->ctx.times()[k];
      while (ode.t() < t) ASSERT_EQ(ode.step(p.end_time), OdeStepStatus::kOk);
      ode.interpolate(t, x);
      const double beta = std::acos(std::cos(x[0]) * std::cos(x[1]));
      err = std::max({err, std::abs(x[0] - prod->ctx.value("lambda1", k)), std::abs(x[1] - prod->ctx.value("lambda2", k)),
                      std::abs(x[2] - prod->ctx.value("theta1", k)), std::abs(x[3] - prod->ctx.value("phi1", k)),
                      std::abs(beta - prod->ctx.value("beta", k))});
    }
    EXPECT_LT(err, 1e-7) << (three_s ? "3S" : "S2");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3e", err);
    RecordProperty(three_s ? "max_diff_3S" : "max_diff_S2", buf);
  }
}

}  // namespace
}  // namespace fsdyn::rig
