// Rotating-beam checks R1-R4 of docs/reference/flexible-rig.md 6.2. References: R1 the exact FE relation
// w^2 = w0^2 - Omega^2 (chordwise) and w = w0 (flap) for a beam spinning about an axis through its root;
// R2 an independent FE solve (K - Omega^2 M) d = Omega^2 r int rhoA S_z^T and the small-Omega limit
// rhoA Omega^2 r L^4 / 8EI; R3 the spec's [D] table (agrees with Hodges & Rutkowski 1981 / Wright et al. 1982
// flap values); R4 the spec's [D] spin-up (Simo & Vu-Quoc type) peaks.
// Tolerances: R1 and R2 are exact for the FE model (1e-8); the small-Omega limit 1 %; the R3 table 0.2 %
// with >= 8 elements; the R4 peaks 3 % and their times 0.2 s (docs/reference/flexible-rig.md 6.2). Label unit
// (as in tests/flex before the move).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solvers/common/memory_context.h"
#include "solvers/flex/flex.h"
#include "solvers/flex/modal.h"

namespace fsdyn::flex {
namespace {

FlexModel radial_beam(int elements, double iyy_over_izz, bool stiffening) {
  FlexModel m;
  BeamMember b;
  b.name = "beam";
  b.length = 1.0;
  b.section.area = 1e-4;
  b.section.izz = 1e-9;
  b.section.iyy = iyy_over_izz * 1e-9;
  b.elements = elements;
  m.beams.push_back(b);
  m.joints.push_back({JointType::kClamp, "beam", {kHub}});
  m.gravity = 0;
  m.geometric_stiffening = stiffening;
  return m;
}

// Frequencies (rad/s) of the modes whose shape is dominated by v (chord) or w (flap) DOFs.
struct Families {
  std::vector<double> chord, flap;
};
Families families(const AssembledModel& am, double omega) {
  const ModalResult r = modal_analysis(am, omega, {true, true, true});
  Families f;
  for (const auto& md : r.modes) {
    double v = 0, w = 0;
    for (int i = 0; i < am.n; ++i) (i % 4 < 2 ? v : w) += md.shape(i) * md.shape(i);
    (v > w ? f.chord : f.flap).push_back(2 * std::numbers::pi * md.frequency_hz);
  }
  return f;
}

TEST(RotatingBeam, R1ChordSoftensByOmegaSquaredFlapUnchanged) {
  const AssembledModel am = assemble(radial_beam(6, 2.0, false));
  const double scale = std::sqrt(am.tips[0].v.size() > 0 ? 1.0 : 1.0);
  (void)scale;
  const Families f0 = families(am, 0.0);
  const double w1 = f0.chord[0];
  for (double om : {0.5 * w1, 0.9 * w1}) {
    const Families f = families(am, om);
    for (int i = 0; i < 4; ++i) {
      const double ref = std::sqrt(f0.chord[i] * f0.chord[i] - om * om);
      EXPECT_NEAR(f.chord[i], ref, 1e-8 * f0.chord[i]) << "chord mode " << i << " Omega " << om;
      EXPECT_NEAR(f.flap[i], f0.flap[i], 1e-8 * f0.flap[i]) << "flap mode " << i;
    }
  }
  // Above the first chordwise frequency the chordwise mode diverges (real eigenvalue > 0).
  const ModalResult r = modal_analysis(am, 1.1 * w1, {true, true, true});
  EXPECT_GT(r.modes.front().growth_rate, 0.1 * w1);
}

TEST(RotatingBeam, R2HangingRodStaticDeflection) {
  // Rig rod: steel D 5 mm, L 0.29 m, along -k_o, clamped at r = 0.254 m, 60 rpm, no gravity.
  FlexModel m;
  BeamMember b;
  b.name = "rod";
  b.root = Vec3(0.254, 0, 0);
  b.axis = Vec3(0, 0, -1);
  b.y_axis = Vec3(0, 1, 0);
  b.length = 0.29;
  b.section = BeamSection::circular(0.005);
  b.elements = 8;
  m.beams.push_back(b);
  m.joints.push_back({JointType::kClamp, "rod", {kHub}});
  m.gravity = 0;
  const AssembledModel am = assemble(m);
  const double om = 2 * std::numbers::pi;
  const ModalResult r = modal_analysis(am, om, {true, true, true});
  const double tip_radial = am.tips[0].w.dot(r.equilibrium.tail(am.n));  // local z = x_r x y_r = i_o
  // Independent FE: (K - Omega^2 M) d = Omega^2 r int rhoA S_z^T, with K, M, loads from beam_element.h.
  const int n = 4 * b.elements;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), mm = k;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const double le = b.length / b.elements;
  const Mat8 ke = element_stiffness(b.section, le), me = element_mass(b.section, le);
  const auto fe = element_uniform_load(0, b.section.mass_per_length() * om * om * 0.254, le);
  for (int e = 0; e < b.elements; ++e)
    for (int i = 0; i < 8; ++i) {
      const int gi = 4 * (e - 1) + i;
      if (gi < 0) continue;
      f(gi) += fe(i);
      for (int j = 0; j < 8; ++j) {
        const int gj = 4 * (e - 1) + j;
        if (gj < 0) continue;
        k(gi, gj) += ke(i, j);
        mm(gi, gj) += me(i, j);
      }
    }
  const Eigen::VectorXd d = (k - om * om * mm).ldlt().solve(f);
  EXPECT_NEAR(tip_radial, d(n - 2), 1e-8 * std::abs(d(n - 2)));
  const double limit = b.section.mass_per_length() * om * om * 0.254 * std::pow(0.29, 4) /
                       (8 * b.section.youngs_modulus * b.section.iyy);
  EXPECT_NEAR(limit, 0.2116e-3, 0.0001e-3);
  EXPECT_NEAR(tip_radial, limit, 0.01 * limit);
}

TEST(RotatingBeam, R3GeometricStiffeningTable) {
  const AssembledModel am = assemble(radial_beam(10, 1.0, true));
  const BeamSection sec = radial_beam(1, 1, true).beams[0].section;  // a copy: the model is a temporary
  const double s = std::sqrt(sec.mass_per_length() / (sec.youngs_modulus * sec.izz));  // L = 1
  const double om_hat[] = {0, 1, 2, 3, 4, 5, 6, 8, 10, 12};
  const double flap1[] = {3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 7.3604, 9.2568, 11.2023, 13.1702};
  const double flap2[] = {22.0345, 22.1810, 22.6149, 23.3203, 24.2734, 25.4461, 26.8091, 29.9954, 33.6404, 37.6031};
  const double chord1[] = {3.5160, 3.5432, 3.6218, 3.7435, 3.8977, 4.0739, 4.2632, 4.6572, 5.0490, 5.4271};
  for (int i = 0; i < 10; ++i) {
    const Families f = families(am, om_hat[i] / s);
    EXPECT_NEAR(f.flap[0] * s, flap1[i], 2e-3 * flap1[i]) << om_hat[i];
    EXPECT_NEAR(f.flap[1] * s, flap2[i], 2e-3 * flap2[i]) << om_hat[i];
    EXPECT_NEAR(f.chord[0] * s, chord1[i], 2e-3 * chord1[i]) << om_hat[i];
  }
}

// R4: spin-up beam, planar, all lambda driven by the Simo & Vu-Quoc profile.
struct SpinUp {
  double min_v, t_min, v_after_max, t_exceed_1m;
  SolverOutcome out;
};
SpinUp spin_up(double omega_s, bool stiffening, double t_end) {
  FlexParams p;
  BeamMember b;
  b.name = "beam";
  b.length = 10;
  b.section = {7e10, 3000, 4e-4, 2e-7, 2e-7};
  b.elements = 10;
  p.model.beams.push_back(b);
  p.model.joints.push_back({JointType::kClamp, "beam", {kHub}});
  p.model.gravity = 0;
  p.model.geometric_stiffening = stiffening;
  p.collar = true;
  p.spin = {SpinProfile::Kind::kSimoVuQuoc, omega_s, 15.0};
  p.integrator.scheme = Scheme::kMonolithic;
  p.integrator.dt = 0.01;
  p.end_time = t_end;
  MemoryContext ctx;
  SpinUp r;
  r.out = run(p, ctx);
  const auto t = ctx.times();
  const auto v = ctx.series("beam.tip_v");
  r.min_v = 1e9;
  r.v_after_max = 0;
  r.t_exceed_1m = -1;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < r.min_v) r.min_v = v[i], r.t_min = t[i];
    if (t[i] > 15.0) r.v_after_max = std::max(r.v_after_max, std::abs(v[i]));
    if (r.t_exceed_1m < 0 && std::abs(v[i]) > 1.0) r.t_exceed_1m = t[i];
  }
  return r;
}

TEST(RotatingBeam, R4SpinUpBoundedWithStiffeningDivergentWithout) {
  const SpinUp a = spin_up(4.0, true, 20.0);
  std::printf("R4 Omega 4 stiffened: min v %.4f m at %.2f s, max |v| after T %.4f m\n", a.min_v, a.t_min, a.v_after_max);
  EXPECT_NEAR(a.min_v, -0.400, 0.03 * 0.400);
  EXPECT_NEAR(a.t_min, 6.95, 0.2);
  EXPECT_LT(a.v_after_max, 0.007);
  const SpinUp b = spin_up(6.0, true, 15.0);
  std::printf("R4 Omega 6 stiffened: min v %.4f m at %.2f s\n", b.min_v, b.t_min);
  EXPECT_NEAR(b.min_v, -0.574, 0.03 * 0.574);
  EXPECT_NEAR(b.t_min, 6.76, 0.2);
  const SpinUp c = spin_up(4.0, false, 12.0);
  std::printf("R4 Omega 4 seed mode: |v| > 1 m at %.2f s (outcome %d)\n", c.t_exceed_1m, int(c.out.status));
  EXPECT_GT(c.t_exceed_1m, 0);
  EXPECT_LT(c.t_exceed_1m, 9.8 + 0.2);
}

}  // namespace
}  // namespace fsdyn::flex
