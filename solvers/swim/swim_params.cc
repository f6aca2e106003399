#include "solvers/swim/swim_params.h"

#include <cmath>

namespace fsdyn::swim {

void validate(const SwimParams& p, FieldViolations& out) {
  FieldViolations beam = out.scoped("beam");
  beam.require_positive("length", p.length);
  if (p.elements < 2 || p.elements > 200)
    beam.add("elements", "must be an integer in [2, 200], got " + std::to_string(p.elements));
  beam.require_positive("mass_per_length", p.mass_per_length);
  beam.require_non_negative("rotary_inertia_per_length", p.rotary_inertia_per_length);
  FieldViolations st = beam.scoped("stiffness");
  const auto& s = p.stiffness;
  using K = StiffnessProfile::Kind;
  switch (s.kind) {
    case K::kUniform: st.require_non_negative("uniform", s.ei); break;
    case K::kTwoPiece:
      st.require_non_negative("two_piece.head", s.ei_head);
      st.require_non_negative("two_piece.tail", s.ei_tail);
      st.require_in_open_range("two_piece.split", s.split, 0.0, 1.0);
      break;
    case K::kLinear:
      st.require_non_negative("linear.head", s.ei_head);
      st.require_non_negative("linear.tail", s.ei_tail);
      break;
    case K::kPerJoint:
      if (static_cast<int>(s.per_joint.size()) != p.elements - 1)
        st.add("per_joint.values", "must have elements - 1 = " + std::to_string(p.elements - 1) +
                                       " entries, got " + std::to_string(s.per_joint.size()));
      for (std::size_t j = 0; j < s.per_joint.size(); ++j)
        st.require_non_negative("per_joint.values[" + std::to_string(j) + "]", s.per_joint[j]);
      break;
  }
  FieldViolations fluid = out.scoped("fluid");
  fluid.require_non_negative("density", p.fluid_density);
  const bool user_outline = !p.outline_s.empty() || !p.outline_half_width.empty();
  if (!user_outline) fluid.require_positive("half_thickness", p.half_thickness);
  if (p.panels_per_element < 2 || p.panels_per_element > 64 || p.panels_per_element % 2 != 0)
    fluid.add("panels_per_element", "must be an even integer in [2, 64], got " +
                                        std::to_string(p.panels_per_element));
  if (user_outline) {
    FieldViolations ol = fluid.scoped("outline");
    if (p.outline_s.size() != p.outline_half_width.size() || p.outline_s.size() < 2)
      ol.add("s_over_l", "needs at least 2 stations and as many half_width entries (got " +
                              std::to_string(p.outline_s.size()) + " and " +
                              std::to_string(p.outline_half_width.size()) + ")");
    for (std::size_t i = 0; i < p.outline_s.size(); ++i) {
      const std::string f = "s_over_l[" + std::to_string(i) + "]";
      if (ol.require_in_range(f, p.outline_s[i], 0.0, 1.0) && i > 0 && !(p.outline_s[i] > p.outline_s[i - 1]))
        ol.add(f, "must be strictly increasing");
    }
    for (std::size_t i = 0; i < p.outline_half_width.size(); ++i) {
      const std::string f = "half_width[" + std::to_string(i) + "]";
      if (!ol.require_non_negative(f, p.outline_half_width[i])) continue;
      // A source-only panel body needs thickness (spec 6.1): zero is allowed only at the tips.
      const bool inside = i < p.outline_s.size() && p.outline_s[i] > 0.0 && p.outline_s[i] < 1.0;
      if (inside && p.outline_half_width[i] == 0.0) ol.add(f, "must be > 0 away from the tips (s / l in (0, 1))");
    }
  }
  FieldViolations tq = out.scoped("torque");
  tq.require_finite("amplitude", p.torque.amplitude);
  tq.require_finite("frequency", p.torque.frequency);
  tq.require_finite("wave_number", p.torque.wave_number);
  if (!p.torque.joint_mask.empty() && static_cast<int>(p.torque.joint_mask.size()) != p.elements - 1)
    tq.add("joint_mask", "must be empty or have elements - 1 = " + std::to_string(p.elements - 1) +
                             " entries, got " + std::to_string(p.torque.joint_mask.size()));
  if (std::isnan(p.torque.switch_off_time)) tq.add("switch_off_time", "must be a number");
  FieldViolations iv = out.scoped("initial_velocity");
  iv.require_finite("x", p.v0_x);
  iv.require_finite("y", p.v0_y);
  iv.require_finite("y_slope", p.v0_y_slope);
  FieldViolations tm = out.scoped("time");
  const bool dt_ok = tm.require_positive("time_step", p.time_step);
  const bool end_ok = tm.require_positive("end_time", p.end_time);
  if (dt_ok && p.time_step > 0.1) tm.add("time_step", "must be <= 0.1 s, got " + FieldViolations::format(p.time_step));
  if (dt_ok && end_ok && p.end_time / p.time_step > 1e7)
    tm.add("end_time", "end_time / time_step must be <= 1e7 steps, got " +
                           FieldViolations::format(p.end_time / p.time_step));
  if (tm.require_positive("newton_tolerance", p.newton_tolerance) && p.newton_tolerance > 1e-3)
    tm.add("newton_tolerance", "must be <= 1e-3, got " + FieldViolations::format(p.newton_tolerance));
  if (p.newton_max_iterations < 1 || p.newton_max_iterations > 200)
    tm.add("newton_max_iterations", "must be in [1, 200], got " + std::to_string(p.newton_max_iterations));
  if (p.output_every < 1) out.add("output.every_steps", "must be >= 1, got " + std::to_string(p.output_every));
  out.require_in_open_range("output.instability_threshold", p.instability_threshold, 0.0, 1.0);
}

std::vector<double> joint_stiffness(const SwimParams& p) {
  const int n = p.elements;
  const double dl = p.length / n;
  std::vector<double> ei(n - 1);
  using K = StiffnessProfile::Kind;
  for (int j = 0; j < n - 1; ++j) {
    const double sj = (j + 1) * dl;  // joint j (zero based) sits at s = (j + 1) dl
    switch (p.stiffness.kind) {
      case K::kUniform: ei[j] = p.stiffness.ei; break;
      case K::kTwoPiece: ei[j] = sj < p.stiffness.split * p.length ? p.stiffness.ei_head : p.stiffness.ei_tail; break;
      case K::kLinear: ei[j] = p.stiffness.ei_head + (p.stiffness.ei_tail - p.stiffness.ei_head) * sj / p.length; break;
      case K::kPerJoint: ei[j] = p.stiffness.per_joint[j]; break;
    }
  }
  return ei;
}

bool joint_loaded(const SwimParams& p, int j) {
  return p.torque.joint_mask.empty() || p.torque.joint_mask[static_cast<std::size_t>(j)];
}

}  // namespace fsdyn::swim
