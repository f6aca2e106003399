// DormandPrince integrates a first-order ODE system x' = f(t, x) with the explicit embedded Runge-Kutta pair
// of Dormand & Prince (1980) "A family of embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6:19-26:
// order 5 propagation, order 4 error estimate, FSAL (7 stages, 6 new evaluations per accepted step), the
// step-size PI controller and 4th-order dense output of Hairer, Norsett & Wanner, "Solving Ordinary
// Differential Equations I", 2nd ed., section II.5 and II.6 (code DOPRI5, CONTD5).
//
// Usage: construct with the right-hand side and the tolerances, reset(t0, x0), then call step(t_limit)
// until t() reaches the end. After each accepted step, interpolate(t, out) evaluates the dense output at any
// t in [t_prev(), t()], and locate_root() finds where a user function of (t, x) changes sign inside the step
// (event location, e.g. a contact or a threshold crossing).
//
// Not thread-safe: one integrator per thread. The right-hand side is called only from step() and reset().
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include <Eigen/Core>

namespace fsdyn {

struct OdeOptions {
  double rtol = 1e-8;   // relative tolerance per component
  double atol = 1e-10;  // absolute tolerance per component (state units)
  double h_initial = 0;  // first step; 0 = automatic (HNW II.4 "starting step size")
  double h_max = std::numeric_limits<double>::infinity();
  double h_min = 0;      // below this the integration fails with kStepUnderflow; 0 = 1e-14 * |t|-scale
  int64_t max_steps = 100'000'000;  // accepted + rejected steps per integrator
};

enum class OdeStepStatus {
  kOk,             // one step accepted
  kStepUnderflow,  // step size fell below h_min (stiffness or a singularity)
  kNonFinite,      // the right-hand side or the state became NaN/inf
  kMaxSteps,       // max_steps reached
};

class DormandPrince {
 public:
  // f(t, x, dxdt) writes the derivative into dxdt (already sized like x).
  using Rhs = std::function<void(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt)>;

  DormandPrince(Rhs f, OdeOptions options);

  // Starts (or restarts) at (t0, x0). Resets the step-size history; counters keep counting.
  void reset(double t0, const Eigen::VectorXd& x0);

  // Attempts steps until one is accepted, never going past t_limit (> t()). On kOk, t() and x() are the new
  // state and the dense output covers [t_prev(), t()].
  OdeStepStatus step(double t_limit);

  double t() const { return t_; }
  double t_prev() const { return t_prev_; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& dxdt() const { return k1_; }  // f(t(), x()) (FSAL)
  double last_step_size() const { return t_ - t_prev_; }

  // Dense output on the last accepted step: 4th-order continuous extension (CONTD5). REQUIRES: t_prev() <= t
  // <= t() (values slightly outside are extrapolated), and at least one accepted step since reset().
  void interpolate(double t, Eigen::VectorXd& out) const;

  // For g continuous in t: if g(t_prev, x_prev) and g(t, x) have opposite signs (or the end value is 0), finds
  // the crossing on the dense output by the Illinois false-position method to |dt| <= t_tol and returns true
  // with *t_root set. g is evaluated on interpolated states only.
  bool locate_root(const std::function<double(double, const Eigen::VectorXd&)>& g, double t_tol,
                   double* t_root) const;

  int64_t accepted_steps() const { return accepted_; }
  int64_t rejected_steps() const { return rejected_; }
  int64_t evaluations() const { return evaluations_; }

 private:
  double error_norm(double h) const;
  double initial_step(double t_limit);

  Rhs f_;
  OdeOptions opt_;
  double t_ = 0, t_prev_ = 0, h_ = 0, fac_old_ = 1e-4;
  bool has_step_ = false, last_rejected_ = false;
  Eigen::VectorXd x_, x_prev_, x_new_, tmp_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  Eigen::VectorXd r1_, r2_, r3_, r4_, r5_;  // dense-output coefficients of the last accepted step
  int64_t accepted_ = 0, rejected_ = 0, evaluations_ = 0;
};

std::string to_string(OdeStepStatus status);

}  // namespace fsdyn
