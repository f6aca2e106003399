// The seed's spinning test rig (docs/reference/flexible-rig.md 1.2-1.3, Part II data) written as a FlexModel:
// upper shaft and cross bar (rigid), two elastic (or rigid) arms, rigid T-heads, four threaded rods and two
// tanks on two-beam mounts. Side 2 is side 1 rotated 180 degrees about k_o. This is only one input; the
// solver knows nothing of it.
// Invariants: none. Thread safety: pure function.
#pragma once

#include "solvers/flex/flex_model.h"

namespace fsdyn::flex {

struct SeedRigOptions {
  int arm_elements = 1;            // [-] per arm (ignored for a rigid arm)
  int rod_elements = 1;            // [-] per rod
  bool rigid_arm = false;          // seed 2.3 reproduction uses a rigid arm (spec 7 item 1)
  double arm_width = 0.0254;       // [m] circumferential (placeholder section, spec 7 item 1)
  double arm_height = 0.0127;      // [m] vertical
  double rod_diameter = 0.005;     // [m] effective bending diameter (spec 7 item 11)
  double rod_spacing = 0.085;      // [m] s_r (spec 7 item 4)
  double tank_mass = 1.96;         // [kg] rigid tank body (1.96 incl. liquid in paper mode; 0.792 dry)
  double upper_shaft_length = 0.127;  // [m] L_us (spec 7 item 3)
};

FlexModel seed_rig(const SeedRigOptions& o = {});

// Uniform box inertia about its centre, axes along the box edges (dx, dy, dz) [m].
Mat3 box_inertia(double mass, double dx, double dy, double dz);

}  // namespace fsdyn::flex
