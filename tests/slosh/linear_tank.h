// Linear sloshing in a rectangular tank (spec 6.3): natural frequencies and the modal (Duhamel) response
// to a_x(t) = A g sin(omega t) from rest, tank on [-L/2, L/2], body force -a_x.
#pragma once

#include <cmath>

namespace fsdyn::slosh::testing {

inline double tank_omega(int n, double L, double h, double g = 9.81) {
  const double k = n * M_PI / L;
  return std::sqrt(g * k * std::tanh(k * h));
}

// eta(x, t), x measured from the tank centre; `modes` odd modes.
inline double forced_tank_eta(double x, double t, double A, double omega, double L, double h, double g = 9.81,
                              int modes = 201) {
  double eta = 0;
  for (int m = 0; m < modes; ++m) {
    const int n = 2 * m + 1;
    const double k = n * M_PI / L, wn = tank_omega(n, L, h, g);
    const double bn = 4 * L * ((m % 2) ? -1.0 : 1.0) / (n * n * M_PI * M_PI);
    eta += bn * std::sin(k * x) * wn * (omega * std::sin(wn * t) - wn * std::sin(omega * t)) / (wn * wn - omega * omega);
  }
  return A * eta;
}

}  // namespace fsdyn::slosh::testing
