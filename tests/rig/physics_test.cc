// Nonlinear physics checks of the rig solver against docs/reference/rigid-pendulum.md: invariants P1, P3-P9
// (section 6.2), scenario regression of the seed's S runs (6.5, reference values [D] from the spec's
// independent SymPy/SciPy oracle, Annex 1) and the gravity/collar/chart checks G1-G4.
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "solvers/rig/equilibrium.h"
#include "solvers/rig/stability.h"
#include "tests/rig/run_helpers.h"
#include "tests/rig/seed_cases.h"

namespace fsdyn::rig {
namespace {

using test::kG;

const char* const kCoordChannels[7] = {"psi", "lambda1", "lambda2", "theta1", "phi1", "theta2", "phi2"};

// 6.5: lambda1, lambda2 at t = 0.5, 1, 2 s for S1-S4 with and without gravity, tolerance 1e-4 rad.
TEST(RigScenario, SeedSRunsMatchReference) {
  struct Ref { int run; double g; double v[3][2]; };
  const Ref refs[] = {
      {1, kG, {{0.1367, 0.0474}, {0.2222, 0.0425}, {0.4430, 0.0960}}},
      {1, 0, {{0.1344, 0.0452}, {0.2124, 0.0364}, {0.3891, 0.0705}}},
      {2, kG, {{0.1257, 0.0185}, {0.1192, -0.0260}, {-0.0633, -0.0376}}},
      {2, 0, {{0.1232, 0.0168}, {0.1107, -0.0287}, {-0.0761, -0.0350}}},
      {3, kG, {{0.0401, -0.0812}, {0.0182, -0.1929}, {0.0180, -0.3784}}},
      {3, 0, {{0.0402, -0.0810}, {0.0170, -0.1901}, {0.0086, -0.3412}}},
      {4, kG, {{0.0399, -0.0845}, {0.0025, -0.1661}, {-0.0387, -0.0613}}},
      {4, 0, {{0.0399, -0.0841}, {0.0015, -0.1627}, {-0.0412, -0.0411}}},
  };
  for (const Ref& ref : refs) {
    const auto r = test::run(test::s_run(ref.run, ref.g));
    ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
    const double ts[3] = {0.5, 1.0, 2.0};
    for (int i = 0; i < 3; ++i) {
      // The reference is printed to 4 decimals: allow the 1e-4 tolerance plus half a unit of rounding.
      EXPECT_NEAR(r->at("lambda1", ts[i]), ref.v[i][0], 1.5e-4) << "S" << ref.run << " g=" << ref.g << " t=" << ts[i];
      EXPECT_NEAR(r->at("lambda2", ts[i]), ref.v[i][1], 1.5e-4) << "S" << ref.run << " g=" << ref.g << " t=" << ts[i];
    }
  }
}

// P1: the relative equilibrium with lambda exactly 0 is an equilibrium: residual < 1e-12 and 10 s of
// integration stays within 1e-9 of the start (S1's unstable root amplifies round-off ~900x; spec 6.2).
TEST(RigInvariants, P1RelativeEquilibriumIsStationary) {
  std::vector<RigParams> cases = {test::s_run(1), test::s_run(2), test::s_run(3), test::s_run(4),
                                  test::cams_run(false)};
  for (RigParams p : cases)
    for (double g : {kG, 0.0}) {
      p.gravity = g;
      p.lambda1 = p.lambda2 = 0;
      p.end_time = 10;
      p.sample_rate = 10;
      EXPECT_LT(linearize(p).residual, 1e-12);
      const auto r = test::run(p);
      ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
      double dev = 0;
      for (std::size_t i = 0; i < r->ctx.sample_count(); ++i)
        for (int c = 1; c < 7; ++c)
          dev = std::max(dev, std::abs(r->ctx.value(kCoordChannels[c], i) - r->ctx.value(kCoordChannels[c], 0)));
      EXPECT_LT(dev, 1e-9) << "g=" << g << " m_u=" << p.upper_mass;
    }
}

RigParams p3_case(double g) {
  RigParams p = test::s_run(2, g);
  p.damping = Damping{};
  p.d_theta1 = 0.1;
  p.d_phi1 = 0.1;
  p.d_phi2 = -0.05;
  p.rates[kTheta2] = 0.3;
  p.end_time = 20;
  p.rtol = 1e-11;
  p.atol = 1e-13;
  return p;
}

// P3: without damping the Jacobi integral h = T2 - T0 + V is conserved: |h - h0| < 1e-9 ft lbf over 20 s.
TEST(RigInvariants, P3JacobiIntegralConserved) {
  for (double g : {kG, 0.0}) {
    const auto r = test::run(p3_case(g));
    ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
    const auto h = r->ctx.series("jacobi");
    double drift = 0;
    for (double v : h) drift = std::max(drift, std::abs(v - h[0]));
    EXPECT_LT(drift, 1e-9) << "g=" << g;
  }
}

// Sum_f c_f qdot_f^2 at every sample.
std::vector<double> dissipation(const MemoryContext& ctx, const RigParams& p) {
  std::vector<double> d(ctx.sample_count(), 0.0);
  const char* rates[7] = {"psi_rate", "lambda1_rate", "lambda2_rate", "theta1_rate", "phi1_rate", "theta2_rate", "phi2_rate"};
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int c = 1; c < 7; ++c) d[i] += p.damping.c[c] * std::pow(ctx.value(rates[c], i), 2);
  return d;
}

// P4: with damping h never increases and h(20) - h(0) = -int sum c qdot^2 dt to 1e-8 relative.
TEST(RigInvariants, P4JacobiDecaysByDissipation) {
  for (double g : {kG, 0.0}) {
    RigParams p = p3_case(g);
    p.damping.c[kLambda1] = p.damping.c[kLambda2] = 0.001;
    for (int i : {kTheta1, kPhi1, kTheta2, kPhi2}) p.damping.c[i] = 0.002;
    p.sample_rate = 1000;  // Simpson on 1 kHz samples: quadrature error ~(h w)^4/180 ~ 3e-9
    const auto r = test::run(p);
    ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
    const auto h = r->ctx.series("jacobi");
    for (std::size_t i = 1; i < h.size(); ++i) ASSERT_LE(h[i], h[i - 1] + 1e-13) << "t=" << r->ctx.times()[i];
    const double lost = test::simpson(dissipation(r->ctx, p), 1e-3);
    EXPECT_NEAR(h.back() - h.front(), -lost, 1e-8 * lost) << "g=" << g;
  }
}

// The map S of spec 1.6 on (lambda1, lambda2, theta1, phi1, theta2, phi2).
std::array<double, 6> mirror_s(const std::array<double, 6>& x) { return {-x[0], -x[1], -x[4], -x[5], -x[2], -x[3]}; }

// P5: S maps solutions to solutions: the run from S(x0) equals S(run from x0) to 1e-10 over 20 s.
TEST(RigInvariants, P5HalfTurnSymmetry) {
  RigParams a = test::s_run(2);
  a.absolute_pendulum_angles = true;
  const double d = droop_angle(a.hinge_radius, a.pendulum_length, 10.5, kG);
  std::array<double, 6> x0 = {0.05, -0.03, -d + 0.1, 0.07, d - 0.02, -0.04};
  std::array<double, 6> v0 = {0.1, 0.02, 0.3, -0.2, 0.1, 0.05};
  auto set = [&](RigParams& p, const std::array<double, 6>& x, const std::array<double, 6>& v) {
    p.lambda1 = x[0]; p.lambda2 = x[1]; p.d_theta1 = x[2]; p.d_phi1 = x[3]; p.d_theta2 = x[4]; p.d_phi2 = x[5];
    for (int i = 0; i < 6; ++i) p.rates[i + 1] = v[i];
  };
  a.end_time = 20;
  a.sample_rate = 20;
  a.rtol = 1e-12;
  a.atol = 1e-14;
  RigParams b = a;
  set(a, x0, v0);
  set(b, mirror_s(x0), mirror_s(v0));
  const auto ra = test::run(a), rb = test::run(b);
  double err = 0;
  for (std::size_t i = 0; i < ra->ctx.sample_count(); ++i) {
    std::array<double, 6> xa, xb;
    for (int c = 0; c < 6; ++c) {
      xa[c] = ra->ctx.value(kCoordChannels[c + 1], i);
      xb[c] = rb->ctx.value(kCoordChannels[c + 1], i);
    }
    const auto sxa = mirror_s(xa);
    for (int c = 0; c < 6; ++c) err = std::max(err, std::abs(sxa[c] - xb[c]));
  }
  EXPECT_LT(err, 1e-10);
}

// P6: pure Mode-2/3 motion (the fixed set of S) never tilts the upper assembly: |lambda| < 1e-12 for 20 s.
TEST(RigInvariants, P6SymmetricSubspaceInvariant) {
  RigParams p = test::s_run(2);
  p.lambda1 = p.lambda2 = 0;
  p.d_theta1 = -0.1;
  p.d_theta2 = 0.1;
  p.d_phi1 = 0.1;
  p.d_phi2 = -0.1;
  p.end_time = 20;
  p.sample_rate = 20;
  const auto r = test::run(p);
  ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
  double m = 0;
  for (std::size_t i = 0; i < r->ctx.sample_count(); ++i)
    m = std::max({m, std::abs(r->ctx.value("lambda1", i)), std::abs(r->ctx.value("lambda2", i))});
  EXPECT_LT(m, 1e-12);
  double phi_max = 0;  // the pendulums do move (damped at -1.07 1/s, so look at the whole run)
  for (double v : r->ctx.series("phi1")) phi_max = std::max(phi_max, std::abs(v));
  EXPECT_GT(phi_max, 0.05);
}

// P7: free spin without damping conserves E = T + V and p_psi to 1e-10 relative.
TEST(RigInvariants, P7FreeSpinConservesEnergyAndMomentum) {
  RigParams p = p3_case(kG);
  p.spin.free_spin = true;
  p.end_time = 10;
  const auto r = test::run(p);
  ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
  const auto t = r->ctx.series("kinetic_energy"), v = r->ctx.series("potential_energy"),
             pz = r->ctx.series("angular_momentum_z");
  double de = 0, dp = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    de = std::max(de, std::abs(t[i] + v[i] - t[0] - v[0]));
    dp = std::max(dp, std::abs(pz[i] - pz[0]));
  }
  EXPECT_LT(de, 1e-10 * std::abs(t[0] + v[0]));
  EXPECT_LT(dp, 1e-10 * std::abs(pz[0]));
  EXPECT_GT(std::abs(r->at("psi_rate", 10.0) - 10.5), 1e-6);  // the shaft really is free
}

// P8: Omega -> -Omega with the y-mirrored IC gives lambda1 and theta identical, lambda2 and phi negated.
TEST(RigInvariants, P8MirrorSpinSense) {
  RigParams a = test::s_run(2);
  a.d_phi1 = 0.05;
  a.d_theta2 = 0.03;
  a.end_time = 5;
  RigParams b = a;
  b.spin.rate = -a.spin.rate;
  b.lambda2 = -a.lambda2;
  b.d_phi1 = -a.d_phi1;
  const auto ra = test::run(a), rb = test::run(b);
  double err = 0;
  for (std::size_t i = 0; i < ra->ctx.sample_count(); ++i) {
    err = std::max(err, std::abs(ra->ctx.value("lambda1", i) - rb->ctx.value("lambda1", i)));
    err = std::max(err, std::abs(ra->ctx.value("theta1", i) - rb->ctx.value("theta1", i)));
    err = std::max(err, std::abs(ra->ctx.value("lambda2", i) + rb->ctx.value("lambda2", i)));
    err = std::max(err, std::abs(ra->ctx.value("phi1", i) + rb->ctx.value("phi1", i)));
    err = std::max(err, std::abs(ra->ctx.value("phi2", i) + rb->ctx.value("phi2", i)));
  }
  EXPECT_LT(err, 1e-10);
}

// P9: spin profile Omega = 10.5 + 0.5 sin t: h(10) - h(0) = int(-p_psi Omega' - sum c qdot^2) dt to 1e-8
// relative; the spec's oracle gives Delta h = +1.48215.
TEST(RigInvariants, P9SpinProfileEnergyBalance) {
  RigParams p = test::s_run(2);
  p.damping.c[kLambda1] = p.damping.c[kLambda2] = 0.001;
  p.spin.modulation_amplitude = 0.5;
  p.spin.modulation_frequency = 1.0;
  p.end_time = 10;
  p.sample_rate = 1000;
  p.rtol = 1e-11;
  p.atol = 1e-13;
  const auto r = test::run(p);
  ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
  std::vector<double> power = dissipation(r->ctx, p);
  const auto pz = r->ctx.series("angular_momentum_z");
  for (std::size_t i = 0; i < power.size(); ++i)
    power[i] = -pz[i] * 0.5 * std::cos(r->ctx.times()[i]) - power[i];
  const auto h = r->ctx.series("jacobi");
  const double work = test::simpson(power, 1e-3);
  EXPECT_NEAR(h.back() - h.front(), work, 1e-8 * std::abs(work));
  EXPECT_NEAR(h.back() - h.front(), 1.48215, 1e-5);
}

// RMS of (run with g) - (run without g) over 0..1 s at 0.05 s steps.
std::pair<double, double> gravity_rms(int k) {
  RigParams a = test::s_run(k, kG), b = test::s_run(k, 0.0);
  a.end_time = b.end_time = 1;
  a.sample_rate = b.sample_rate = 20;
  const auto ra = test::run(a), rb = test::run(b);
  double s1 = 0, s2 = 0;
  const std::size_t n = ra->ctx.sample_count();
  for (std::size_t i = 0; i < n; ++i) {
    s1 += std::pow(ra->ctx.value("lambda1", i) - rb->ctx.value("lambda1", i), 2);
    s2 += std::pow(ra->ctx.value("lambda2", i) - rb->ctx.value("lambda2", i), 2);
  }
  return {std::sqrt(s1 / n), std::sqrt(s2 / n)};
}

// G1: the seed's "gravity does not matter": RMS differences below 0.01 rad; spec values to 5e-4.
TEST(RigScenario, G1GravityBarelyMatters) {
  const double ref[4][2] = {{0.0047, 0.0030}, {0.0045, 0.0018}, {0.0011, 0.0011}, {0.0011, 0.0014}};
  for (int k = 1; k <= 4; ++k) {
    const auto [r1, r2] = gravity_rms(k);
    EXPECT_LT(r1, 0.01);
    EXPECT_LT(r2, 0.01);
    EXPECT_NEAR(r1, ref[k - 1][0], 5e-4) << "S" << k;
    EXPECT_NEAR(r2, ref[k - 1][1], 5e-4) << "S" << k;
  }
}

// Frequency (rad/s) of the largest DFT magnitude of the mean-removed signal on [w_lo, w_hi].
double dominant_frequency(const std::vector<double>& y, double dt, double w_lo, double w_hi) {
  double mean = 0;
  for (double v : y) mean += v;
  mean /= y.size();
  double best_w = w_lo, best = -1;
  for (double w = w_lo; w <= w_hi; w += 1e-3) {
    std::complex<double> s = 0;
    for (std::size_t i = 0; i < y.size(); ++i) s += (y[i] - mean) * std::polar(1.0, -w * dt * i);
    if (std::abs(s) > best) { best = std::abs(s); best_w = w; }
  }
  return best_w;
}

// G2: beta oscillates at twice the frequency of lambda1 (the 1SE observation): S2 1.571 / 3.142 rad/s,
// S4 1.492 / 2.906 rad/s over 80 s; ratio 2 within 5 %.
TEST(RigScenario, G2BetaFrequencyDoubling) {
  const double ref[2][2] = {{1.571, 3.142}, {1.492, 2.906}};
  int i = 0;
  for (int k : {2, 4}) {
    RigParams p = test::s_run(k);
    p.end_time = 80;
    p.sample_rate = 10;
    const auto r = test::run(p);
    ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
    const double wl = dominant_frequency(r->ctx.series("lambda1"), 0.1, 0.3, 6.0);
    const double wb = dominant_frequency(r->ctx.series("beta"), 0.1, 0.3, 6.0);
    EXPECT_NEAR(wl, ref[i][0], 0.02 * ref[i][0]) << "S" << k;
    EXPECT_NEAR(wb, ref[i][1], 0.02 * ref[i][1]) << "S" << k;
    EXPECT_NEAR(wb / wl, 2.0, 0.1) << "S" << k;
    ++i;
  }
}

// G3: collar contact |lambda| = 0.2 rad. The spec's [D] times, S1 0.930 / 0.955 s and S3 1.025 / 1.040 s
// (g / 0 g), are all multiples of 0.005 s: they are the first sample of a 200-Hz output grid at or after the
// crossing (the oracle's sampling), while the event here is located on the dense output. So: |lambda| = 0.2
// to 1e-9 at the event, the event lies in (ref - 0.005, ref], i.e. rounding it up to the 200-Hz grid gives
// the spec's time exactly, and a run told to stop ends COLLAR_CONTACT there. S2 and S4 never reach the
// collar in 20 s (maxima 0.133 and 0.181 rad).
TEST(RigScenario, G3CollarContact) {
  struct Ref { int run; double g; double t; };
  for (const Ref& ref : {Ref{1, kG, 0.930}, Ref{1, 0, 0.955}, Ref{3, kG, 1.025}, Ref{3, 0, 1.040}}) {
    RigParams p = test::s_run(ref.run, ref.g);
    p.collar_action = CollarAction::kStop;
    p.end_time = 3;
    const auto r = test::run(p);
    EXPECT_EQ(r->outcome.status, SolverStatus::kFailed);
    EXPECT_EQ(r->outcome.reason, "COLLAR_CONTACT");
    EXPECT_LT(r->outcome.time, 1.2);
    EXPECT_NEAR(std::ceil(r->outcome.time / 0.005) * 0.005, ref.t, 1e-9)
        << "S" << ref.run << " g=" << ref.g << " event " << r->outcome.time;
    EXPECT_NEAR(r->ctx.summary("collar_contact_time").number, r->outcome.time, 1e-12);
    const double last = std::max(std::abs(r->ctx.series("lambda1").back()), std::abs(r->ctx.series("lambda2").back()));
    EXPECT_NEAR(last, 0.2, 1e-9);
  }
  const double maxima[2] = {0.133, 0.181};
  int i = 0;
  for (int k : {2, 4}) {
    RigParams p = test::s_run(k);
    p.collar_action = CollarAction::kStop;
    p.end_time = 20;
    const auto r = test::run(p);
    EXPECT_EQ(r->outcome.status, SolverStatus::kCompleted);
    EXPECT_EQ(r->ctx.summary("collar_contact_time").text, "none");
    const double m = std::max(r->ctx.summary("max_abs_lambda1").number, r->ctx.summary("max_abs_lambda2").number);
    EXPECT_NEAR(m, maxima[i], 1.5e-3) << "S" << k;
    ++i;
  }
}

// G4: left running, S1 at g = 0 drives phi1 towards pi/2 near t = 3.6 s; the run must end cleanly before 4 s.
TEST(RigScenario, G4ChartSingularityEndsRunCleanly) {
  RigParams p = test::s_run(1, 0.0);
  p.end_time = 10;
  const auto r = test::run(p);
  EXPECT_EQ(r->outcome.status, SolverStatus::kFailed);
  EXPECT_EQ(r->outcome.reason, "PENDULUM_CHART_SINGULAR");
  EXPECT_GT(r->outcome.time, 3.0);
  EXPECT_LT(r->outcome.time, 4.0);
  const double cf = std::min(std::abs(std::cos(r->ctx.series("phi1").back())), std::abs(std::cos(r->ctx.series("phi2").back())));
  EXPECT_NEAR(cf, kChartLimit, 1e-8);
}

// K8: the model is unit-consistent: S2 in SI (converted with the spec's factors) gives the same angles as the
// US run to 1e-10 relative, and energies scale by ft lbf -> J.
TEST(RigUnits, K8SiRunEqualsUsRun) {
  const double slug = 14.593903, ft = 0.3048, slugft2 = slug * ft * ft, ftlbfs = slug * ft * ft;  // N m s
  RigParams us = test::s_run(2);
  us.end_time = 2;
  RigParams si = us;
  si.upper_mass *= slug; si.pendulum_mass *= slug;
  si.i_xx *= slugft2; si.i_yy *= slugft2; si.i_zz *= slugft2; si.shaft_inertia *= slugft2;
  si.cg_height *= ft; si.hinge_radius *= ft; si.hinge_height *= ft; si.pendulum_length *= ft;
  si.gravity *= ft;
  for (double& c : si.damping.c) c *= ftlbfs;
  const auto ru = test::run(us), rs = test::run(si);
  ASSERT_EQ(ru->ctx.sample_count(), rs->ctx.sample_count());
  double err = 0;
  for (std::size_t i = 0; i < ru->ctx.sample_count(); ++i)
    for (const char* c : {"lambda1", "lambda2", "theta1", "phi1", "theta2", "phi2"})
      err = std::max(err, std::abs(ru->ctx.value(c, i) - rs->ctx.value(c, i)));
  EXPECT_LT(err, 1e-10);
  const double joule_per_ftlbf = slug * ft * ft;
  EXPECT_NEAR(rs->ctx.series("jacobi").back(), ru->ctx.series("jacobi").back() * joule_per_ftlbf,
              1e-10 * std::abs(rs->ctx.series("jacobi").back()));
}

// Maximum of beta in each 5-s window of a 40-s run sampled at 20 Hz.
std::vector<double> beta_envelope(const RigParams& p0) {
  RigParams p = p0;
  p.end_time = 40;
  p.sample_rate = 20;
  const auto r = test::run(p);
  EXPECT_EQ(r->outcome.status, SolverStatus::kCompleted);
  const auto beta = r->ctx.series("beta");
  std::vector<double> env(8, 0.0);
  for (std::size_t i = 0; i < beta.size(); ++i) env[std::min<std::size_t>(i / 100, 7)] = std::max(env[std::min<std::size_t>(i / 100, 7)], beta[i]);
  return env;
}

// CAMS-style runs without damping (spec 6.5): no secular trend, last/first envelope within 0.8-1.25
// (spec's oracle: 0.97-1.04).
TEST(RigScenario, CamsUndampedHasNoTrend) {
  for (bool three : {false, true}) {
    RigParams p = test::cams_run(three);
    p.damping = Damping{};
    const auto env = beta_envelope(p);
    EXPECT_GT(env.back() / env.front(), 0.8) << (three ? "3S" : "1S");
    EXPECT_LT(env.back() / env.front(), 1.25) << (three ? "3S" : "1S");
  }
}

// CAMS-style runs (spec 6.5): 1S decays, 3S grows (envelope of beta in 5-s windows over 40 s), and so does
// pendulum 2's radial deviation |theta2 - delta|.
TEST(RigScenario, CamsMaxAxisDecaysMinAxisGrows) {
  for (bool three : {false, true}) {
    RigParams p = test::cams_run(three);
    p.end_time = 30;  // 3S tips over into a flat spin (lambda1 -> pi/2) near 35 s
    p.sample_rate = 20;
    const auto r = test::run(p);
    ASSERT_EQ(r->outcome.status, SolverStatus::kCompleted);
    const double delta = droop_angle(p.hinge_radius, p.pendulum_length, p.spin.rate, p.gravity);
    const auto beta = r->ctx.series("beta"), th2 = r->ctx.series("theta2");
    std::vector<double> env(6, 0.0), dev(6, 0.0);
    for (std::size_t i = 0; i < beta.size(); ++i) {
      const std::size_t w = std::min<std::size_t>(i / 100, 5);
      env[w] = std::max(env[w], beta[i]);
      if (i > 10) dev[w] = std::max(dev[w], std::abs(th2[i] - delta));  // skip the initial transient
    }
    if (!three) {
      EXPECT_LT(env.back() / env.front(), 0.7);
      EXPECT_LT(dev.back(), dev.front());
    } else {
      double mx = 0;
      for (double e : env) mx = std::max(mx, e);
      EXPECT_GT(mx, 1.5 * env.front());
      EXPECT_GT(dev.back(), dev.front());
    }
  }
}

}  // namespace
}  // namespace fsdyn::rig
