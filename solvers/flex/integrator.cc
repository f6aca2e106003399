#include "solvers/flex/integrator.h"

#include <cassert>

namespace fsdyn::flex {

namespace {
Eigen::MatrixXd sub(const Eigen::MatrixXd& m, const std::vector<int>& r, const std::vector<int>& c) {
  Eigen::MatrixXd out(r.size(), c.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = 0; j < c.size(); ++j) out(i, j) = m(r[i], c[j]);
  return out;
}
Eigen::VectorXd sub(const Eigen::VectorXd& v, const std::vector<int>& r) {
  Eigen::VectorXd out(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) out(i) = v(r[i]);
  return out;
}
}  // namespace

FlexIntegrator::FlexIntegrator(const AssembledModel& am, IntegratorOptions opt, DrivenMotion driven)
    : am_(am), opt_(opt), driven_(std::move(driven)), n_(am.n) {
  for (int i = 0; i < 3; ++i) (driven_.driven[i] ? driven_idx_ : free_rigid_).push_back(i);
  q_ = qd_ = qdd_ = Eigen::VectorXd::Zero(3 + n_);
}

void FlexIntegrator::set_driven(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  if (driven_idx_.empty()) return;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = a, c = a;
  driven_.at(t, a, b, c);
  for (int i : driven_idx_) q(i) = a(i), qd(i) = b(i), qdd(i) = c(i);
}

void FlexIntegrator::initialize(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, const Inputs& in) {
  assert(q0.size() == 3 + n_ && qd0.size() == 3 + n_);
  t_ = t0;
  q_ = q0;
  qd_ = qd0;
  qdd_.setZero(3 + n_);
  set_driven(t0, q_, qd_, qdd_);
  // Consistent initial accelerations of the free coordinates (spec 3.9).
  evaluate(am_, q_, qd_, in, ev_);
  std::vector<int> f = free_rigid_;
  for (int i = 0; i < n_; ++i) f.push_back(3 + i);
  Eigen::VectorXd rhs = -sub(ev_.h, f);
  for (int d : driven_idx_)
    for (std::size_t i = 0; i < f.size(); ++i) rhs(i) -= ev_.m(f[i], d) * qdd_(d);
  const Eigen::VectorXd a = sub(ev_.m, f, f).ldlt().solve(rhs);
  for (std::size_t i = 0; i < f.size(); ++i) qdd_(f[i]) = a(i);
  finish(in);
}

bool FlexIntegrator::step(const Inputs& in) {
  if (opt_.scheme == Scheme::kMonolithic) monolithic_step(in);
  else staggered_step(in, opt_.scheme == Scheme::kStaggeredIterative);
  t_ += opt_.dt;
  finish(in);
  return q_.allFinite() && qd_.allFinite() && qdd_.allFinite();
}

// Driven-coordinate forces at the new state (spec 3.1: F_2 = sum M_2i p_i'' + ...).
void FlexIntegrator::finish(const Inputs& in) {
  evaluate(am_, q_, qd_, in, ev_);
  driven_force_.setZero();
  const Eigen::VectorXd r = ev_.m * qdd_ + ev_.h;
  for (int d : driven_idx_) driven_force_(d) = r(d);
}

void FlexIntegrator::staggered_step(const Inputs& in, bool iterate) {
  const NewmarkParameters& p = opt_.newmark;
  const double dt = opt_.dt, tn = t_ + dt;
  const auto& R = free_rigid_;
  const auto& D = driven_idx_;
  std::vector<int> E(n_);
  for (int i = 0; i < n_; ++i) E[i] = 3 + i;
  // 1. Predictors (eqs. 20-21, 37-38) for every coordinate; driven ones then set exactly.
  Eigen::VectorXd qp, vp;
  newmark_predict(p, dt, q_, qd_, qdd_, qp, vp);
  Eigen::VectorXd q = qp, qd = vp, qdd = qdd_;
  set_driven(tn, q, qd, qdd);
  Eigen::VectorXd qdd_d = Eigen::VectorXd::Zero(3 + n_);
  for (int d : D) qdd_d(d) = qdd(d);
  const bool has_r = !R.empty();

  // Effective elastic system at the current iterate (eqs. 14-15); right side includes -C q' - K q.
  Evaluation ev;
  auto effective = [&](Eigen::MatrixXd& mes, Eigen::VectorXd& fes) {
    evaluate(am_, q, qd, in, ev);
    const Eigen::VectorXd rhs = -ev.h - ev.m * qdd_d;
    mes = ev.m.bottomRightCorner(n_, n_);
    fes = rhs.tail(n_);
    if (has_r) {
      const Eigen::MatrixXd mrr = sub(ev.m, R, R), mre = sub(ev.m, R, E);
      const Eigen::LDLT<Eigen::MatrixXd> lr(mrr);
      mes -= mre.transpose() * lr.solve(mre);
      fes -= mre.transpose() * lr.solve(sub(rhs, R));
    }
  };
  Eigen::MatrixXd mes;
  Eigen::VectorXd fes;
  effective(mes, fes);
  const double cg = p.gamma * dt, kb = p.beta * dt * dt;
  Eigen::VectorXd ae;
  iterations_ = 1;
  converged_ = true;
  if (!iterate) {
    // 2-4. Direct method (eqs. 22-24): one solve at the predictor.
    ae = (mes + cg * ev.c_ee + kb * ev.k_ee).partialPivLu().solve(fes);
  } else {
    // Predictor-multicorrector (eqs. 25-36).
    ae = mes.ldlt().solve(fes);
    converged_ = false;
    for (iterations_ = 1; iterations_ <= opt_.max_iterations; ++iterations_) {
      q.tail(n_) = qp.tail(n_) + kb * ae;
      qd.tail(n_) = vp.tail(n_) + cg * ae;
      effective(mes, fes);
      const Eigen::VectorXd df = fes - mes * ae;
      const Eigen::VectorXd da = (mes + cg * ev.c_ee + kb * ev.k_ee).partialPivLu().solve(df);
      ae += da;
      if (da.lpNorm<Eigen::Infinity>() <= opt_.tolerance * (1 + ae.lpNorm<Eigen::Infinity>())) {
        converged_ = true;
        break;
      }
    }
  }
  // 5. Correct the elastic set (eqs. 18-19).
  q.tail(n_) = qp.tail(n_) + kb * ae;
  qd.tail(n_) = vp.tail(n_) + cg * ae;
  qdd.tail(n_) = ae;
  // 6. Explicit phase for the free rigid set (eqs. 39-42), rigid still at the predictor.
  if (has_r) {
    evaluate(am_, q, qd, in, ev);
    const Eigen::VectorXd rhs = -ev.h - ev.m * qdd_d;
    const Eigen::VectorXd fr = sub(rhs, R) - sub(ev.m, R, E) * ae;
    const Eigen::VectorXd ar = sub(ev.m, R, R).ldlt().solve(fr);
    for (std::size_t i = 0; i < R.size(); ++i) {
      const int r = R[i];
      qdd(r) = ar(i);
      q(r) = qp(r) + kb * ar(i);
      qd(r) = vp(r) + cg * ar(i);
    }
  }
  q_ = q;
  qd_ = qd;
  qdd_ = qdd;
}

void FlexIntegrator::monolithic_step(const Inputs& in) {
  const NewmarkParameters& p = opt_.newmark;
  const double dt = opt_.dt, tn = t_ + dt, cg = p.gamma * dt, kb = p.beta * dt * dt;
  std::vector<int> F = free_rigid_;
  for (int i = 0; i < n_; ++i) F.push_back(3 + i);
  const int nr = static_cast<int>(free_rigid_.size());
  Eigen::VectorXd qp, vp;
  newmark_predict(p, dt, q_, qd_, qdd_, qp, vp);
  Eigen::VectorXd q = qp, qd = vp, qdd = qdd_;
  set_driven(tn, q, qd, qdd);
  Eigen::VectorXd qdd_d = Eigen::VectorXd::Zero(3 + n_);
  for (int d : driven_idx_) qdd_d(d) = qdd(d);
  Eigen::VectorXd a = sub(qdd_, F);  // previous accelerations as the first guess
  Evaluation ev;
  converged_ = false;
  for (iterations_ = 1; iterations_ <= std::max(opt_.max_iterations, 2); ++iterations_) {
    for (std::size_t i = 0; i < F.size(); ++i) {
      q(F[i]) = qp(F[i]) + kb * a(i);
      qd(F[i]) = vp(F[i]) + cg * a(i);
    }
    evaluate(am_, q, qd, in, ev);
    const Eigen::VectorXd r = sub(Eigen::VectorXd(-ev.h - ev.m * qdd_d), F) - sub(ev.m, F, F) * a;
    Eigen::MatrixXd jac = sub(ev.m, F, F);
    jac.bottomRightCorner(n_, n_) += cg * ev.c_ee + kb * ev.k_ee;
    (void)nr;
    const Eigen::VectorXd da = jac.partialPivLu().solve(r);
    a += da;
    if (da.lpNorm<Eigen::Infinity>() <= opt_.tolerance * (1 + a.lpNorm<Eigen::Infinity>())) {
      converged_ = true;
      break;
    }
  }
  for (std::size_t i = 0; i < F.size(); ++i) {
    q(F[i]) = qp(F[i]) + kb * a(i);
    qd(F[i]) = vp(F[i]) + cg * a(i);
    qdd(F[i]) = a(i);
  }
  q_ = q;
  qd_ = qd;
  qdd_ = qdd;
}

}  // namespace fsdyn::flex
