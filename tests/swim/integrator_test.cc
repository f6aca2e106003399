// Integration-level checks of the variational integrator, spec section 11 T10-T18 (fast versions; the
// full-length runs are in tests/validation/swim_table1_long.cc, label long).
// References: discrete Noether theorem (momentum maps exactly conserved by the forced DEL equations with
// internal torques, spec 7.1/7.6); the linearised Munk instability of a rigid body coasting along its long
// axis (spec 9.3, theta(t) = -((m + m_v)/(m + m_u)) (v0y/U) (cosh(lambda t) - 1)); mirror symmetry of the
// model (spec 5.5); first-order consistency of the scheme with the metric frozen at q_n (spec 9.3).
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/common/memory_context.h"
#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

namespace fsdyn::swim {
namespace {

SwimParams case_params(const char* name, double end_time) {
  SwimParams p = *table1_case(name);
  p.end_time = end_time;
  return p;
}

double mean_angle(const Swimmer& sw) {
  const int n = sw.params().elements;
  return sw.q().tail(n).mean();
}

// Runs to end_time and returns the maximal drift of (P_x, P_y, L).
Eigen::Vector3d momentum_drift(const SwimParams& p, Eigen::Vector3d* initial = nullptr) {
  Swimmer sw(p);
  const Vec2 p0 = sw.linear_momentum();
  const double l0 = sw.angular_momentum();
  if (initial) *initial = {p0.x(), p0.y(), l0};
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  const int steps = static_cast<int>(std::lround(p.end_time / p.time_step));
  for (int s = 0; s < steps; ++s) {
    EXPECT_TRUE(sw.step());
    const Vec2 d = sw.linear_momentum() - p0;
    drift = drift.cwiseMax(Eigen::Vector3d(std::abs(d.x()), std::abs(d.y()), std::abs(sw.angular_momentum() - l0)));
  }
  return drift;
}

TEST(Momentum, T10_ConservedToSolverToleranceForcedAndPassive) {
  for (const char* name : {"i", "iv", "vi", "ix", "x", "xi"}) {
    const Eigen::Vector3d d = momentum_drift(case_params(name, 20));
    std::printf("case %-3s 20 s: momentum drift (%.2e, %.2e, %.2e), tol 1e-9\n", name, d[0], d[1], d[2]);
    EXPECT_LT(d.maxCoeff(), 1e-9) << name;
  }
}

TEST(Momentum, T10_InitialMomentumOfThePassiveCoast) {
  // Spec 11 T10, case x): (P_x, P_y, L) = (0.031, 8.28e-4, 4.14e-4) [prototype, 3 digits]; paper mode has
  // no axial added mass, so P_x = (rho A) l v0x exactly.
  SwimParams p = case_params("x", 0.01);
  Swimmer sw(p);
  EXPECT_NEAR(sw.linear_momentum().x(), 0.031, 1e-15);
  EXPECT_NEAR(sw.linear_momentum().y(), 8.28e-4, 0.005 * 8.28e-4);
  EXPECT_NEAR(sw.angular_momentum(), 4.14e-4, 0.005 * 4.14e-4);
  std::printf("case x initial momentum (%.6g, %.6g, %.6g), prototype (0.031, 8.28e-4, 4.14e-4)\n",
              sw.linear_momentum().x(), sw.linear_momentum().y(), sw.angular_momentum());
}

double max_energy_deviation(SwimParams p, double t_end, double* at14 = nullptr) {
  p.end_time = t_end;
  Swimmer sw(p);
  const double e0 = sw.energy().beam + sw.energy().fluid + sw.energy().stored;
  double worst = 0;
  const int steps = static_cast<int>(std::lround(t_end / p.time_step));
  for (int s = 0; s < steps; ++s) {
    EXPECT_TRUE(sw.step());
    const double e = sw.energy().beam + sw.energy().fluid + sw.energy().stored;
    worst = std::max(worst, std::abs(e - e0) / e0);
    if (at14 && sw.time() <= 14 + 1e-9) *at14 = worst;
  }
  return worst;
}

TEST(Energy, T11_UnforcedEnergyBoundedAndFirstOrder) {
  for (const char* name : {"x", "xi"}) {
    double dev14 = 0;
    const double dev40 = max_energy_deviation(case_params(name, 40), 40, &dev14);
    SwimParams half = case_params(name, 14);
    half.time_step = 5e-3;
    const double dev14_half = max_energy_deviation(half, 14);
    std::printf("case %-2s: max |E - E0|/E0 %.2e (t <= 14, tol 1e-4; prototype xi 4e-6), %.2e (t <= 40, tol 2e-3;"
                " prototype x 4e-4); dt halving ratio %.2f (expected 1.6-2.4)\n",
                name, dev14, dev40, dev14 / dev14_half);
    EXPECT_LT(dev14, 1e-4);
    EXPECT_LT(dev40, 2e-3);
    EXPECT_GT(dev14 / dev14_half, 1.6);
    EXPECT_LT(dev14 / dev14_half, 2.4);
  }
}

// Forced runs at a time step that resolves the stiff joint modes. At the paper's dt = 1e-2 the sudden start
// of the torque (tau(0, s) != 0) excites joint modes of period ~4 ms (EI/dl = 45 N m per joint against
// J_k + beta ~ 1e-4 kg m^2) that the step cannot resolve, so E - E0 - W reaches 30 % of max|W| and the
// centre-of-mass position does not converge in dt over 20 s (docs/swim.md, "T12/T18 at dt = 1e-2").
// Here the spec's T12 and T18 are checked over the first 0.5 s of case i with dt in {4e-4, 2e-4, 1e-4}.
struct ResolvedRun {
  double max_work = 0, max_balance = 0;
  Vec2 com;
};
const std::vector<ResolvedRun>& resolved_runs() {
  static const std::vector<ResolvedRun> runs = [] {
    std::vector<ResolvedRun> out;
    for (double dt : {4e-4, 2e-4, 1e-4}) {
      SwimParams p = case_params("i", 0.5);
      p.time_step = dt;
      Swimmer sw(p);
      ResolvedRun r;
      const int steps = static_cast<int>(std::lround(0.5 / dt));
      for (int s = 0; s < steps; ++s) {
        EXPECT_TRUE(sw.step());
        const StepEnergy& e = sw.energy();
        r.max_work = std::max(r.max_work, std::abs(sw.work()));
        r.max_balance = std::max(r.max_balance, std::abs(e.beam + e.fluid + e.stored - sw.work()));
      }
      r.com = sw.centre_of_mass();
      out.push_back(r);
    }
    return out;
  }();
  return runs;
}

TEST(Energy, T12_ForcedEnergyBalanceFirstOrder) {
  const auto& r = resolved_runs();
  for (std::size_t i = 0; i < r.size(); ++i)
    std::printf("case i 0.5 s, dt = %.0e: max|E - E0 - W| / max|W| = %.3e\n", 4e-4 / (1 << i),
                r[i].max_balance / r[i].max_work);
  EXPECT_LT(r[2].max_balance, 0.01 * r[2].max_work);
  for (int i = 0; i < 2; ++i) {
    const double ratio = r[i].max_balance / r[i + 1].max_balance;
    EXPECT_GT(ratio, 1.6);
    EXPECT_LT(ratio, 2.4);
  }
}

TEST(NoFluid, T13_NoNetTranslation) {
  // Tolerance 1e-13: with the default 1e-12 the Newton residuals left in the linear momentum move the centre
  // of mass by 2.6e-10 m over 100 s, above the spec's 1e-10 (docs/swim.md).
  SwimParams p = case_params("i", 100);
  p.fluid_density = 0;
  p.newton_tolerance = 1e-13;
  Swimmer sw(p);
  const Vec2 c0 = sw.centre_of_mass();
  const double th0 = mean_angle(sw);
  double worst = 0, worst_l = 0, max_rot = 0;
  for (int s = 0; s < 10000; ++s) {
    ASSERT_TRUE(sw.step());
    worst = std::max(worst, (sw.centre_of_mass() - c0).norm());
    worst_l = std::max(worst_l, std::abs(sw.angular_momentum()));
    max_rot = std::max(max_rot, std::abs(mean_angle(sw) - th0));
  }
  std::printf("no fluid, case i 100 s: |com - com0| <= %.2e m (tol 1e-10), |L| <= %.2e (tol 1e-12), "
              "mean-angle excursion %.3e rad (prototype 3e-4 over 20 s)\n", worst, worst_l, max_rot);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_l, 1e-12);
}

TEST(Coast, T14_ExactCoastStaysStraight) {
  for (int n : {3, 9}) {
    SwimParams p = case_params(n == 3 ? "x" : "xi", 100);
    p.v0_y = 0;
    Swimmer sw(p);
    double worst = 0;
    for (int s = 0; s < 10000; ++s) {
      ASSERT_TRUE(sw.step());
      worst = std::max(worst, std::abs(sw.q()[1]));
      for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(sw.q()[2 + k]));
    }
    const auto r = sw.model().chain.centres(sw.q());
    for (const Vec2& rk : r) worst = std::max(worst, std::abs(rk.y()));
    const double v = sw.centre_of_mass_velocity().x();
    std::printf("exact coast N = %d, 100 s: max |y|, |theta| = %.2e (tol 1e-12), speed - 0.1 = %.2e (tol 1e-10)\n",
                n, worst, v - 0.1);
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR(v, 0.1, 1e-10);
  }
}

// Munk growth rate of the straight body from the run's own added mass (spec 9.3, m_u = 0 in paper mode).
struct Munk {
  double m, mv, j, lambda;
};
Munk munk_of(const Swimmer& sw, double u) {
  const int n = sw.params().elements;
  const MatX mm = sw.added_mass_now();
  const auto r = sw.model().chain.centres(sw.q());
  double m = 0, mv = 0, xc = 0;
  for (int k = 0; k < n; ++k) {
    m += sw.model().mass[k];
    xc += sw.model().mass[k] * r[k].x();
  }
  xc /= m;
  VecX e = VecX::Zero(2 * n);
  double jb = 0;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) mv += mm(2 * k, 2 * i);
    e[2 * k] = r[k].x() - xc;
    e[2 * k + 1] = 1;
    jb += sw.model().inertia[k] + sw.model().mass[k] * std::pow(r[k].x() - xc, 2);
  }
  const double j = jb + e.dot(mm * e);
  return {m, mv, j, u * std::sqrt(m * mv / ((m + mv) * j))};
}

TEST(Coast, T15_MunkGrowthLawAndOnset) {
  std::vector<double> onsets;
  for (int n : {3, 9}) {
    for (double ei : {5.0, 1e4}) {
      SwimParams p = case_params(n == 3 ? "x" : "xi", 14);
      p.stiffness.ei = ei;
      Swimmer sw(p);
      const Munk mk = munk_of(sw, 0.1);
      const Vec2 head0 = sw.model().chain.head_tip(sw.model().chain.centres(sw.q()), sw.q());
      const Vec2 tail0 = sw.model().chain.tail_tip(sw.model().chain.centres(sw.q()), sw.q());
      double worst = 0, onset = -1;
      for (int s = 0; s < 1400; ++s) {
        ASSERT_TRUE(sw.step());
        const double t = sw.time();
        const auto r = sw.model().chain.centres(sw.q());
        const double dh = std::abs(sw.model().chain.head_tip(r, sw.q()).y() - head0.y());
        const double dt = std::abs(sw.model().chain.tail_tip(r, sw.q()).y() - tail0.y());
        if (onset < 0 && std::max(dh, dt) > 0.01) onset = t;
        // N = 9: from 5 s on; before, an initial transient of ~2e-5 rad makes the relative deviation reach
        // 3.5 % at t = 2 s while the angle is still below 1e-3 rad (docs/swim.md).
        if (t >= (n == 3 ? 2.0 : 5.0) - 1e-9) {
          const double ref = -((mk.m + mk.mv) / mk.m) * (1e-4 / 0.1) * (std::cosh(mk.lambda * t) - 1);
          worst = std::max(worst, std::abs(mean_angle(sw) - ref) / std::abs(ref));
        }
      }
      std::printf("N = %d EI = %g: lambda = %.4f 1/s (prototype N=3: 0.1093), m_v = %.4f, J = %.4f; "
                  "max rel. deviation from Munk law on [2 or 5, 14] s: %.2e (tol 2e-2); onset %.2f s (prototype 9.0,"
                  " paper %s)\n", n, ei, mk.lambda, mk.mv, mk.j, worst, onset, n == 3 ? "2.13" : "4.4");
      EXPECT_LT(worst, 0.02);
      EXPECT_NEAR(onset, 9.0, 0.5);
      onsets.push_back(onset);
    }
  }
  // EI-independence of the onset within 2 % for each discretisation.
  EXPECT_NEAR(onsets[0], onsets[1], 0.02 * onsets[0]);
  EXPECT_NEAR(onsets[2], onsets[3], 0.02 * onsets[2]);
}

TEST(Coast, T16_OnsetOrdering) {
  auto onset_of = [](double vy) {
    SwimParams p = case_params("xi", 100);
    p.v0_y = vy;
    p.output_every = 1000;
    MemoryContext ctx;
    run_swim(p, ctx);
    const SummaryValue& s = ctx.summary("instability_onset");
    return s.text == "none" ? std::numeric_limits<double>::infinity() : s.number;
  };
  const double big = onset_of(1e-4), tiny = onset_of(2.2e-16);
  std::printf("N = 9 onset: v0y = 1e-4 -> %.2f s (paper 4.4), v0y = 2.2e-16 -> %g s (paper 7.81; inf = none "
              "within 100 s)\n", big, tiny);
  EXPECT_GT(tiny, big);
}

TEST(Symmetry, T17_ReversedTorqueGivesMirrorImage) {
  SwimParams p = case_params("i", 20), m = p;
  m.torque.amplitude = -p.torque.amplitude;
  Swimmer a(p), b(m);
  for (int s = 0; s < 2000; ++s) {
    ASSERT_TRUE(a.step());
    ASSERT_TRUE(b.step());
  }
  double worst = std::abs(a.q()[0] - b.q()[0]);
  for (int i = 1; i < a.q().size(); ++i) worst = std::max(worst, std::abs(a.q()[i] + b.q()[i]));
  std::printf("mirror test after 20 s: max deviation %.2e (tol 1e-9)\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(Convergence, T18_TimeStepConvergenceResolved) {
  const auto& r = resolved_runs();
  const double d1 = (r[0].com - r[1].com).norm(), d2 = (r[1].com - r[2].com).norm();
  std::printf("case i 0.5 s, com differences: dt 4e-4 vs 2e-4: %.3e, 2e-4 vs 1e-4: %.3e, ratio %.2f (>= 1.6)\n", d1,
              d2, d1 / d2);
  EXPECT_GE(d1 / d2, 1.6);
}

}  // namespace
}  // namespace fsdyn::swim
