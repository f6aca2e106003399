// The analytic steady free surface of liquid in solid-body rotation in a partly filled sphere whose centre
// sits at arm d from a vertical spin axis (docs/reference/sloshing-cfd.md section 6.1, the reference of tests
// A3, A4, A5 and R-H1..R-I3). Nondimensional: lengths / R, z up, x pointing away from the spin axis, sphere
// centre at the origin. Relative rest gives p / rho = -g z + Omega^2 rho_axis^2 / 2 + const, so the surface is
//   $z_s(x, y) = a [(x + d^*)^2 + y^2] + c,\quad a = \Omega^2 R / (2 g),\ d^* = d / R,$
// with c fixed by the liquid volume f (4/3) pi: V(c) = int_{-1}^{1} A(z) dz, A(z) the part of the sphere's
// slice (disc of radius sqrt(1 - z^2)) outside the circle of radius sqrt((z - c)/a) about the spin axis,
// closed-form circle-circle lens; composite Simpson in the polar angle (smooth at the poles) and bisection
// in c to 1e-12.
//
// Wall heights: on the meridian at sensor azimuth psi, solve sin(t) = z_s(cos(t) e(psi)) for the elevation
// t, h / R = sin t. Sensor azimuths (wall_sensor.h): psi = 0 inboard (towards the spin axis, -x),
// 180 deg outboard (+x), 90 deg the trailing side (-y) for a positive spin about +z; e(psi) =
// (-cos psi, -sin psi, 0).
//
// Invariants: a >= 0, d* >= 0, 0 < f < 1; for a = 0 the surface is the flat plane z = c.
// Thread safety: immutable value type.
#pragma once

namespace fsdyn::slosh {

class SteadyParaboloid {
 public:
  // Requires: a >= 0, arm >= 0, 0 < fill < 1, all finite.
  SteadyParaboloid(double a, double arm, double fill_fraction = 0.5);
  // From dimensional data: Omega (rad/s), R (m), d (m), g (m/s^2).
  static SteadyParaboloid from_rig(double omega, double radius, double arm, double g, double fill_fraction = 0.5);

  double a() const { return a_; }
  double arm() const { return arm_; }
  double c() const { return c_; }
  // z_s(x, y) / R at the nondimensional point (x, y).
  double height(double x, double y) const { return a_ * ((x + arm_) * (x + arm_) + y * y) + c_; }
  // h / R of the contact point on the sphere of nondimensional radius `radius` (1 = the wall; < 1 a sensor
  // path inside the wall) at sensor azimuth psi (rad). NaN if the surface does not meet that meridian.
  double wall_height(double psi, double radius = 1.0) const;
  // Nondimensional liquid volume below the surface with offset c (the function that c is solved from).
  double liquid_volume(double c) const;

 private:
  double a_, arm_, fill_, c_;
};

// Radius / R of the cylindrical free surface coaxial with the spin axis in a sphere at zero gravity (spec 6.2):
// liquid outside a cylinder of radius r_c, r_c = sqrt(1 - f^(2/3)); 0.6083 for f = 0.5.
double zero_gravity_interface_radius(double fill_fraction);

}  // namespace fsdyn::slosh
