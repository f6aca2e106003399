#include "solvers/swim/table1.h"

namespace fsdyn::swim {

const std::vector<std::string>& table1_case_names() {
  static const std::vector<std::string> names = {"i",   "ii", "iii", "iv", "v",  "vi",
                                                 "vii", "viii", "ix", "x",  "xi", "xii"};
  return names;
}

std::optional<SwimParams> table1_case(const std::string& name) {
  SwimParams p;  // common values of spec 8.1, case i) defaults
  using K = StiffnessProfile::Kind;
  auto passive = [&](int n) {
    p.elements = n;
    p.panels_per_element = n == 3 ? 12 : 4;
    p.torque.amplitude = 0;
    p.v0_x = 0.1;
    p.v0_y = 1e-4;
    p.end_time = 100;
  };
  if (name == "i") {
    p.end_time = 120;
  } else if (name == "ii") {
    p.stiffness.ei = 10;
    p.end_time = 210;
  } else if (name == "iii") {
    p.torque.amplitude = 0.5;
    p.end_time = 400;
  } else if (name == "iv") {
    p.elements = 3;
    p.panels_per_element = 12;
    p.end_time = 100;
  } else if (name == "v") {
    p.torque.amplitude = 0.5;
    p.length = 2;
    p.end_time = 100;
  } else if (name == "vi") {
    p.stiffness.kind = K::kTwoPiece;
    p.stiffness.ei_head = 50;
    p.stiffness.ei_tail = 5;
    p.end_time = 200;
  } else if (name == "vii") {
    p.stiffness.kind = K::kLinear;
    p.stiffness.ei_head = 10;
    p.stiffness.ei_tail = 3;
    p.end_time = 200;
  } else if (name == "viii") {
    p.torque.switch_off_time = 50;
    p.end_time = 100;
  } else if (name == "ix") {
    p.torque.joint_mask.assign(8, false);
    for (int j = 0; j < 4; ++j) p.torque.joint_mask[j] = true;  // s_j < l/2: joints 1..4 (10.10)
    p.end_time = 400;
  } else if (name == "x") {
    passive(3);
  } else if (name == "xi") {
    passive(9);
  } else if (name == "xii") {
    passive(27);
  } else {
    return std::nullopt;
  }
  return p;
}

}  // namespace fsdyn::swim
