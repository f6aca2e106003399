#include "solvers/flex/seed_rig.h"

#include <numbers>

namespace fsdyn::flex {

Mat3 box_inertia(double m, double dx, double dy, double dz) {
  Mat3 i = Mat3::Zero();
  i(0, 0) = m * (dy * dy + dz * dz) / 12.0;
  i(1, 1) = m * (dx * dx + dz * dz) / 12.0;
  i(2, 2) = m * (dx * dx + dy * dy) / 12.0;
  return i;
}

FlexModel seed_rig(const SeedRigOptions& o) {
  constexpr double rho = 0.7833e4, e = 0.21e12;
  const double lus = o.upper_shaft_length, r_tip = 0.254, l_arm = 0.165, r_root = r_tip - l_arm;
  const double l_rod = 0.29, th_head = 0.019, l_head = 0.104, drop_box = 0.057;
  FlexModel m;
  m.gravity = kSeedGravity;  // the seed's rounded g (docs/reference/flexible-rig.md)
  m.lower_shaft_inertia = 3.0e-4;
  // Upper shaft: solid cylinder radius 0.0127 from O to L_us (spec 2.5).
  {
    const double a = 0.0127, ms = rho * std::numbers::pi * a * a * lus;
    Mat3 i = Mat3::Zero();
    i(0, 0) = i(1, 1) = ms * (a * a / 4 + lus * lus / 12);
    i(2, 2) = ms * a * a / 2;
    m.bodies.push_back({"upper_shaft", ms, Vec3(0, 0, lus / 2), i});
    m.joints.push_back({JointType::kClamp, "upper_shaft", {kHub}});
  }
  // Cross bar 1.219 x 0.0254 x 0.00635 along j_o at the shaft top [spec 7 item 2].
  {
    const double lx = 0.0254, ly = 1.219, lz = 0.00635, mc = rho * lx * ly * lz;
    m.bodies.push_back({"cross_bar", mc, Vec3(0, 0, lus), box_inertia(mc, lx, ly, lz)});
    m.joints.push_back({JointType::kClamp, "cross_bar", {kHub}});
  }
  const BeamSection rod = BeamSection::circular(o.rod_diameter, e, rho);
  const BeamSection arm = BeamSection::rectangular(o.arm_width, o.arm_height, e, rho);
  for (int side = 1; side <= 2; ++side) {
    const double sg = side == 1 ? 1.0 : -1.0;  // side 2 = diag(-1, -1, 1) of side 1
    const std::string sfx = std::to_string(side);
    const Vec3 ex(sg, 0, 0), ey(0, sg, 0);
    std::string head_parent;
    if (o.rigid_arm) {
      const double ma = arm.mass_per_length() * l_arm;
      m.bodies.push_back({"arm" + sfx, ma, Vec3(sg * (r_root + l_arm / 2), 0, lus),
                          box_inertia(ma, l_arm, o.arm_width, o.arm_height)});
      m.joints.push_back({JointType::kClamp, "arm" + sfx, {kHub}});
      head_parent = "arm" + sfx;
    } else {
      BeamMember b;
      b.name = "arm" + sfx;
      b.root = Vec3(sg * r_root, 0, lus);
      b.axis = ex;
      b.y_axis = ey;
      b.length = l_arm;
      b.section = arm;
      b.elements = o.arm_elements;
      m.beams.push_back(b);
      m.joints.push_back({JointType::kClamp, b.name, {kHub}});
      head_parent = b.name;
    }
    const double mh = rho * th_head * th_head * l_head;
    m.bodies.push_back({"head" + sfx, mh, Vec3(sg * r_tip, 0, lus), box_inertia(mh, th_head, l_head, th_head)});
    m.joints.push_back({JointType::kClamp, "head" + sfx, {head_parent}});
    const char* tag[2] = {"a", "b"};
    for (int k = 0; k < 2; ++k) {
      BeamMember r;
      r.name = "rod" + sfx + tag[k];
      const double y = (k == 0 ? 0.5 : -0.5) * o.rod_spacing;
      r.root = Vec3(sg * r_tip, sg * y, lus - th_head / 2);
      r.axis = Vec3(0, 0, -1);
      r.y_axis = ey;
      r.length = l_rod;
      r.section = rod;
      r.elements = o.rod_elements;
      m.beams.push_back(r);
      m.joints.push_back({JointType::kClamp, r.name, {"head" + sfx}});
    }
    const Vec3 centre(sg * r_tip, 0, lus - th_head / 2 - l_rod - drop_box);
    m.bodies.push_back({"tank" + sfx, o.tank_mass, centre, box_inertia(o.tank_mass, 0.165, 0.165, 0.114)});
    m.joints.push_back({JointType::kTwoBeamMount, "tank" + sfx, {"rod" + sfx + "a", "rod" + sfx + "b"}});
  }
  return m;
}

}  // namespace fsdyn::flex
