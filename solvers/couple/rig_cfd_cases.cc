#include "solvers/couple/rig_cfd_cases.h"

#include "solvers/couple/rig_cfd_equivalents.h"

namespace fsdyn::couple {

namespace {

constexpr double kSlug = 14.593903, kFoot = 0.3048, kSlugFt2 = 1.3558179;

TankLiquidSpec water_sphere(double radius, int cells_per_radius) {
  TankLiquidSpec t;
  t.shape = slosh::TankShape::sphere(radius);
  t.fill_fraction = 0.5;
  t.liquid = {998.2, 1.002e-3};  // water at 20 C
  t.cells_per_radius = cells_per_radius;
  return t;
}

}  // namespace

RigCfdParams s2_cfd_rig(int cells_per_radius) {
  // docs/reference/rigid-pendulum.md 3.3 (S2) and 3.6 (p = 0.076004 ft).
  rig::RigParams wet;
  wet.upper_mass = 0.6924 * kSlug;
  wet.i_xx = 0.444 * kSlugFt2;
  wet.i_yy = 0.233 * kSlugFt2;
  wet.i_zz = 0.448 * kSlugFt2;
  wet.cg_height = 0.076004 * kFoot;
  wet.shaft_inertia = 0.01 * kSlugFt2;
  wet.hinge_radius = 0.833 * kFoot;
  wet.hinge_height = -0.6973 * kFoot;
  wet.spin.rate = 10.5;
  wet.gravity = 9.80665;
  wet.lambda1 = 0.05;
  wet.lambda2 = 0.05;
  wet.end_time = 10;
  // Six-inch spheres (docs/reference/rigid-pendulum.md 2.7): a = 3 in.
  return dry_rig_from_seed(wet, water_sphere(0.25 * kFoot, cells_per_radius));
}

RigCfdParams s3_cfd_rig(int cells_per_radius) {
  // docs/reference/rigid-pendulum.md 3.1 (3S) and 3.6 (inputs A; p = 0.02792 ft).
  rig::RigParams wet;
  wet.upper_mass = 1.4336 * kSlug;
  wet.i_xx = 3.46606 * kSlugFt2;
  wet.i_yy = 2.48330 * kSlugFt2;
  wet.i_zz = 1.09725 * kSlugFt2;
  wet.cg_height = 0.02792 * kFoot;
  wet.shaft_inertia = 0.01 * kSlugFt2;
  wet.hinge_radius = 1.0 * kFoot;
  wet.hinge_height = 0;
  wet.spin.rate = 10.47198;
  wet.gravity = 9.80665;
  wet.lambda1 = 0.05;
  wet.lambda2 = 0.05;
  wet.end_time = 30;
  return dry_rig_from_seed(wet, water_sphere(0.5 * kFoot, cells_per_radius));
}

}  // namespace fsdyn::couple
