// Modal analysis about a steady spin (issue 4 item 3; docs/reference/flexible-rig.md 6.2, 6.5 G2): the static
// equilibrium eta* under the centrifugal and gravity loads at constant lambda3' = Omega (lambda1, lambda2 at
// their driven or zero values) solves h_e(eta*) = 0 (linear in eta); the equations are then linearised there
// by central differences of M q'' + h, giving M x'' + C x' + K x = 0 on the free coordinates (C gyroscopic),
// solved as the first-order eigenproblem. Frequencies are |Im s| / 2 pi; divergence shows as real s > 0.
// Invariants: none. Thread safety: pure function.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "solvers/flex/dynamics.h"

namespace fsdyn::flex {

struct Mode {
  double frequency_hz = 0;    // |Im s| / 2 pi
  double growth_rate = 0;     // Re s [1/s] (> 0: unstable)
  Eigen::VectorXd shape;      // |x| of the mode on the free coordinates, max-normalised
};

struct ModalResult {
  Eigen::VectorXd equilibrium;  // q* (3 + n)
  std::vector<int> free;        // indices of the free coordinates
  std::vector<Mode> modes;      // ascending frequency (divergent modes first with frequency 0)
  Eigen::MatrixXd m, c, k;      // the linearised system on the free coordinates
};

// driven[i]: lambda_i held (lambda1, lambda2 at 0; lambda3 = Omega t).
ModalResult modal_analysis(const AssembledModel& am, double spin_rate, std::array<bool, 3> driven,
                           const Inputs& in = {});

}  // namespace fsdyn::flex
