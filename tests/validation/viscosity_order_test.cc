// Order of accuracy of the sloshing solver's viscous term (solvers/slosh/viscosity.cc: implicit backward
// Euler of div(mu grad u) on the staggered control volumes; docs/reference/sloshing-cfd.md 8.2 item 4), run
// through the whole SloshSolver step. Case: a decaying vortex of zero net circulation in the unit square,
// one fluid (rho 1, nu 0.01), no gravity, stream function a solution of the heat equation,
//   psi = A (s0^2 / s^2) exp(-r^2 / s^2),  s^2 = s0^2 + 4 nu t,  r = |x - (0.5, 0.5)|,  s0 = 0.12,
//   u = d psi / dy, v = -d psi / dx,
// an exact Navier-Stokes solution (the velocity obeys u_t = nu lap u; the swirl's u.grad u is a radial
// gradient, balanced by the pressure), so the reference is the closed form itself; at the walls it is
// below 1e-7 of its peak, so the wall conditions do not enter. A = 1e-3 m^2/s keeps the speeds ~1e-2 m/s.
// Error: max |u - u_exact| over the x-faces at T = 0.5 s, relative to the initial peak speed.
//   space: grids 16, 32, 64 with dt ~ h^2 (8, 32, 128 steps), so backward Euler's O(dt) error scales as
//          h^2 too: expect 2;
//   time:  on 32^2, dt = T/4 ... T/32; the differences between successive dt on the same grid (the
//          spatial error cancels): expect 1 (backward Euler).
// Tolerances: asserted >= 1.8 (space) and >= 0.9 (time); measured 2.02 and 0.97 (printed).
// Not used: the Taylor-Green vortex with free-slip walls, whose modes touch the walls: the solver's
// normal-velocity viscous stencil at the x- and y- walls (first interior face) leaves out the wall face,
// a Neumann condition there, so that case converges to a decay ~5 % slow (reported, docs/slosh.md).
// Label validation (about 1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solvers/slosh/slosh_solver.h"
#include "tests/validation/observed_order.h"

namespace fsdyn::slosh {
namespace {

constexpr double kNu = 0.01, kA = 1e-3, kS0 = 0.12, kT = 0.5;

Vec3 vortex(const Vec3& x, double t) {
  const double s2 = kS0 * kS0 + 4 * kNu * t, dx = x[0] - 0.5, dy = x[1] - 0.5;
  const double g = kA * (kS0 * kS0 / s2) * std::exp(-(dx * dx + dy * dy) / s2);
  return {-2 * dy / s2 * g, 2 * dx / s2 * g, 0};
}

// Peak speed of the initial field (on the circle r = s0 / sqrt(2)).
double peak_speed() { return std::abs(vortex({0.5, 0.5 + kS0 / std::sqrt(2.0), 0}, 0)[0]); }

// x-face velocities after `steps` steps of kT / steps on n x n cells.
std::vector<double> run(int n, int steps) {
  SloshParams p;
  p.box.nx = p.box.ny = n;
  p.box.nz = 1;
  p.box.dx = p.box.dy = 1.0 / n;
  p.box.dz = 1;
  p.liquid = {1, kNu};
  p.gas = {1, kNu};
  p.fill.kind = Fill::Kind::kFull;
  p.motion.gravity = {0, 0, 0};
  p.initial_velocity = [](const Vec3& x) { return vortex(x, 0); };
  p.max_dt = 1;
  p.end_time = 10;
  p.threads = 1;
  FieldViolations bad;
  p.validate(bad);
  EXPECT_TRUE(bad.empty()) << bad.list().front().field << ": " << bad.list().front().description;
  SloshSolver s(p);
  for (int k = 0; k < steps; ++k) EXPECT_TRUE(s.step(kT / steps)) << s.failure_message();
  EXPECT_NEAR(s.time(), kT, 1e-12) << "the solver shortened a step: the orders assume dt = T / steps";
  return s.velocity(0);
}

TEST(ViscosityOrder, DecayingVortexIsSecondOrderInSpaceWithDtLikeHSquared) {
  std::vector<double> h, e;
  for (auto [n, steps] : {std::pair{16, 8}, std::pair{32, 32}, std::pair{64, 128}}) {
    const std::vector<double> u = run(n, steps);
    GridBox b;
    b.nx = b.ny = n;
    b.dx = b.dy = 1.0 / n;
    const FlowGrid g(make_box_geometry(b));
    double err = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 1; i < n; ++i)
        err = std::max(err, std::abs(u[g.face(0, i, j, 0)] - vortex({g.xf(0, i), g.xc(1, j), 0}, kT)[0]));
    h.push_back(1.0 / n);
    e.push_back(err / peak_speed());
  }
  const double p = validation::observed_order(h, e);
  const auto pp = validation::pairwise_orders(h, e);
  std::printf("viscosity, space (dt ~ h^2): relative errors %.3e %.3e %.3e (16, 32, 64); orders %.2f %.2f, fit %.2f\n",
              e[0], e[1], e[2], pp[0], pp[1], p);
  EXPECT_GE(p, 1.8);
}

TEST(ViscosityOrder, DecayingVortexIsFirstOrderInTime) {
  std::vector<std::vector<double>> u;
  for (int steps : {4, 8, 16, 32}) u.push_back(run(32, steps));
  std::vector<double> dt, e;
  for (std::size_t k = 0; k + 1 < u.size(); ++k) {
    double d = 0;
    for (std::size_t f = 0; f < u[k].size(); ++f) d = std::max(d, std::abs(u[k][f] - u[k + 1][f]));
    dt.push_back(kT / (4 << k));
    e.push_back(d / peak_speed());
  }
  const double p = validation::observed_order(dt, e);
  const auto pp = validation::pairwise_orders(dt, e);
  std::printf("viscosity, time (32^2): successive differences %.3e %.3e %.3e (dt T/4 ... T/32); orders %.2f %.2f, "
              "fit %.2f\n", e[0], e[1], e[2], pp[0], pp[1], p);
  EXPECT_GE(p, 0.9);
}

}  // namespace
}  // namespace fsdyn::slosh
