#include "jobs/rig/spec_convert.h"

#include <cmath>
#include <cstdlib>

#include "solvers/common/unset.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/pendulum_analogy.h"

namespace fsdyn::jobs::rig_spec {

namespace {

bool is_us(const fsdyn::v1::RigSpec& s) { return s.units() == fsdyn::v1::RigSpec::US; }

bool all_positive(std::initializer_list<double> v) {
  for (double x : v)
    if (!(std::isfinite(x) && x > 0)) return false;
  return true;
}

}  // namespace

double standard_gravity_si(const fsdyn::v1::RigSpec& spec) {
  return is_us(spec) ? kStandardGravityUs * kFoot : kStandardGravitySi;
}

void to_params(const fsdyn::v1::RigSpec& s, FieldViolations& v, fsdyn::rig::RigParams* out) {
  using fsdyn::rig::RigParams;
  if (!fsdyn::v1::RigSpec::Units_IsValid(s.units())) v.add("units", "unknown unit system " + std::to_string(s.units()));
  const bool us = is_us(s);
  const double m = us ? kSlug : 1, len = us ? kFoot : 1, inertia = us ? kSlugFt2 : 1, damp = us ? kFtLbfS : 1;
  RigParams p;
  p.upper_mass = s.upper().mass() * m;
  p.i_xx = s.upper().inertia().xx() * inertia;
  p.i_yy = s.upper().inertia().yy() * inertia;
  p.i_zz = s.upper().inertia().zz() * inertia;
  p.cg_height = s.upper().cg_height() * len;
  p.shaft_inertia = s.shaft_inertia() * inertia;
  p.hinge_radius = s.tanks().hinge_radius() * len;
  p.hinge_height = s.tanks().hinge_height() * len;
  const auto& d = s.damping();
  const double dc[7] = {d.psi(), d.lambda1(), d.lambda2(), d.theta1(), d.phi1(), d.theta2(), d.phi2()};
  for (int i = 0; i < 7; ++i) p.damping.c[i] = dc[i] * damp;
  p.spin.rate = s.spin().rate();
  p.spin.ramp_to = s.spin().ramp_to();
  p.spin.ramp_time = s.spin().ramp_time();
  p.spin.modulation_amplitude = s.spin().modulation_amplitude();
  p.spin.modulation_frequency = s.spin().modulation_frequency();
  p.spin.free_spin = s.spin().free_spin();
  p.gravity = s.has_gravity() ? s.gravity() * len : standard_gravity_si(s);
  p.seed_printed_potential = s.seed_printed_potential();
  const auto& ic = s.initial();
  p.lambda1 = ic.lambda1();
  p.lambda2 = ic.lambda2();
  p.d_theta1 = ic.theta1();
  p.d_phi1 = ic.phi1();
  p.d_theta2 = ic.theta2();
  p.d_phi2 = ic.phi2();
  p.absolute_pendulum_angles = ic.absolute_pendulum_angles();
  p.rates = {0, ic.lambda1_rate(), ic.lambda2_rate(), ic.theta1_rate(), ic.phi1_rate(), ic.theta2_rate(), ic.phi2_rate()};
  // Unset: the defaults of RigParams (solvers/rig/rig_params.h).
  p.rtol = unset_or(s.integrator().rtol(), p.rtol);
  p.atol = unset_or(s.integrator().atol(), p.atol);
  p.max_step = s.integrator().max_step();
  p.sample_rate = unset_or(s.sample_rate(), p.sample_rate);
  p.end_time = unset_or(s.end_time(), p.end_time);
  p.collar_limit = unset_or(s.collar().limit(), p.collar_limit);
  if (!fsdyn::v1::RigCollar::Action_IsValid(s.collar().action()))
    v.add("collar.action", "unknown collar action " + std::to_string(s.collar().action()));
  p.collar_action = s.collar().action() == fsdyn::v1::RigCollar::STOP ? fsdyn::rig::CollarAction::kStop
                                                                          : fsdyn::rig::CollarAction::kRecord;

  const double g_balance = standard_gravity_si(s);
  switch (s.pendulum_model_case()) {
    case fsdyn::v1::RigSpec::kPendulum:
      p.pendulum_mass = s.pendulum().mass() * m;
      p.pendulum_length = s.pendulum().length() * len;
      p.tank_radius = s.pendulum().tank_radius() * len;
      if (!s.upper().has_cg_height() &&
          all_positive({p.upper_mass, p.pendulum_mass, p.pendulum_length, p.hinge_radius}) &&
          std::isfinite(p.hinge_height) && std::isfinite(p.spin.rate))
        p.cg_height = fsdyn::rig::balanced_cg_height(p, p.spin.rate, g_balance);
      break;
    case fsdyn::v1::RigSpec::kSphericalTank: {
      fsdyn::rig::SphericalTank tank{s.spherical_tank().radius() * len, s.spherical_tank().fill_fraction(),
                                     s.spherical_tank().liquid_density() * (us ? kSlug / (kFoot * kFoot * kFoot) : 1)};
      FieldViolations tv = v.scoped("spherical_tank");
      fsdyn::rig::validate(tank, tv);
      const bool tank_ok = tv.empty();
      if (tank_ok && all_positive({p.upper_mass, p.hinge_radius}) && std::isfinite(p.hinge_height)) {
        const fsdyn::rig::PendulumAnalogy a = fsdyn::rig::pendulum_analogy(tank);
        if (!s.upper().has_cg_height()) {
          // Balance the wet upper assembly (dry + 2 m_ns at the hinges) against the pendulums, then back out
          // the dry CG height that gives it.
          fsdyn::rig::RigParams wet = p;
          wet.upper_mass = p.upper_mass + 2 * a.non_slosh_mass;
          wet.pendulum_mass = a.pendulum_mass;
          wet.pendulum_length = a.pendulum_length;
          const double p_wet = fsdyn::rig::balanced_cg_height(wet, p.spin.rate, g_balance);
          p.cg_height = (wet.upper_mass * p_wet - 2 * a.non_slosh_mass * p.hinge_height) / p.upper_mass;
        }
        fsdyn::rig::apply_pendulum_analogy(tank, &p);
      }
      if (!tank_ok) {  // keep the solver's checks on the pendulum quiet: the tank fields were named already
        p.pendulum_mass = 1;
        p.pendulum_length = 0.5 * p.hinge_radius > 0 ? 0.5 * p.hinge_radius : 1;
      }
      break;
    }
    default:
      v.add("pendulum_model", "one of pendulum or spherical_tank is required");
      p.pendulum_mass = 1;  // placeholders so that only the missing model is reported
      p.pendulum_length = 1;
      break;
  }
  if (!us) {
    fsdyn::rig::validate(p, v);
  } else {
    // The solver checks SI values; a US-units file is told the value it wrote (issue 14 part 5).
    FieldViolations si;
    fsdyn::rig::validate(p, si);
    for (const auto& e : si.list()) v.add(e.field, quote_as_written(e.field, e.description, s.units()));
  }
  *out = p;
}

std::string quote_as_written(const std::string& field, const std::string& description, fsdyn::v1::RigSpec::Units units) {
  const double f = field == "pendulum.tank_radius" ? sweep_parameter_factor("pendulum.length", units)
                                                  : sweep_parameter_factor(field, units);
  const auto got = description.rfind(", got ");
  if (f == 1 || got == std::string::npos) return description;
  char* end = nullptr;
  const std::string value = description.substr(got + 6);
  const double si = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0') return description;
  return description.substr(0, got) + " (in SI units), got " + FieldViolations::format(si / f) + " as written (" +
         FieldViolations::format(si) + " in SI)";
}

double sweep_parameter_factor(const std::string& name, fsdyn::v1::RigSpec::Units units) {
  if (units != fsdyn::v1::RigSpec::US) return 1;
  if (name == "upper.mass" || name == "pendulum.mass") return kSlug;
  if (name.rfind("upper.inertia.", 0) == 0) return kSlugFt2;
  if (name == "upper.cg_height" || name == "tanks.hinge_radius" || name == "tanks.hinge_height" ||
      name == "pendulum.length" || name == "gravity")
    return kFoot;
  if (name.rfind("damping.", 0) == 0) return kFtLbfS;
  return 1;
}

void to_sweep_params(const fsdyn::v1::SweepSpec& s, FieldViolations& v, fsdyn::rig::SweepParams* out) {
  fsdyn::rig::SweepParams sp;
  FieldViolations bv = v.scoped("base");
  to_params(s.base(), bv, &sp.base);
  for (const auto& a : s.axes()) {
    const double f = sweep_parameter_factor(a.parameter(), s.base().units());
    sp.axes.push_back({a.parameter(), a.from() * f, a.to() * f, a.count()});
  }
  sp.nonlinear = s.nonlinear();
  sp.rebalance_cg_height = !s.base().upper().has_cg_height() && s.base().has_pendulum();
  sp.g_balance = standard_gravity_si(s.base());
  for (const auto& a : sp.axes)
    if (a.parameter == "upper.cg_height" && sp.rebalance_cg_height)
      v.add("axes", "sweeping upper.cg_height needs base.upper.cg_height set (otherwise it is re-derived per point)");
  fsdyn::rig::validate(sp, v);
  *out = sp;
}

}  // namespace fsdyn::jobs::rig_spec
