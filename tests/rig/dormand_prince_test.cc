// Tests of the shared Dormand-Prince 5(4) integrator (solvers/common/dormand_prince.h) on problems with exact
// solutions: harmonic oscillator (global error and dense output), exponential growth, event location of a
// known crossing, and the step-count scaling tol^(-1/5) of a 5th-order method (HNW I, II.4).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solvers/common/dormand_prince.h"

namespace fsdyn {
namespace {

DormandPrince::Rhs oscillator() {
  return [](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx[0] = x[1]; dx[1] = -x[0]; };
}

TEST(DormandPrince, HarmonicOscillatorGlobalError) {
  OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  DormandPrince ode(oscillator(), opt);
  ode.reset(0, Eigen::Vector2d(1, 0));
  const double t_end = 20 * std::numbers::pi;  // 10 periods
  while (ode.t() < t_end) ASSERT_EQ(ode.step(t_end), OdeStepStatus::kOk);
  EXPECT_DOUBLE_EQ(ode.t(), t_end);
  EXPECT_NEAR(ode.x()[0], 1.0, 1e-8);
  EXPECT_NEAR(ode.x()[1], 0.0, 1e-8);
}

TEST(DormandPrince, DenseOutputAccurateInsideSteps) {
  OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  DormandPrince ode(oscillator(), opt);
  ode.reset(0, Eigen::Vector2d(1, 0));
  Eigen::VectorXd x(2);
  double err = 0;
  while (ode.t() < 10) {
    ASSERT_EQ(ode.step(10), OdeStepStatus::kOk);
    for (double s : {0.1, 0.37, 0.5, 0.81}) {
      const double t = ode.t_prev() + s * ode.last_step_size();
      ode.interpolate(t, x);
      err = std::max(err, std::abs(x[0] - std::cos(t)));
    }
  }
  EXPECT_LT(err, 1e-8);
}

TEST(DormandPrince, ExponentialGrowthRelativeError) {
  OdeOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  DormandPrince ode([](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx = x; }, opt);
  Eigen::VectorXd x0(1);
  x0[0] = 1;
  ode.reset(0, x0);
  while (ode.t() < 5) ASSERT_EQ(ode.step(5), OdeStepStatus::kOk);
  EXPECT_NEAR(ode.x()[0] / std::exp(5.0), 1.0, 1e-8);
}

TEST(DormandPrince, LocatesCrossingOnDenseOutput) {
  OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  DormandPrince ode(oscillator(), opt);
  ode.reset(0, Eigen::Vector2d(1, 0));
  // x0 = cos t crosses 0.5 at t = pi/3.
  auto g = [](double, const Eigen::VectorXd& x) { return x[0] - 0.5; };
  double t_root = -1;
  while (ode.t() < 2 && t_root < 0) {
    ASSERT_EQ(ode.step(2), OdeStepStatus::kOk);
    double t;
    if (ode.locate_root(g, 1e-13, &t)) t_root = t;
  }
  EXPECT_NEAR(t_root, std::numbers::pi / 3, 1e-9);
}

TEST(DormandPrince, StepCountScalesAsFifthOrder) {
  auto steps = [](double tol) {
    OdeOptions opt;
    opt.rtol = tol;
    opt.atol = tol;
    DormandPrince ode(oscillator(), opt);
    ode.reset(0, Eigen::Vector2d(1, 0));
    while (ode.t() < 50) EXPECT_EQ(ode.step(50), OdeStepStatus::kOk);
    return static_cast<double>(ode.accepted_steps());
  };
  // Five decades of tolerance -> one decade of steps for order 5 (local error ~ h^5 per unit step count).
  const double ratio = steps(1e-11) / steps(1e-6);
  EXPECT_GT(ratio, 7.0);
  EXPECT_LT(ratio, 14.0);
}

TEST(DormandPrince, NonFiniteRightHandSideIsReported) {
  OdeOptions opt;
  DormandPrince ode([](double t, const Eigen::VectorXd&, Eigen::VectorXd& dx) { dx[0] = t > 0.5 ? NAN : 1.0; }, opt);
  Eigen::VectorXd x0(1);
  x0[0] = 0;
  ode.reset(0, x0);
  OdeStepStatus st = OdeStepStatus::kOk;
  while (st == OdeStepStatus::kOk && ode.t() < 1) st = ode.step(1);
  EXPECT_EQ(st, OdeStepStatus::kNonFinite);
  EXPECT_LE(ode.t(), 0.5);
}

}  // namespace
}  // namespace fsdyn
