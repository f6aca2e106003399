// A BeamElement is the seed's two-node, two-plane cubic (Hermite) Euler-Bernoulli beam element: per node two
// transverse deflections and their slopes, d_g = (v1, v1', w1, w1', v2, v2', w2, w2'), v along local y, w along
// local z, longitudinally rigid, no torsion, no shear, no rotary inertia (docs/reference/flexible-rig.md 1.5, 2.1).
//
//   v(s) = H1 v1 + H2 v1' + H3 v2 + H4 v2',  H1 = 1 - 3x^2 + 2x^3, H2 = l(x - 2x^2 + x^3),
//   H3 = 3x^2 - 2x^3, H4 = l(x^3 - x^2),  x = s / l            (same for w)
//   k_g = J1^T k^(E Izz) J1 + J2^T k^(E Iyy) J2,   m_g = J1^T m^ J1 + J2^T m^ J2   (spec 2.1)
//
// The v-plane bends about local z (Izz), the w-plane about local y (Iyy) [spec 7 item 6].
// Invariants: none. Thread safety: pure functions.
#pragma once

#include <array>

#include <Eigen/Core>

namespace fsdyn::flex {

using Mat8 = Eigen::Matrix<double, 8, 8>;
using Row8 = Eigen::Matrix<double, 1, 8>;

// Cross-section and material of a beam. SI units.
struct BeamSection {
  double youngs_modulus = 0.21e12;  // [Pa] E
  double density = 7833.0;          // [kg/m^3] rho
  double area = 0;                  // [m^2] A
  double iyy = 0;                   // [m^4] second moment about local y (resists w)
  double izz = 0;                   // [m^4] second moment about local z (resists v)
  double mass_per_length() const { return density * area; }
  static BeamSection circular(double diameter, double e = 0.21e12, double rho = 7833.0);
  static BeamSection rectangular(double width_y, double height_z, double e = 0.21e12, double rho = 7833.0);
};

// Hermite shape values at x = s/l in [0, 1] for one plane: (H1, H2, H3, H4), and their s-derivatives.
std::array<double, 4> hermite(double x, double l);
std::array<double, 4> hermite_ds(double x, double l);
std::array<double, 4> hermite_ds2(double x, double l);

// Rows of the displacement interpolation: v(s) = v_row * d_g, w(s) = w_row * d_g, and their slopes.
Row8 v_row(double s, double l);
Row8 w_row(double s, double l);
Row8 v_slope_row(double s, double l);
Row8 w_slope_row(double s, double l);

// Closed-form element matrices (spec 2.1).
Mat8 element_stiffness(const BeamSection& sec, double l);
Mat8 element_mass(const BeamSection& sec, double l);
// Geometric (stress) stiffness for a constant axial tension n [N]: n * int (v'^T v' + w'^T w') ds.
Mat8 element_geometric_stiffness(double tension, double l);
// Consistent load vector of a uniform transverse load (qy, qz) [N/m].
Eigen::Matrix<double, 8, 1> element_uniform_load(double qy, double qz, double l);

// 4-point Gauss-Legendre rule on [0, l]: positions and weights (weights sum to l). Exact to degree 7, hence
// for every element integral of this solver (degree <= 6) [spec 2.1].
struct GaussRule {
  std::array<double, 4> s;
  std::array<double, 4> w;
};
GaussRule gauss4(double l);

}  // namespace fsdyn::flex
