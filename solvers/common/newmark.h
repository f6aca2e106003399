// Newmark's family of one-step schemes for second-order systems M x'' + f(x, x', t) = 0 (Newmark 1959;
// Hughes, "The Finite Element Method", 1987, section 9.1), written for any vector type with +, - and scalar *
// (double, Eigen vectors, Eigen blocks). Spec: docs/reference/flexible-rig.md section 3.3 (seed App. F eqs. 18-21,
// 37-38, 41-42).
//
//   predictor  x~  = x_n + dt v_n + dt^2/2 (1 - 2 beta) a_n,   v~ = v_n + dt (1 - gamma) a_n
//   corrector  x_{n+1} = x~ + beta dt^2 a_{n+1},               v_{n+1} = v~ + gamma dt a_{n+1}
//
// Order: 2 for gamma = 1/2, otherwise 1. Stable: unconditionally for linear systems when 2 beta >= gamma >= 1/2;
// gamma > 1/2 damps high frequencies. Conserves: the trapezoidal rule (1/2, 1/4) conserves the energy of a
// linear undamped system exactly.
// Invariants: none (plain value types). Thread safety: pure functions, safe from any thread.
#pragma once

#include <cmath>
#include <complex>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace fsdyn {

struct NewmarkParameters {
  double beta = 0.25;   // [-] displacement weight of a_{n+1}
  double gamma = 0.5;   // [-] velocity weight of a_{n+1}

  // The member of the family with maximal high-frequency dissipation for a given gamma:
  // beta = (gamma + 1/2)^2 / 4 (Hughes 1987, eq. 9.1.38); (0.6, 0.3025) in the seed.
  static NewmarkParameters dissipative(double gamma) { return {0.25 * (gamma + 0.5) * (gamma + 0.5), gamma}; }
  // Unconditional stability for linear systems: 2 beta >= gamma >= 1/2.
  bool unconditionally_stable() const { return gamma >= 0.5 && 2.0 * beta >= gamma; }
};

// Newmark predictor (x~, v~) from the state at t_n.
template <class V>
void newmark_predict(const NewmarkParameters& p, double dt, const V& x, const V& v, const V& a, V& x_pred,
                     V& v_pred) {
  x_pred = x + dt * v + (0.5 * dt * dt * (1.0 - 2.0 * p.beta)) * a;
  v_pred = v + (dt * (1.0 - p.gamma)) * a;
}

// Newmark corrector: the state at t_{n+1} from the predictor and a_{n+1}.
template <class V>
void newmark_correct(const NewmarkParameters& p, double dt, const V& x_pred, const V& v_pred, const V& a_new,
                     V& x, V& v) {
  x = x_pred + (p.beta * dt * dt) * a_new;
  v = v_pred + (p.gamma * dt) * a_new;
}

// Algorithmic properties of the scheme on x'' + w^2 x = 0 at Omega = w dt (Hughes 1987, section 9.1.2):
// the amplification matrix A maps (x_n, dt v_n) to (x_{n+1}, dt v_{n+1}); its spectral radius, the
// algorithmic damping ratio and the period ratio T_bar/T of its principal (complex) root pair.
struct NewmarkAmplification {
  double spectral_radius = 0;
  double damping_ratio = 0;  // zeta_bar = -ln(|z|) / Omega_bar, Omega_bar = arg(z)
  double period_ratio = 0;   // T_bar / T = Omega / Omega_bar
};

inline NewmarkAmplification newmark_amplification(const NewmarkParameters& p, double omega_dt) {
  const double W2 = omega_dt * omega_dt;
  const double d = 1.0 + p.beta * W2;
  // a_{n+1} = -w^2 x_{n+1}; eliminating a_{n+1} from the corrector gives x_{n+1} and dt v_{n+1} linearly in
  // (x_n, dt v_n, dt^2 a_n) with dt^2 a_n = -W2 x_n.
  Eigen::Matrix2d A;
  const double x_x = 1.0 - 0.5 * (1.0 - 2.0 * p.beta) * W2;  // x~ coefficient of x_n
  const double x_v = 1.0;                                      // x~ coefficient of dt v_n
  const double xn_x = x_x / d, xn_v = x_v / d;                 // x_{n+1} = x~ / (1 + beta W2)
  // dt v_{n+1} = dt v_n - (1 - gamma) W2 x_n - gamma W2 x_{n+1}
  A << xn_x, xn_v, -(1.0 - p.gamma) * W2 - p.gamma * W2 * xn_x, 1.0 - p.gamma * W2 * xn_v;
  Eigen::EigenSolver<Eigen::Matrix2d> es(A, false);
  const std::complex<double> z0 = es.eigenvalues()(0), z1 = es.eigenvalues()(1);
  NewmarkAmplification out;
  out.spectral_radius = std::max(std::abs(z0), std::abs(z1));
  const std::complex<double> z = std::abs(z0.imag()) >= std::abs(z1.imag()) ? z0 : z1;
  const double omega_bar = std::abs(std::arg(z));
  if (omega_bar > 0) {
    out.damping_ratio = -std::log(std::abs(z)) / omega_bar;
    out.period_ratio = omega_dt / omega_bar;
  }
  return out;
}

}  // namespace fsdyn
