#include "jobs/swim/swim_convert.h"

#include "solvers/swim/table1.h"

namespace fsdyn::jobs::swim {

using fsdyn::swim::StiffnessProfile;
using fsdyn::swim::SwimParams;

namespace {

void apply_beam(const fsdyn::v1::SwimBeam& b, SwimParams& p) {
  if (b.has_length()) p.length = b.length();
  if (b.has_elements()) p.elements = b.elements();
  if (b.has_mass_per_length()) p.mass_per_length = b.mass_per_length();
  if (b.has_rotary_inertia_per_length()) p.rotary_inertia_per_length = b.rotary_inertia_per_length();
  if (b.has_consistent_rotary_inertia()) p.consistent_rotary_inertia = b.consistent_rotary_inertia();
  const auto& s = b.stiffness();
  using K = StiffnessProfile::Kind;
  switch (s.profile_case()) {
    case fsdyn::v1::SwimStiffness::kUniform:
      p.stiffness = {};
      p.stiffness.kind = K::kUniform;
      p.stiffness.ei = s.uniform();
      break;
    case fsdyn::v1::SwimStiffness::kTwoPiece:
      p.stiffness = {};
      p.stiffness.kind = K::kTwoPiece;
      p.stiffness.ei_head = s.two_piece().head();
      p.stiffness.ei_tail = s.two_piece().tail();
      p.stiffness.split = s.two_piece().has_split() ? s.two_piece().split() : 0.5;
      break;
    case fsdyn::v1::SwimStiffness::kLinear:
      p.stiffness = {};
      p.stiffness.kind = K::kLinear;
      p.stiffness.ei_head = s.linear().head();
      p.stiffness.ei_tail = s.linear().tail();
      break;
    case fsdyn::v1::SwimStiffness::kPerJoint:
      p.stiffness = {};
      p.stiffness.kind = K::kPerJoint;
      p.stiffness.per_joint.assign(s.per_joint().values().begin(), s.per_joint().values().end());
      break;
    case fsdyn::v1::SwimStiffness::PROFILE_NOT_SET:
      break;
  }
}

void apply_fluid(const fsdyn::v1::SwimFluid& f, SwimParams& p) {
  if (f.has_density()) p.fluid_density = f.density();
  if (f.has_half_thickness()) p.half_thickness = f.half_thickness();
  if (f.has_panels_per_element()) p.panels_per_element = f.panels_per_element();
  if (f.has_flux_balance()) p.flux_balance = f.flux_balance();
  if (f.has_outline()) {
    p.outline_s.assign(f.outline().s_over_l().begin(), f.outline().s_over_l().end());
    p.outline_half_width.assign(f.outline().half_width().begin(), f.outline().half_width().end());
  }
}

}  // namespace

SwimParams to_params(const fsdyn::v1::SwimSpec& spec, FieldViolations& out) {
  SwimParams p;
  if (!spec.table1_case().empty()) {
    if (auto c = fsdyn::swim::table1_case(spec.table1_case())) {
      p = *c;
    } else {
      out.add("table1_case", "must be one of i, ii, iii, iv, v, vi, vii, viii, ix, x, xi, xii; got \"" +
                                 spec.table1_case() + "\"");
    }
  }
  if (spec.has_beam()) apply_beam(spec.beam(), p);
  if (spec.has_fluid()) apply_fluid(spec.fluid(), p);
  if (spec.has_torque()) {
    const auto& t = spec.torque();
    if (t.has_amplitude()) p.torque.amplitude = t.amplitude();
    if (t.has_frequency()) p.torque.frequency = t.frequency();
    if (t.has_wave_number()) p.torque.wave_number = t.wave_number();
    if (t.joint_mask_size() > 0) p.torque.joint_mask.assign(t.joint_mask().begin(), t.joint_mask().end());
    if (t.has_switch_off_time()) p.torque.switch_off_time = t.switch_off_time();
  }
  if (spec.has_initial_velocity()) {
    const auto& v = spec.initial_velocity();
    if (v.has_x()) p.v0_x = v.x();
    if (v.has_y()) p.v0_y = v.y();
    if (v.has_y_slope()) p.v0_y_slope = v.y_slope();
  }
  if (spec.has_time()) {
    const auto& t = spec.time();
    if (t.has_time_step()) p.time_step = t.time_step();
    if (t.has_end_time()) p.end_time = t.end_time();
    if (t.has_newton_tolerance()) p.newton_tolerance = t.newton_tolerance();
    if (t.has_newton_max_iterations()) p.newton_max_iterations = t.newton_max_iterations();
    switch (t.variant()) {
      case fsdyn::v1::SWIM_VARIANT_UNSPECIFIED:
      case fsdyn::v1::SWIM_VARIANT_PAPER: p.variant = fsdyn::swim::LagrangianVariant::kPaper; break;
      case fsdyn::v1::SWIM_VARIANT_ANGLE: p.variant = fsdyn::swim::LagrangianVariant::kAngle; break;
      default: out.add("time.variant", "unknown variant " + std::to_string(t.variant()));
    }
  }
  if (spec.has_output()) {
    if (spec.output().has_every_steps()) p.output_every = spec.output().every_steps();
    if (spec.output().has_instability_threshold()) p.instability_threshold = spec.output().instability_threshold();
  }
  return p;
}

}  // namespace fsdyn::jobs::swim
