#include "solvers/swim/added_mass.h"

namespace fsdyn::swim {

namespace {

// Raw data b_i for unit problem column (2k: Phi1^k, 2k+1: Chi^k) on the panels of element k (spec 6.4).
MatX raw_data(const PanelBody& body, const std::vector<Vec2>& normal, const std::vector<Vec2>& control) {
  const int p = static_cast<int>(body.panels.size());
  MatX b = MatX::Zero(p, 2 * body.n_elements);
  for (int i = 0; i < p; ++i) {
    const int k = body.panels[i].owner;
    b(i, 2 * k) = normal[i].dot(d1_of(body.element_angle[k]));
    b(i, 2 * k + 1) = cross(control[i] - body.element_centre[k], normal[i]);
  }
  return b;
}

// Per-element length-weighted mean removal b_i -= sum b L / sum L over the panels of the column's element.
void balance(const PanelBody& body, const VecX& len, MatX& b) {
  const int n = body.n_elements;
  VecX sum_l = VecX::Zero(n);
  MatX sum_bl = MatX::Zero(n, 2 * n);
  for (int i = 0; i < b.rows(); ++i) {
    const int k = body.panels[i].owner;
    sum_l[k] += len[i];
    sum_bl(k, 2 * k) += b(i, 2 * k) * len[i];
    sum_bl(k, 2 * k + 1) += b(i, 2 * k + 1) * len[i];
  }
  for (int i = 0; i < b.rows(); ++i) {
    const int k = body.panels[i].owner;
    b(i, 2 * k) -= sum_bl(k, 2 * k) / sum_l[k];
    b(i, 2 * k + 1) -= sum_bl(k, 2 * k + 1) / sum_l[k];
  }
}

// Derivative of the balanced data along a direction.
MatX data_derivative(const PanelBody& body, const PanelSystem& sys, const PanelSystem::Derivative& dp,
                     const ShapeDirection& dir, const MatX& raw, bool flux_balance) {
  const int p = sys.size(), n = body.n_elements;
  MatX db = MatX::Zero(p, 2 * n);
  for (int i = 0; i < p; ++i) {
    const int k = body.panels[i].owner;
    const double th = body.element_angle[k];
    // d d1/dtheta = -d3.
    db(i, 2 * k) = dp.dnormal[i].dot(d1_of(th)) - sys.normal()[i].dot(d3_of(th)) * dir.dangle[k];
    const Vec2 arm = sys.control()[i] - body.element_centre[k];
    const Vec2 darm = dp.dcontrol[i] - dir.dcentre[k];
    db(i, 2 * k + 1) = cross(darm, sys.normal()[i]) + cross(arm, dp.dnormal[i]);
  }
  if (!flux_balance) return db;
  VecX sum_l = VecX::Zero(n), sum_dl = VecX::Zero(n);
  MatX sum_bl = MatX::Zero(n, 2), sum_dbl = MatX::Zero(n, 2);
  const VecX& len = sys.length();
  for (int i = 0; i < p; ++i) {
    const int k = body.panels[i].owner;
    sum_l[k] += len[i];
    sum_dl[k] += dp.dlength[i];
    for (int c = 0; c < 2; ++c) {
      sum_bl(k, c) += raw(i, 2 * k + c) * len[i];
      sum_dbl(k, c) += db(i, 2 * k + c) * len[i] + raw(i, 2 * k + c) * dp.dlength[i];
    }
  }
  for (int i = 0; i < p; ++i) {
    const int k = body.panels[i].owner;
    for (int c = 0; c < 2; ++c) {
      const double mean = sum_bl(k, c) / sum_l[k];
      db(i, 2 * k + c) -= (sum_dbl(k, c) - mean * sum_dl[k]) / sum_l[k];
    }
  }
  return db;
}

}  // namespace

MatX element_boundary_data(const PanelBody& body, bool flux_balance) {
  const PanelSystem sys(body, false);
  MatX b = raw_data(body, sys.normal(), sys.control());
  if (flux_balance) balance(body, sys.length(), b);
  return b;
}

ElementAddedMass element_added_mass(const PanelBody& body, double rho_f, const std::vector<ShapeDirection>& dirs,
                                    bool flux_balance, bool form_matrices) {
  const PanelSystem sys(body, !dirs.empty());
  const MatX raw = raw_data(body, sys.normal(), sys.control());
  MatX b = raw;
  if (flux_balance) balance(body, sys.length(), b);
  MatX s = sys.solve(b);
  MatX psi = sys.cpot() * s;
  MatX lb = sys.length().asDiagonal() * b;
  const MatX mm_raw = -rho_f * psi.transpose() * lb;
  ElementAddedMass out;
  const double scale = mm_raw.cwiseAbs().maxCoeff();
  out.raw_asymmetry = scale > 0 ? (mm_raw - mm_raw.transpose()).cwiseAbs().maxCoeff() / scale : 0.0;
  out.mm = 0.5 * (mm_raw + mm_raw.transpose());
  if (dirs.empty()) return out;
  MatX y = sys.solve_transposed(sys.cpot().transpose() * lb);
  const int p = sys.size();
  out.derivative = AddedMassDerivative(rho_f, std::move(s), std::move(y), std::move(psi), std::move(lb));
  for (const ShapeDirection& dir : dirs) {
    PanelSystem::Derivative dp = sys.derivative(dir.dnodes, dir.panel_motion, dir.panel_motion.empty() ? nullptr : &dir.pivot);
    const MatX db = data_derivative(body, sys, dp, dir, raw, flux_balance);
    // Panels [0, f) do not move, panels [a, p) rotate rigidly; only [f, a) deform or carry changing data
    // (panels sorted by owner, see build_outline), so dB and dL vanish outside [f, a). dCpot and dAnm are
    // exactly zero on the fixed-fixed and rigid-rigid blocks (PanelSystem::derivative), so the full
    // matrix-vector products of AddedMassDerivative::apply() add only zeros there. The balanced data of
    // every panel of an element with a deforming panel change (the element's mean flux changes), so the
    // middle range is widened to whole elements.
    int f = 0, a = p;
    if (!dir.panel_motion.empty()) {
      while (f < p && dir.panel_motion[f] == 0) ++f;
      while (a > f && dir.panel_motion[a - 1] == 1) --a;
      if (f < a) {
        const int first_owner = body.panels[f].owner, last_owner = body.panels[a - 1].owner;
        while (f > 0 && body.panels[f - 1].owner == first_owner) --f;
        while (a < p && body.panels[a].owner == last_owner) ++a;
      }
    }
    AddedMassDerivative::Direction d;
    d.danm = std::move(dp.danm);
    d.dcpot = std::move(dp.dcpot);
    d.first = f;
    d.db = db.middleRows(f, a - f);
    d.g = dp.dlength.segment(f, a - f).asDiagonal() * b.middleRows(f, a - f) +
          sys.length().segment(f, a - f).asDiagonal() * d.db;
    out.derivative.add(std::move(d));
  }
  if (form_matrices) out.dmm = out.derivative.form();
  return out;
}

Eigen::Matrix3d rigid_added_mass(const PanelBody& body, double rho_f, const Vec2& centre) {
  const PanelSystem sys(body, false);
  const int p = sys.size();
  MatX b(p, 3);
  for (int i = 0; i < p; ++i) {
    b(i, 0) = sys.normal()[i].x();
    b(i, 1) = sys.normal()[i].y();
    b(i, 2) = cross(sys.control()[i] - centre, sys.normal()[i]);
  }
  const MatX psi = sys.cpot() * sys.solve(b);
  return -rho_f * psi.transpose() * sys.length().asDiagonal() * b;
}

}  // namespace fsdyn::swim
