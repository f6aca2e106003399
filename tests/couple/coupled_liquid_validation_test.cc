// Physics checks of the coupled liquid (docs/reference/flexible-rig.md 5.1-5.5, acceptance P4), each the
// SloshLiquid driven by prescribed tank kinematics at the structure's dt (1 ms), 8 cells per radius:
//   (a) at rest: mass, centre and inertia of the half-filled sphere (the frozen liquid of spec 5.5 (a));
//   (b) steady spin at 60 rpm on the 0.254 m arm: mass centre of the quasi-static paraboloid (spec 5.5 table);
//   (c) traction mode, tank held under a constant acceleration: wall force = m (g - a) (momentum balance).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include "solvers/couple/slosh_liquid.h"

namespace fsdyn::couple {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.0762, kRho = 1260, kG = 9.81, kDt = 1e-3;

flex::SloshLiquidSpec spec(flex::SloshLiquidSpec::Coupling c = flex::SloshLiquidSpec::Coupling::kMassProperties) {
  flex::SloshLiquidSpec s;
  s.tank_radius = kR;
  s.cells_per_radius = 8;
  s.coupling = c;
  return s;
}

// Drives `liquid` with kinematics(t) to end_time; calls sample(t) at every step with t >= window_start.
void drive(SloshLiquid& liquid, double end_time, const std::function<flex::TankKinematics(double)>& kinematics,
           double window_start, const std::function<void(double)>& sample) {
  const int steps = int(std::lround(end_time / kDt));
  for (int n = 1; n <= steps; ++n) {
    liquid.advance(kinematics(n * kDt), kDt);
    ASSERT_TRUE(liquid.failure().empty()) << liquid.failure();
    if (n * kDt >= window_start - 1e-12) sample(n * kDt);
  }
}

// (a) Reference: half sphere, m = rho 2/3 pi R^3 = 1.1676 kg, centre 3R/8 below the tank centre, inertia
// about the tank centre 2/5 m R^2 on every axis (spec 5.5 (a)). Tolerance: 1 % on mass (cut-cell volume of
// the sphere at 8 cells per radius; measured 0.03 %), 2 % of R on the centre (cell-centred first moments;
// measured 0.2 %), 3 % on the inertia (cell second moments, one cell = R/8; measured +1.2 %).
TEST(CoupledLiquid, AtRestEqualsTheFrozenHalfSphere) {
  SloshLiquid liquid(spec(), {0, 0, -kG});
  flex::TankKinematics rest;
  rest.gravity = {0, 0, -kG};
  drive(liquid, 0.05, [&](double) { return rest; }, 1e9, [](double) {});
  const flex::LiquidState s = liquid.state();
  const double m = kRho * 2.0 / 3.0 * kPi * kR * kR * kR, i0 = 0.4 * m * kR * kR;
  std::printf("rest: mass %.5f (ref %.5f) centre z %.5f (ref %.5f) I %.4e %.4e %.4e (ref %.4e)\n", s.mass, m,
              s.centre.z(), -3 * kR / 8, s.inertia(0, 0), s.inertia(1, 1), s.inertia(2, 2), i0);
  EXPECT_NEAR(s.mass, m, 0.01 * m);
  EXPECT_NEAR(s.centre.z(), -3 * kR / 8, 0.02 * kR);
  EXPECT_NEAR(s.centre.x(), 0, 1e-3 * kR);
  EXPECT_NEAR(s.centre.y(), 0, 1e-3 * kR);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.inertia(a, a), i0, 0.03 * i0) << a;
  EXPECT_NEAR(s.inertia(0, 1), 0, 1e-3 * i0);
}

// Tank of the seed rig: centre at arm d = 0.254 m, 0.2295 m below o's origin, held rigidly (spec 5.4 item 1).
flex::TankKinematics spinning_tank(double w, double wd) {
  flex::TankKinematics k;
  k.position = {0.254, 0, -0.2295};
  k.omega = {0, 0, w};
  k.omega_dot = {0, 0, wd};
  k.gravity = {0, 0, -kG};
  k.absolute_acceleration = k.omega_dot.cross(k.position) + k.omega.cross(k.omega.cross(k.position));
  return k;
}

// (b) Spin-up to 60 rpm with the cosine ramp of spec 4.1 (1 s), then 1.5 s at 60 rpm; the mass centre,
// averaged over the last 0.5 s, against the quasi-static paraboloid's (spec 5.5 table, 60 rpm:
// c_x = +0.0204 m, c_z = -0.0200 m; at rest 0 and -0.0286). Tolerance 5 % of the outward shift (1 mm) on
// both: what is left of the sloshing after 1.5 s in the viscous liquid plus the coarse grid (measured 0.5 %).
TEST(CoupledLiquid, SteadySpinShiftsTheMassCentreToTheParaboloids) {
  SloshLiquid liquid(spec(), {0, 0, -kG});
  const double wf = 2 * kPi, ts = 1.0;
  auto kin = [&](double t) {
    if (t >= ts) return spinning_tank(wf, 0);
    return spinning_tank(0.5 * wf * (1 - std::cos(kPi * t / ts)), 0.5 * wf * kPi / ts * std::sin(kPi * t / ts));
  };
  double cx = 0, cz = 0, h_in = 0, h_out = 0;
  int n = 0;
  auto output = [&](const std::string& name) -> double {
    for (const auto& [k, v] : liquid.outputs())
      if (k == name) return v;
    return NAN;
  };
  drive(liquid, 2.5, kin, 2.0, [&](double) {
    cx += liquid.state().centre.x();
    cz += liquid.state().centre.z();
    h_in += output("h_inboard");
    h_out += output("h_outboard");
    ++n;
  });
  cx /= n;
  cz /= n;
  h_in /= n;
  h_out /= n;
  std::printf("60 rpm: wall h/R outboard %.3f (ref +0.723) inboard %.3f (ref -0.705)\n", h_out, h_in);
  // Wall heights against the paraboloid's (spec 5.5 table), P4's tolerance 0.05 (at 8 cells per radius the
  // sensor reads a 90 degree contact angle's meniscus, spec 5.4 item 7).
  EXPECT_NEAR(h_out, 0.723, 0.05);
  EXPECT_NEAR(h_in, -0.705, 0.05);
  std::printf("60 rpm: centre x %.5f (ref 0.0204) z %.5f (ref -0.0200), volume error %.2e\n", cx, cz,
              output("volume_error"));
  EXPECT_NEAR(cx, 0.0204, 0.05 * 0.0204);
  EXPECT_NEAR(cz, -0.0200, 0.05 * 0.0204);
}

// (c) Traction: the tank held, its acceleration ramped smoothly (0.5 s cosine, to keep the sloshing small)
// to a = (3, 0, 3) m/s^2 and held; the liquid then moves with the tank, so the wall force is
// F = m (g - a) = m (-3, 0, -12.81) (momentum balance of the liquid; the gas adds 1e-3 of it). Averaged over
// 1.2..1.5 s. Tolerance 2 % of |F| per component (measured 0.6 %): the residual sloshing and the cut-cell
// wall area. The load applied beyond the rigid-equivalent part (state().wall_force) is that same error.
TEST(CoupledLiquid, TractionForceBalancesTheLiquidMomentum) {
  SloshLiquid liquid(spec(flex::SloshLiquidSpec::Coupling::kTraction), {0, 0, -kG});
  const flex::Vec3 a0(3, 0, 3);
  auto kin = [&](double t) {
    flex::TankKinematics k;
    k.gravity = {0, 0, -kG};
    k.absolute_acceleration = a0 * (t >= 0.5 ? 1.0 : 0.5 * (1 - std::cos(kPi * t / 0.5)));
    return k;
  };
  flex::Vec3 f = flex::Vec3::Zero(), extra = flex::Vec3::Zero();
  int n = 0;
  drive(liquid, 1.5, kin, 1.2, [&](double) {
    f += liquid.wall_traction().first;
    extra += liquid.state().wall_force;
    ++n;
  });
  f /= n;
  extra /= n;
  const double m = liquid.mass_properties().mass;
  const flex::Vec3 ref = m * (flex::Vec3(0, 0, -kG) - a0);
  std::printf("traction: F %.4f %.4f %.4f N (ref %.4f %.4f %.4f), mass %.4f, load beyond the rigid part %.4f N\n",
              f.x(), f.y(), f.z(), ref.x(), ref.y(), ref.z(), m, extra.norm());
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(f(d), ref(d), 0.02 * ref.norm()) << d;
  EXPECT_LT(extra.norm(), 0.02 * ref.norm());
}

}  // namespace
}  // namespace fsdyn::couple
