// A FlexModel is the input description of a flexible spinning rig: elastic beam members and rigid bodies
// joined by joints into a tree hanging from the hub frame o, which turns on a Hooke joint at the origin
// (docs/reference/flexible-rig.md sections 1-2). Nothing about the seed's rig is hard-wired: seed_rig.h builds it
// as one example. All positions and directions are o-frame components in the undeformed reference
// configuration, origin at the joint centre O, k_o the shaft axis.
//
// Joints (spec 1.5, 2.5):
//   kClamp          child (beam root or rigid body) rigidly fixed to parent: "hub" (the frame o), a beam's
//                   tip cross-section, or a rigid body.
//   kTwoBeamMount   child rigid body carried by the tips of two parallel beams (the seed's tank on two rods,
//                   App. E eq. 6): equal tip deflections along local y, equal slopes w', zero slopes v';
//                   the difference of the w deflections is a twist of the body about the beams' axis.
// Invariants: none (plain data; validate_model() checks it). Thread safety: plain value type.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "solvers/common/field_violations.h"
#include "solvers/common/physical_constants.h"
#include "solvers/flex/beam_element.h"

namespace fsdyn::flex {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline const char* const kHub = "hub";  // parent name of the hub frame o

struct BeamMember {
  std::string name;
  Vec3 root = Vec3::Zero();      // [m] clamped end, o-frame
  Vec3 axis = Vec3::UnitX();     // [-] local x (along the beam), normalised on use
  Vec3 y_axis = Vec3::UnitY();   // [-] hint for local y (orthogonalised against x)
  double length = 0;             // [m]
  BeamSection section;
  int elements = 1;              // [-] number of equal cubic elements
};

struct RigidBody {
  std::string name;
  double mass = 0;                  // [kg]
  Vec3 centre = Vec3::Zero();       // [m] mass centre, o-frame
  Mat3 inertia = Mat3::Zero();      // [kg m^2] about the mass centre, o axes
};

enum class JointType { kClamp, kTwoBeamMount };

struct Joint {
  JointType type = JointType::kClamp;
  std::string child;                 // a beam (clamp only) or rigid body
  std::vector<std::string> parents;  // one for kClamp ("hub", beam or body), two beams for kTwoBeamMount
};

// How a beam's own material moves with a moving parent (spec 7 item 8): kSeed keeps the beam's frame fixed in
// o for its own kinetic energy (the seed's choice; children still follow the parent's tip); kConsistent
// carries it with the parent tip's first-order motion.
enum class AttachmentMode { kSeed, kConsistent };

struct FlexModel {
  std::vector<BeamMember> beams;
  std::vector<RigidBody> bodies;
  std::vector<Joint> joints;
  double lower_shaft_inertia = 3.0e-4;  // [kg m^2] about the spin axis (spec 2.5); only the torque sees it
  double gravity = kStandardGravity;    // [m/s^2] along -e3 (the seed builder sets kSeedGravity)
  bool geometric_stiffening = false;    // add the axial-preload stiffness (spec 1.6, 6.2 R3)
  AttachmentMode attachment = AttachmentMode::kSeed;
  double stiffness_damping = 0;         // [s] beta_K of a viscous matrix C_v = beta_K K (spec 2.4 c_v)
};

// Appends every problem of the model to `out` (paths: beams[i].length, joints[j].parents, ...): positive
// section data and lengths, unique names, each member attached exactly once, parents that exist, no cycle,
// every member connected to the hub, two-beam mounts on parallel beams with a common parent.
void validate_model(const FlexModel& m, FieldViolations& out);

}  // namespace fsdyn::flex
