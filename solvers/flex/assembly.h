// An AssembledModel is a FlexModel turned into the material description the equations of motion are built
// from (docs/reference/flexible-rig.md 2.6-2.7): every beam element as 4 Gauss material points and every rigid
// body as a point mass plus a rotary inertia, each with a position linear in the reduced elastic coordinates,
//   r = r0 + S eta,  phi = Psi eta   (o-frame, first-order attachment kinematics, spec 2.5),
// the constant structural stiffness K, and the constant sums the dynamics needs every step (so that one
// evaluation costs O(n^2), not O(points n^2)). Joint constraints (spec 1.5, eq. 6) are eliminated with a
// Boolean map d_full = P eta (the seed's I_a, I_b selection blocks).
// Invariants: all matrices have n = elastic_dofs() columns; P is n_full x n. Thread safety: immutable after
// assemble(); share freely between threads.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/common/physical_constants.h"
#include "solvers/flex/flex_model.h"

namespace fsdyn::flex {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct MaterialPoint {
  double mass = 0;
  Vec3 r0 = Vec3::Zero();
  Mat3X s;  // 3 x n
};

struct RotaryInertia {
  Mat3 inertia = Mat3::Zero();  // about its own centre, o axes (held fixed in o, as the seed)
  Mat3X psi;                    // 3 x n: small rotation phi = psi eta
};

// First-order motion of a material frame: displacement of its reference point and small rotation.
struct FrameMotion {
  Vec3 point = Vec3::Zero();
  Mat3X translation;  // 3 x n
  Mat3X rotation;     // 3 x n
  // Displacement map of a point rigidly attached to this frame.
  Mat3X translation_at(const Vec3& p) const;
};

struct BeamTip {
  std::string name;
  Eigen::RowVectorXd v, w;  // own tip deflections (local y, z), rows of length n
  Mat3 axes;                // columns: local x, y, z (o components)
  FrameMotion frame;        // full tip motion including the parent's
};

struct BodyFrame {
  std::string name;
  double mass = 0;
  FrameMotion frame;  // at the mass centre
};

// One Gauss point of the axial-preload (geometric stiffness) integral: N(s) = x^T W c_out - g m_out x^T b,
// W = |w|^2 1 - w w^T (centrifugal), b the vertical in o.
struct TensionPoint {
  double weight = 0;
  Vec3 axis = Vec3::Zero();
  double outboard_mass = 0;
  Vec3 outboard_moment = Vec3::Zero();  // sum m r0 over the material outboard of the point
  Eigen::RowVectorXd v_slope, w_slope;
};

struct AssembledModel {
  int n = 0;                          // reduced elastic coordinates
  int n_full = 0;                     // beam nodal coordinates before the joint constraints
  Eigen::MatrixXd p;                  // n_full x n
  std::vector<MaterialPoint> points;
  std::vector<RotaryInertia> rotors;
  std::vector<BeamTip> tips;
  std::vector<BodyFrame> bodies;
  std::vector<TensionPoint> tension_points;
  Eigen::MatrixXd k;                  // structural stiffness, n x n
  Eigen::MatrixXd m_ee;               // constant elastic mass block, n x n
  double lower_shaft_inertia = 0;
  double gravity = kStandardGravity;  // [m/s^2] the model's (FlexModel::gravity)
  bool geometric_stiffening = false;
  double stiffness_damping = 0;

  // Constant sums over points (index a, b = o axes).
  double mass = 0;
  Vec3 c0 = Vec3::Zero();               // sum m r0
  Mat3X s1;                             // sum m S
  Mat3 r0r0 = Mat3::Zero();             // sum m r0 r0^T
  std::array<Mat3X, 3> f_cols;          // F_b = sum m r0 S_b
  std::array<Eigen::MatrixXd, 9> pab;   // P^{ab} = sum m S_a^T S_b  (index 3a + b)
  std::array<Eigen::VectorXd, 9> fab;   // f_ab = sum m r0_b S_a^T
  Mat3 rotor_inertia = Mat3::Zero();    // sum I
  Mat3X rotor_psi;                      // sum I Psi
  Mat3X b0;                             // sum m r0~ S + sum I Psi
  // Geometric stiffness K_G = sum_ab W_ab kg_c[3a+b] + sum_a b_a kg_g[a] (empty unless stiffening).
  std::array<Eigen::MatrixXd, 9> kg_c;
  std::array<Eigen::MatrixXd, 3> kg_g;

  int beam_index(const std::string& name) const;
  int body_index(const std::string& name) const;
};

// Extra mass carried for the axial preload only (the liquid of a tank, which the dynamics sees through the
// liquid interface): mass at a reference point, attached to the named body.
struct PreloadMass {
  std::string body;
  double mass = 0;
  Vec3 centre = Vec3::Zero();
};

// Requires: validate_model(m) reported nothing.
AssembledModel assemble(const FlexModel& m, const std::vector<PreloadMass>& preload = {});

}  // namespace fsdyn::flex
