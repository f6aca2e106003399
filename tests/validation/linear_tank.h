// Linear sloshing in a rectangular tank (spec 6.3): natural frequencies and the modal (Duhamel) response
// to a_x(t) = A g sin(omega t) from rest, tank on [-L/2, L/2], body force -a_x.
//
// The spec's reference is one fluid under a free surface. The solver carries a gas layer under a lid; the
// two-layer form (GasLayer) follows from the same linear potential theory with pressure continuity at the
// interface: omega_n^2 = g k (rho_l - rho_g) / (rho_l coth(k h) + rho_g coth(k h_g)), and each mode obeys
// eta_n'' + omega_n^2 eta_n = -(omega_n^2 / g) a(t) b_n exactly as for one fluid, so the response formula is
// unchanged with these omega_n. Water/air, L = 1, h = 0.5, h_g = 0.25: T_1 is 0.144 % longer (1.18351 s).
#pragma once

#include <cmath>

namespace fsdyn::slosh::testing {

struct GasLayer {
  double rho_liquid = 1, rho_gas = 0, depth = 1;  // rho_gas = 0: the spec's single fluid
};

inline double tank_omega(int n, double L, double h, double g = 9.81, GasLayer gas = {}) {
  const double k = n * M_PI / L;
  const double r = gas.rho_gas / gas.rho_liquid;
  return std::sqrt(g * k * (1 - r) / (1 / std::tanh(k * h) + r / std::tanh(k * gas.depth)));
}

// eta(x, t), x measured from the tank centre; `modes` odd modes.
inline double forced_tank_eta(double x, double t, double A, double omega, double L, double h, double g = 9.81,
                              int modes = 201, GasLayer gas = {}) {
  double eta = 0;
  for (int m = 0; m < modes; ++m) {
    const int n = 2 * m + 1;
    const double k = n * M_PI / L, wn = tank_omega(n, L, h, g, gas);
    const double bn = 4 * L * ((m % 2) ? -1.0 : 1.0) / (n * n * M_PI * M_PI);
    eta += bn * std::sin(k * x) * wn * (omega * std::sin(wn * t) - wn * std::sin(omega * t)) / (wn * wn - omega * omega);
  }
  return A * eta;
}

}  // namespace fsdyn::slosh::testing
