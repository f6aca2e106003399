#include "solvers/swim/added_mass_derivative.h"

namespace fsdyn::swim {

MatX AddedMassDerivative::apply(const VecX& eta) const {
  const int k2 = static_cast<int>(s_.cols());
  MatX out(k2, joints());
  if (dirs_.empty()) return out;
  if (!dense_.empty()) {
    for (int j = 0; j < joints(); ++j) out.col(j).noalias() = dense_[j] * eta;
    return out;
  }
  // Products with eta shared by every joint (docs/swim.md "Speed").
  const VecX s_eta = s_ * eta, y_eta = y_ * eta, lb_eta = lb_ * eta, psi_eta = psi_ * eta;
  VecX w_eta(s_.rows()), ds(s_.rows()), as(s_.rows());
  for (int j = 0; j < joints(); ++j) {
    const Direction& d = dirs_[j];
    const int rows = static_cast<int>(d.db.rows());
    const int p = static_cast<int>(s_.rows()), f = d.first, a = f + rows;
    // M x and M^T x for M = dCpot_j, dAnm_j on the non-zero blocks: rows [0, f) x columns [f, P),
    // rows [f, a) x all columns, rows [a, P) x columns [0, a).
    auto mul = [&](const MatX& m, const VecX& x, VecX& out) {
      out.head(f).noalias() = m.block(0, f, f, p - f) * x.tail(p - f);
      out.segment(f, rows).noalias() = m.middleRows(f, rows) * x;
      out.tail(p - a).noalias() = m.block(a, 0, p - a, a) * x.head(a);
    };
    auto mul_t = [&](const MatX& m, const VecX& x, double sign, VecX& out) {
      out.head(f).noalias() += sign * (m.block(f, 0, p - f, f).transpose() * x.tail(p - f));
      out.segment(f, rows).noalias() += sign * (m.middleCols(f, rows).transpose() * x);
      out.tail(p - a).noalias() += sign * (m.block(0, a, a, p - a).transpose() * x.head(a));
    };
    w_eta.setZero();
    mul_t(d.dcpot, lb_eta, 1.0, w_eta);
    mul_t(d.danm, y_eta, -1.0, w_eta);
    mul(d.dcpot, s_eta, ds);
    mul(d.danm, s_eta, as);
    auto col = out.col(j);
    col.noalias() = s_.transpose() * w_eta;
    col.noalias() += lb_.transpose() * ds;
    col.noalias() -= y_.transpose() * as;
    col.noalias() += d.db.transpose() * y_eta.segment(d.first, rows);
    col.noalias() += y_.middleRows(d.first, rows).transpose() * (d.db * eta);
    col.noalias() += d.g.transpose() * psi_eta.segment(d.first, rows);
    col.noalias() += psi_.middleRows(d.first, rows).transpose() * (d.g * eta);
  }
  out *= -0.5 * rho_f_;
  return out;
}

std::vector<MatX> AddedMassDerivative::form() const {
  const int k2 = static_cast<int>(s_.cols());
  std::vector<MatX> dmm(dirs_.size(), MatX(k2, k2));
  for (int c = 0; c < k2; ++c) {
    const MatX u = apply(VecX::Unit(k2, c));
    for (int j = 0; j < joints(); ++j) dmm[j].col(c) = u.col(j);
  }
  return dmm;
}

void AddedMassDerivative::densify() {
  if (!dense_.empty() || dirs_.empty()) return;
  const int p = static_cast<int>(s_.rows()), k2 = static_cast<int>(s_.cols());
  dense_.reserve(dirs_.size());
  MatX w(p, k2);
  for (const Direction& d : dirs_) {
    const int rows = static_cast<int>(d.db.rows()), f = d.first, a = f + rows;
    // W_j = dCpot_j^T L B - dAnm_j^T Y on the non-zero blocks (see apply()).
    w.topRows(f).noalias() = d.dcpot.block(f, 0, p - f, f).transpose() * lb_.bottomRows(p - f);
    w.topRows(f).noalias() -= d.danm.block(f, 0, p - f, f).transpose() * y_.bottomRows(p - f);
    w.middleRows(f, rows).noalias() = d.dcpot.middleCols(f, rows).transpose() * lb_;
    w.middleRows(f, rows).noalias() -= d.danm.middleCols(f, rows).transpose() * y_;
    w.bottomRows(p - a).noalias() = d.dcpot.block(0, a, a, p - a).transpose() * lb_.topRows(a);
    w.bottomRows(p - a).noalias() -= d.danm.block(0, a, a, p - a).transpose() * y_.topRows(a);
    MatX m = s_.transpose() * w;
    m.noalias() += d.db.transpose() * y_.middleRows(f, rows);
    m.noalias() += psi_.middleRows(f, rows).transpose() * d.g;
    dense_.push_back(-0.5 * rho_f_ * (m + m.transpose()));
  }
}

}  // namespace fsdyn::swim
