// The seed's parameter sets (docs/reference/rigid-pendulum.md section 3) as RigParams in the seed's US customary
// units, with the spec's common test settings (section 6): g = 32.174 ft/s^2, A_zz = 0.01 slug ft^2,
// rtol 1e-10, atol 1e-12, scenario IC (lambda1 = lambda2 = 0.05 rad, pendulums at the relative equilibrium
// of the run's own g), seed-run damping (c_theta = c_phi = 0.002 ft lbf s/rad), p derived by balancing the
// composite CM at the joint in 1 g (spec 3.6).
#pragma once

#include <string>

#include "solvers/rig/equilibrium.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig::test {

inline constexpr double kG = 32.174;  // ft/s^2

inline RigParams satell(double m_u, double m_p, double r, double cg, double l, double ixx, double iyy,
                        double izz, double omega, double g) {
  RigParams p;
  p.upper_mass = m_u;
  p.pendulum_mass = m_p;
  p.hinge_radius = r;
  p.hinge_height = cg;
  p.pendulum_length = l;
  p.i_xx = ixx;
  p.i_yy = iyy;
  p.i_zz = izz;
  p.shaft_inertia = 0.01;
  p.spin.rate = omega;
  p.gravity = g;
  p.cg_height = balanced_cg_height(p, omega, kG);
  p.lambda1 = p.lambda2 = 0.05;
  for (int i : {kTheta1, kPhi1, kTheta2, kPhi2}) p.damping.c[i] = 0.002;
  p.rtol = 1e-10;
  p.atol = 1e-12;
  p.sample_rate = 100;
  p.end_time = 2;
  return p;
}

// Appendix B Tables 1 and 2 (runs S1-S4, spec 3.3-3.4).
inline RigParams s_run(int k, double g = kG) {
  switch (k) {
    case 1: return satell(0.7254, 0.0354, 0.833, -0.7705, 0.1625, 0.464, 0.253, 0.448, 10.5, g);
    case 2: return satell(0.6924, 0.0354, 0.833, -0.6973, 0.1625, 0.444, 0.233, 0.448, 10.5, g);
    case 3: return satell(0.5701, 0.0354, 0.833, -0.4484, 0.1625, 0.200, 0.300, 0.320, 10.5, g);
    default: return satell(0.5701, 0.0354, 0.833, -0.4484, 0.1625, 0.200, 0.290, 0.320, 10.5, g);
  }
}

// Appendix A Table 1, reconstructed CAMS inputs, interpretation A (spec 3.6): 1S max axis, 3S min axis.
inline RigParams cams_run(bool three, double g = kG) {
  RigParams p = satell(1.4336, 0.2832, 1.0, 0.0, 0.325, three ? 3.46606 : 1.38606, three ? 2.48330 : 0.40330,
                       three ? 1.09725 : 1.23725, 10.47198, g);
  for (int i : {kTheta1, kPhi1, kTheta2, kPhi2}) p.damping.c[i] = 0.3;
  return p;
}

// Appendix A Table 2, reconstructed 1E/2E inputs with cg = -0.6 ft (spec 3.6): 1E min axis, 2E max axis.
inline RigParams experiment_run(bool two, double g = kG) {
  RigParams p = two ? satell(0.431 - 0.0708, 0.0354, 0.833, -0.6, 0.1625, 0.253, 0.195, 0.257, 7.3304, g)
                    : satell(0.507 - 0.0708, 0.0354, 0.833, -0.6, 0.1625, 0.317, 0.244, 0.154, 10.47198, g);
  p.cg_height = two ? -0.010 : 0.012;
  return p;
}

}  // namespace fsdyn::rig::test
