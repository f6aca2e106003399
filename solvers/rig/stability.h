// Linear stability of the rig's relative equilibrium under a driven constant spin Omega = spin.rate
// (docs/reference/rigid-pendulum.md sections 5.3-5.6): the linearisation M x'' + (G + C) x' + K x = 0 in the six
// free coordinates (lambda1, lambda2, theta1, phi1, theta2, phi2), its eigenvalues, the index of the
// effective-potential Hessian K = grad^2 (V - 1/2 M_psipsi Omega^2) with the Kelvin-Tait-Chetaev
// classification, the seed's balance rules (Appendix B Eq. 11 and 15) and the exact zero-g pinned-rig
// thresholds (spec 5.5).
//
// Free-spin specs are analysed as if driven at spin.rate (the rig's configuration; spec 5.5). Pure functions
// of the parameters; thread-safe.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/rig/rig_model.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

struct Linearization {
  Vec7 q_eq;    // equilibrium coordinates (psi = 0)
  double residual = 0;  // max |qdd_f| at the equilibrium with zero relative rates (should be ~1e-15)
  Mat6 mass;       // M_ff
  Mat6 gyroscopic; // G, skew-symmetric part of d b_f / d qdot_f
  Mat6 damping;    // C = diag(c_f) plus any symmetric part of d b_f / d qdot_f (zero in theory)
  Mat6 stiffness;  // K = d b_f / d q_f = Hessian of the effective potential U (symmetrised)
  Mat12 state;     // A = [[0, I], [-M^-1 K, -M^-1 (G + C)]]
};

// Linearises about the relative equilibrium at Omega = p.spin.rate. K is a Richardson-extrapolated central
// difference of the analytic b (error ~1e-10 relative); G + C are exact up to round-off because b is
// quadratic in the rates.
Linearization linearize(const RigParams& p);

enum class HessianClass {
  kPositiveDefinite,  // stable; asymptotically stable with pervasive damping (h is a Lyapunov function)
  kOddIndex,          // unstable whatever the damping (a real positive root: divergence)
  kEvenIndex,         // may be gyroscopically stable without damping; unstable with pervasive damping
  kSingular,          // a zero eigenvalue within tolerance: linear test inconclusive
};

enum class Verdict {
  kAsymptoticallyStable = 0,  // every eigenvalue has Re < -tol
  kMarginallyStable = 1,      // max Re within +-tol (neutral: undamped, or the zero-g +-i Omega pair)
  kUnstable = 2,              // some Re > tol
};

// The seed's McIntyre-Miyagi balance rules (Appendix B) from composite inertias about the composite CM.
struct BalanceRules {
  double eq11_threshold = 0;  // (cg)^2 / (r / (2 m_p l) + 1 / M_tot): Mode 1 needs I_z - I_y above it
  double eq11_margin = 0;     // (I_z - I_y) - threshold
  double eq15_threshold = 0;  // 2 m_p l (r + l): Mode 4 needs I_z - I_x above it
  double eq15_margin = 0;
  bool eq11_pass() const { return eq11_margin > 0; }
  bool eq15_pass() const { return eq15_margin > 0; }
};

// Eq. 11 and 15 for given composite inertias (i_x, i_y, i_z), pendulum and hinge geometry and total mass.
BalanceRules seed_balance_rules(double i_x, double i_y, double i_z, double m_p, double l, double r, double cg,
                                double total_mass);

struct StabilityAnalysis {
  double spin_rate = 0;
  double droop = 0;  // delta
  Linearization lin;
  std::vector<std::complex<double>> eigenvalues;  // 12, sorted by descending real part, then imaginary
  double max_real_part = 0;
  double tolerance = 0;  // |Re| below this counts as zero for the verdict
  Eigen::Matrix<double, 6, 1> hessian_eigenvalues;  // ascending
  int hessian_index = 0;  // number of negative eigenvalues of K
  HessianClass hessian_class = HessianClass::kPositiveDefinite;
  Verdict verdict = Verdict::kMarginallyStable;
  Vec3 composite_inertia;  // about O at the equilibrium of the spec's g (spec 3.6)
  double total_mass = 0;
  BalanceRules seed_rules;  // with composite_inertia
  // Exact zero-g pinned-rig thresholds (spec 5.5) with the zero-g composite inertias (rods horizontal).
  Vec3 composite_inertia_zero_g;
  double mode1_threshold = 0, mode1_margin = 0;  // I_z - I_y > 2 m_p l cg^2 / r
  double mode4_threshold = 0, mode4_margin = 0;  // I_z - I_x > 2 m_p l (r + l)
};

StabilityAnalysis analyze_stability(const RigParams& p);

std::string to_string(HessianClass c);
std::string to_string(Verdict v);

}  // namespace fsdyn::rig
