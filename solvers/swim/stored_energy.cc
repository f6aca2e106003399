#include "solvers/swim/stored_energy.h"

namespace fsdyn::swim {

void MidpointStoredEnergy::joint_terms(const VecX& a, const VecX& b, int j, double& s, Eigen::Vector4d& g,
                                       Eigen::Matrix4d& h) const {
  const int i1 = Chain::theta_index(j), i2 = Chain::theta_index(j + 1);
  const double d1 = b[i1] - a[i1], d2 = b[i2] - a[i2];
  const double u = 0.5 * (a[i2] + b[i2] - a[i1] - b[i1]);
  const Eigen::Vector4d e1(1, 0, -1, 0), e2(0, 1, 0, -1), w(-0.5, 0.5, -0.5, 0.5);
  const double sg = std::sin(u), cg = std::cos(u);
  const Eigen::Vector4d gg = cg * w;
  const Eigen::Matrix4d hg = -sg * w * w.transpose();
  if (variant_ == LagrangianVariant::kAngle) {
    s = sg;
    g = gg;
    h = hg;
    return;
  }
  // c = cos(D/2): grad c = (sin(D/2)/2) e, hess c = -(cos(D/2)/4) e e^T with D = b - a.
  const double c1 = std::cos(0.5 * d1), s1 = std::sin(0.5 * d1);
  const double c2 = std::cos(0.5 * d2), s2 = std::sin(0.5 * d2);
  const Eigen::Vector4d gc1 = 0.5 * s1 * e1, gc2 = 0.5 * s2 * e2;
  const Eigen::Matrix4d hc1 = -0.25 * c1 * e1 * e1.transpose(), hc2 = -0.25 * c2 * e2 * e2.transpose();
  s = c1 * c2 * sg;
  g = c2 * sg * gc1 + c1 * sg * gc2 + c1 * c2 * gg;
  h = c2 * sg * hc1 + c1 * sg * hc2 + c1 * c2 * hg + sg * (gc1 * gc2.transpose() + gc2 * gc1.transpose()) +
      c2 * (gc1 * gg.transpose() + gg * gc1.transpose()) + c1 * (gc2 * gg.transpose() + gg * gc2.transpose());
}

double MidpointStoredEnergy::value(const VecX& a, const VecX& b) const {
  double w = 0;
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < ei_.size(); ++j) {
    double s;
    joint_terms(a, b, static_cast<int>(j), s, g, h);
    w += ei_[j] * s * s / (2 * dl_);
  }
  return w;
}

VecX MidpointStoredEnergy::grad_a(const VecX& a, const VecX& b) const {
  VecX out = VecX::Zero(a.size());
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < ei_.size(); ++j) {
    double s;
    const int jj = static_cast<int>(j);
    joint_terms(a, b, jj, s, g, h);
    const double f = ei_[j] / dl_ * s;  // dW/dx = (EI/dl) S dS/dx
    out[Chain::theta_index(jj)] += f * g[0];
    out[Chain::theta_index(jj + 1)] += f * g[1];
  }
  return out;
}

VecX MidpointStoredEnergy::grad_b(const VecX& a, const VecX& b) const {
  VecX out = VecX::Zero(a.size());
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < ei_.size(); ++j) {
    double s;
    const int jj = static_cast<int>(j);
    joint_terms(a, b, jj, s, g, h);
    const double f = ei_[j] / dl_ * s;
    out[Chain::theta_index(jj)] += f * g[2];
    out[Chain::theta_index(jj + 1)] += f * g[3];
  }
  return out;
}

MatX MidpointStoredEnergy::hess_ab(const VecX& a, const VecX& b) const {
  MatX out = MatX::Zero(a.size(), a.size());
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < ei_.size(); ++j) {
    double s;
    const int jj = static_cast<int>(j);
    joint_terms(a, b, jj, s, g, h);
    // d2W = (EI/dl) (grad S grad S^T + S hess S).
    const Eigen::Matrix4d hw = ei_[j] / dl_ * (g * g.transpose() + s * h);
    const int idx[2] = {Chain::theta_index(jj), Chain::theta_index(jj + 1)};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) out(idx[r], idx[c]) += hw(r, 2 + c);
  }
  return out;
}

MatX MidpointStoredEnergy::hess_bb(const VecX& a, const VecX& b) const {
  MatX out = MatX::Zero(a.size(), a.size());
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (std::size_t j = 0; j < ei_.size(); ++j) {
    double s;
    const int jj = static_cast<int>(j);
    joint_terms(a, b, jj, s, g, h);
    const Eigen::Matrix4d hw = ei_[j] / dl_ * (g * g.transpose() + s * h);
    const int idx[2] = {Chain::theta_index(jj), Chain::theta_index(jj + 1)};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) out(idx[r], idx[c]) += hw(2 + r, 2 + c);
  }
  return out;
}

}  // namespace fsdyn::swim
