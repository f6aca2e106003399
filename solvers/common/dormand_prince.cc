#include "solvers/common/dormand_prince.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fsdyn {
namespace {

// Butcher tableau of DOPRI5 (Dormand & Prince 1980, Table 2; HNW I, Table II.5.2).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// Error coefficients: 5th-order weights minus 4th-order weights.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Dense output (HNW I, section II.6, DOPRI5 CONTD5 coefficients).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
// Step-size controller (HNW I, II.4 with the PI stabilisation of DOPRI5): safety 0.9, growth in [0.2, 10].
constexpr double kSafety = 0.9, kBeta = 0.04, kExpo = 0.2 - kBeta * 0.75;
constexpr double kFacMin = 0.2, kFacMax = 10.0;

}  // namespace

DormandPrince::DormandPrince(Rhs f, OdeOptions options) : f_(std::move(f)), opt_(options) {}

void DormandPrince::reset(double t0, const Eigen::VectorXd& x0) {
  const auto n = x0.size();
  for (Eigen::VectorXd* v : {&x_, &x_prev_, &x_new_, &tmp_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &r1_,
                             &r2_, &r3_, &r4_, &r5_})
    v->setZero(n);
  t_ = t_prev_ = t0;
  x_ = x0;
  x_prev_ = x0;
  f_(t_, x_, k1_);
  ++evaluations_;
  h_ = 0;
  fac_old_ = 1e-4;
  has_step_ = false;
  last_rejected_ = false;
}

double DormandPrince::error_norm(double h) const {
  // RMS of the scaled local error estimate (HNW I, eq. II.4.11).
  double sum = 0;
  const auto n = x_.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sc = opt_.atol + opt_.rtol * std::max(std::abs(x_[i]), std::abs(x_new_[i]));
    const double err =
        h * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]) / sc;
    sum += err * err;
  }
  return std::sqrt(sum / static_cast<double>(std::max<Eigen::Index>(n, 1)));
}

double DormandPrince::initial_step(double t_limit) {
  // HNW I, II.4 "Starting step size": make the Euler step's local error about tol^(1/5).
  const auto n = x_.size();
  double d0 = 0, d1n = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sc = opt_.atol + opt_.rtol * std::abs(x_[i]);
    d0 += (x_[i] / sc) * (x_[i] / sc);
    d1n += (k1_[i] / sc) * (k1_[i] / sc);
  }
  d0 = std::sqrt(d0 / n);
  d1n = std::sqrt(d1n / n);
  double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
  h0 = std::min(h0, t_limit - t_);
  tmp_ = x_ + h0 * k1_;
  f_(t_ + h0, tmp_, k2_);
  ++evaluations_;
  double d2 = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sc = opt_.atol + opt_.rtol * std::abs(x_[i]);
    const double v = (k2_[i] - k1_[i]) / sc;
    d2 += v * v;
  }
  d2 = std::sqrt(d2 / n) / h0;
  const double dm = std::max(d1n, d2);
  const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 1.0 / 5.0);
  return std::min({100 * h0, h1, opt_.h_max});
}

OdeStepStatus DormandPrince::step(double t_limit) {
  if (h_ <= 0) h_ = opt_.h_initial > 0 ? opt_.h_initial : initial_step(t_limit);
  const double h_min = opt_.h_min > 0 ? opt_.h_min : 1e-14 * std::max(1.0, std::abs(t_));
  for (;;) {
    if (accepted_ + rejected_ >= opt_.max_steps) return OdeStepStatus::kMaxSteps;
    double h = std::min(h_, opt_.h_max);
    bool last = false;
    if (t_ + 1.01 * h >= t_limit) {  // land exactly on the limit rather than leave a sliver
      h = t_limit - t_;
      last = true;
    }
    if (h < h_min && !last) return OdeStepStatus::kStepUnderflow;

    tmp_ = x_ + h * (a21 * k1_);
    f_(t_ + c2 * h, tmp_, k2_);
    tmp_ = x_ + h * (a31 * k1_ + a32 * k2_);
    f_(t_ + c3 * h, tmp_, k3_);
    tmp_ = x_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    f_(t_ + c4 * h, tmp_, k4_);
    tmp_ = x_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    f_(t_ + c5 * h, tmp_, k5_);
    tmp_ = x_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    const double t_new = last ? t_limit : t_ + h;
    f_(t_new, tmp_, k6_);
    x_new_ = x_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    f_(t_new, x_new_, k7_);
    evaluations_ += 6;

    const double err = error_norm(h);
    if (!std::isfinite(err) || !x_new_.allFinite()) {
      // A non-finite trial may just be a too-large step into a bad region: shrink hard, give up at h_min.
      ++rejected_;
      h_ = 0.1 * h;
      last_rejected_ = true;
      if (h_ < h_min) return OdeStepStatus::kNonFinite;
      continue;
    }
    const double fac11 = std::pow(err, kExpo);
    if (err <= 1.0) {
      // Accept. PI controller: fac = err^expo / err_old^beta.
      double fac = fac11 / std::pow(fac_old_, kBeta);
      fac = std::clamp(fac / kSafety, 1.0 / kFacMax, 1.0 / kFacMin);
      double h_next = h / fac;
      if (last_rejected_) h_next = std::min(h_next, h);
      fac_old_ = std::max(err, 1e-4);
      // Dense output coefficients (CONTD5) before the state moves.
      r1_ = x_;
      r2_ = x_new_ - x_;
      r3_ = h * k1_ - r2_;
      r4_ = r2_ - h * k7_ - r3_;
      r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
      x_prev_ = x_;
      t_prev_ = t_;
      x_.swap(x_new_);
      k1_.swap(k7_);
      t_ = t_new;
      if (!last || h_next < h_) h_ = h_next;  // a shortened final step does not shrink the next step
      ++accepted_;
      has_step_ = true;
      last_rejected_ = false;
      return OdeStepStatus::kOk;
    }
    ++rejected_;
    h_ = h / std::min(1.0 / kFacMin, fac11 / kSafety);
    last_rejected_ = true;
  }
}

void DormandPrince::interpolate(double t, Eigen::VectorXd& out) const {
  const double h = t_ - t_prev_;
  if (!has_step_ || h == 0) {
    out = x_;
    return;
  }
  const double s = (t - t_prev_) / h, s1 = 1.0 - s;
  out = r1_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
}

bool DormandPrince::locate_root(const std::function<double(double, const Eigen::VectorXd&)>& g, double t_tol,
                                double* t_root) const {
  if (!has_step_) return false;
  double ta = t_prev_, tb = t_;
  double ga = g(ta, x_prev_), gb = g(tb, x_);
  if (gb == 0) {
    *t_root = tb;
    return true;
  }
  if (ga == 0 || (ga > 0) == (gb > 0)) return false;
  Eigen::VectorXd xm(x_.size());
  int side = 0;
  for (int it = 0; it < 200 && tb - ta > t_tol; ++it) {
    // Illinois variant of regula falsi (Dowell & Jarratt 1971): halve the stale end's value.
    double tm = (ta * gb - tb * ga) / (gb - ga);
    if (!(tm > ta && tm < tb)) tm = 0.5 * (ta + tb);
    interpolate(tm, xm);
    const double gm = g(tm, xm);
    if (gm == 0) {
      ta = tb = tm;
      break;
    }
    if ((gm > 0) == (gb > 0)) {
      tb = tm;
      gb = gm;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      ta = tm;
      ga = gm;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  *t_root = 0.5 * (ta + tb);
  return true;
}

std::string to_string(OdeStepStatus status) {
  switch (status) {
    case OdeStepStatus::kOk: return "ok";
    case OdeStepStatus::kStepUnderflow: return "step size underflow";
    case OdeStepStatus::kNonFinite: return "non-finite state or derivative";
    case OdeStepStatus::kMaxSteps: return "maximum number of steps reached";
  }
  return "unknown";
}

}  // namespace fsdyn
