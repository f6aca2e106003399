#include "solvers/flex/beam_element.h"

#include <cmath>
#include <numbers>

namespace fsdyn::flex {

BeamSection BeamSection::circular(double diameter, double e, double rho) {
  BeamSection s;
  s.youngs_modulus = e;
  s.density = rho;
  s.area = std::numbers::pi * diameter * diameter / 4.0;
  s.iyy = s.izz = std::numbers::pi * std::pow(diameter, 4) / 64.0;
  return s;
}

BeamSection BeamSection::rectangular(double width_y, double height_z, double e, double rho) {
  BeamSection s;
  s.youngs_modulus = e;
  s.density = rho;
  s.area = width_y * height_z;
  s.iyy = width_y * std::pow(height_z, 3) / 12.0;  // bending in z (w) about y
  s.izz = height_z * std::pow(width_y, 3) / 12.0;  // bending in y (v) about z
  return s;
}

std::array<double, 4> hermite(double x, double l) {
  const double x2 = x * x, x3 = x2 * x;
  return {1 - 3 * x2 + 2 * x3, l * (x - 2 * x2 + x3), 3 * x2 - 2 * x3, l * (x3 - x2)};
}

std::array<double, 4> hermite_ds(double x, double l) {
  const double x2 = x * x;
  return {(-6 * x + 6 * x2) / l, 1 - 4 * x + 3 * x2, (6 * x - 6 * x2) / l, 3 * x2 - 2 * x};
}

std::array<double, 4> hermite_ds2(double x, double l) {
  return {(-6 + 12 * x) / (l * l), (-4 + 6 * x) / l, (6 - 12 * x) / (l * l), (6 * x - 2) / l};
}

namespace {
// Places the 4 plane values into the 8-vector at offset 0 (v-plane) or 2 (w-plane): (q1, q1', q2, q2') go to
// element positions (o, o+1, o+4, o+5) [J1, J2 of spec 2.1].
Row8 place(const std::array<double, 4>& h, int o) {
  Row8 r = Row8::Zero();
  r(o) = h[0];
  r(o + 1) = h[1];
  r(o + 4) = h[2];
  r(o + 5) = h[3];
  return r;
}

Eigen::Matrix4d plane_stiffness(double ei, double l) {
  Eigen::Matrix4d k;
  k << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l,
      -6 * l, 4 * l * l;
  return ei / (l * l * l) * k;
}

Eigen::Matrix4d plane_mass(double rho_a, double l) {
  Eigen::Matrix4d m;
  m << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l,
      -3 * l * l, -22 * l, 4 * l * l;
  return rho_a * l / 420.0 * m;
}

void scatter(Mat8& out, const Eigen::Matrix4d& k, int o) {
  const int idx[4] = {o, o + 1, o + 4, o + 5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(idx[i], idx[j]) += k(i, j);
}
}  // namespace

Row8 v_row(double s, double l) { return place(hermite(s / l, l), 0); }
Row8 w_row(double s, double l) { return place(hermite(s / l, l), 2); }
Row8 v_slope_row(double s, double l) { return place(hermite_ds(s / l, l), 0); }
Row8 w_slope_row(double s, double l) { return place(hermite_ds(s / l, l), 2); }

Mat8 element_stiffness(const BeamSection& sec, double l) {
  Mat8 k = Mat8::Zero();
  scatter(k, plane_stiffness(sec.youngs_modulus * sec.izz, l), 0);
  scatter(k, plane_stiffness(sec.youngs_modulus * sec.iyy, l), 2);
  return k;
}

Mat8 element_mass(const BeamSection& sec, double l) {
  Mat8 m = Mat8::Zero();
  scatter(m, plane_mass(sec.mass_per_length(), l), 0);
  scatter(m, plane_mass(sec.mass_per_length(), l), 2);
  return m;
}

Mat8 element_geometric_stiffness(double tension, double l) {
  // Closed form n/(30 l) [36, 3l, -36, 3l; 3l, 4l^2, -3l, -l^2; ...] (Przemieniecki 1968, eq. 15.44).
  Eigen::Matrix4d g;
  g << 36, 3 * l, -36, 3 * l, 3 * l, 4 * l * l, -3 * l, -l * l, -36, -3 * l, 36, -3 * l, 3 * l, -l * l, -3 * l,
      4 * l * l;
  g *= tension / (30.0 * l);
  Mat8 k = Mat8::Zero();
  scatter(k, g, 0);
  scatter(k, g, 2);
  return k;
}

Eigen::Matrix<double, 8, 1> element_uniform_load(double qy, double qz, double l) {
  Eigen::Matrix<double, 8, 1> f = Eigen::Matrix<double, 8, 1>::Zero();
  const double p[4] = {l / 2, l * l / 12, l / 2, -l * l / 12};
  const int iv[4] = {0, 1, 4, 5}, iw[4] = {2, 3, 6, 7};
  for (int i = 0; i < 4; ++i) {
    f(iv[i]) = qy * p[i];
    f(iw[i]) = qz * p[i];
  }
  return f;
}

GaussRule gauss4(double l) {
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double xi[4] = {-b, -a, a, b}, wi[4] = {wb, wa, wa, wb};
  GaussRule g;
  for (int i = 0; i < 4; ++i) {
    g.s[i] = 0.5 * l * (1.0 + xi[i]);
    g.w[i] = 0.5 * l * wi[i];
  }
  return g;
}

}  // namespace fsdyn::flex
