#include "jobs/flex/flex_convert.h"

#include "jobs/proto_vector.h"
#include "solvers/common/unset.h"
#include "solvers/flex/seed_rig.h"

namespace fsdyn::jobs::flex {

namespace fl = fsdyn::flex;

namespace {
fl::Vec3 vec(const fsdyn::v1::FlexVector& v) { return to_vec3<fl::Vec3>(v); }

// FlexLiquid.slosh -> the coupled liquid's plain data (docs/flex.md, coupled mode); unset fields take the
// defaults of fl::SloshLiquidSpec.
fl::SloshLiquidSpec to_slosh_liquid(const fsdyn::v1::FlexSloshLiquid& s, const std::string& path, FieldViolations& out) {
  fl::SloshLiquidSpec d;
  d.cells_per_radius = unset_or(s.cells_per_radius(), d.cells_per_radius);
  d.fill_fraction = unset_or(s.fill_fraction(), d.fill_fraction);
  d.density = unset_or(s.density(), d.density);
  d.viscosity = unset_or(s.viscosity(), d.viscosity);
  d.tank_radius = unset_or(s.tank_radius(), d.tank_radius);
  d.cfl = unset_or(s.cfl(), d.cfl);
  switch (s.coupling()) {
    case fsdyn::v1::FlexSloshLiquid::COUPLING_UNSPECIFIED:
    case fsdyn::v1::FlexSloshLiquid::MASS_PROPERTIES: d.coupling = fl::SloshLiquidSpec::Coupling::kMassProperties; break;
    case fsdyn::v1::FlexSloshLiquid::TRACTION: d.coupling = fl::SloshLiquidSpec::Coupling::kTraction; break;
    default:
      out.add(path + ".coupling", "unknown coupling mode " + std::to_string(s.coupling()) + " (MASS_PROPERTIES or TRACTION)");
  }
  return d;
}
}  // namespace

fl::FlexParams to_params(const fsdyn::v1::FlexSpec& s, FieldViolations& out) {
  fl::FlexParams p;
  p.analysis = s.analysis() == fsdyn::v1::FlexSpec::MODAL ? fl::FlexParams::Analysis::kModal
                                                          : fl::FlexParams::Analysis::kTime;
  fl::FlexModel& m = p.model;
  for (int i = 0; i < s.beams_size(); ++i) {
    const auto& b = s.beams(i);
    fl::BeamMember bm;
    bm.name = b.name();
    bm.root = vec(b.root());
    bm.axis = b.has_axis() ? vec(b.axis()) : fl::Vec3::UnitX();
    bm.y_axis = b.has_y_axis() ? vec(b.y_axis()) : fl::Vec3::UnitY();
    bm.length = b.length();
    bm.elements = unset_or(b.elements(), bm.elements);
    const auto& sec = b.section();
    const fl::BeamSection steel;  // the defaults: the seed's steel
    const double e = unset_or(sec.youngs_modulus(), steel.youngs_modulus);
    const double rho = unset_or(sec.density(), steel.density);
    if (sec.diameter() != 0) {
      if (sec.diameter() < 0) out.add("beams[" + std::to_string(i) + "].section.diameter", "must be > 0");
      bm.section = fl::BeamSection::circular(std::abs(sec.diameter()), e, rho);
    } else {
      bm.section = {e, rho, sec.area(), sec.iyy(), sec.izz()};
    }
    m.beams.push_back(bm);
  }
  for (int i = 0; i < s.bodies_size(); ++i) {
    const auto& b = s.bodies(i);
    fl::RigidBody rb;
    rb.name = b.name();
    rb.mass = b.mass();
    rb.centre = vec(b.centre());
    rb.inertia << b.ixx(), b.ixy(), b.ixz(), b.ixy(), b.iyy(), b.iyz(), b.ixz(), b.iyz(), b.izz();
    if (rb.inertia.isZero(0) && b.has_box()) rb.inertia = fl::box_inertia(rb.mass, b.box().x(), b.box().y(), b.box().z());
    m.bodies.push_back(rb);
  }
  for (int i = 0; i < s.joints_size(); ++i) {
    const auto& j = s.joints(i);
    fl::Joint jt;
    switch (j.type()) {
      case fsdyn::v1::FlexJoint::TYPE_UNSPECIFIED:
      case fsdyn::v1::FlexJoint::CLAMP: jt.type = fl::JointType::kClamp; break;
      case fsdyn::v1::FlexJoint::TWO_BEAM_MOUNT: jt.type = fl::JointType::kTwoBeamMount; break;
      default: out.add("joints[" + std::to_string(i) + "].type", "unknown joint type " + std::to_string(j.type()));
    }
    jt.child = j.child();
    for (const auto& pn : j.parents()) jt.parents.push_back(pn);
    m.joints.push_back(jt);
  }
  for (int i = 0; i < s.tanks_size(); ++i) {
    const auto& t = s.tanks(i);
    fl::TankSpec ts;
    ts.body = t.body();
    const auto& l = t.liquid();
    switch (l.model()) {
      case fsdyn::v1::FlexLiquid::MODEL_UNSPECIFIED:
      case fsdyn::v1::FlexLiquid::NONE: ts.liquid = fl::LiquidKind::kNone; break;
      case fsdyn::v1::FlexLiquid::FROZEN: ts.liquid = fl::LiquidKind::kFrozen; break;
      case fsdyn::v1::FlexLiquid::PENDULUM: ts.liquid = fl::LiquidKind::kPendulum; break;
      case fsdyn::v1::FlexLiquid::SLOSH:
        ts.liquid = fl::LiquidKind::kSlosh;
        ts.slosh = to_slosh_liquid(l.slosh(), "tanks[" + std::to_string(i) + "].liquid.slosh", out);
        break;
      default: out.add("tanks[" + std::to_string(i) + "].liquid.model", "unknown liquid model");
    }
    ts.liquid_mass = l.mass();
    ts.liquid_centre = vec(l.centre());
    ts.liquid_inertia = l.inertia() * fl::Mat3::Identity();
    ts.pendulum.mass = unset_or(l.pendulum_mass(), ts.pendulum.mass);
    ts.pendulum.length = unset_or(l.pendulum_length(), ts.pendulum.length);
    ts.pendulum.pivot = vec(l.pendulum_pivot());
    ts.pendulum.damping_ratio = l.pendulum_damping_ratio();
    p.tanks.push_back(ts);
  }
  m.lower_shaft_inertia = s.lower_shaft_inertia();
  m.gravity = s.no_gravity() ? 0.0 : unset_or(s.gravity(), m.gravity);
  m.geometric_stiffening = s.geometric_stiffening();
  m.attachment = s.attachment() == fsdyn::v1::FlexSpec::CONSISTENT ? fl::AttachmentMode::kConsistent
                                                                  : fl::AttachmentMode::kSeed;
  m.stiffness_damping = s.stiffness_damping();
  switch (s.spin().kind()) {
    case fsdyn::v1::FlexSpinProfile::CONSTANT: p.spin.kind = fl::SpinProfile::Kind::kConstant; break;
    case fsdyn::v1::FlexSpinProfile::SIMO_VU_QUOC: p.spin.kind = fl::SpinProfile::Kind::kSimoVuQuoc; break;
    case fsdyn::v1::FlexSpinProfile::KIND_UNSPECIFIED:
    case fsdyn::v1::FlexSpinProfile::COSINE_RAMP: p.spin.kind = fl::SpinProfile::Kind::kCosineRamp; break;
    default: out.add("spin.kind", "unknown spin profile kind");
  }
  p.spin.rate = s.spin().rate();
  p.spin.ramp_time = s.spin().ramp_time();
  p.collar = s.collar();
  p.free_spin = s.free_spin();
  p.initial_lambda1 = s.initial_lambda1();
  p.initial_lambda2 = s.initial_lambda2();
  p.initial_lambda1_rate = s.initial_lambda1_rate();
  p.initial_lambda2_rate = s.initial_lambda2_rate();
  for (const auto& im : s.impulses())
    p.impulses.push_back({im.body(), vec(im.impulse()), vec(im.offset()), im.time(), im.duration()});
  const auto& ig = s.integrator();
  switch (ig.scheme()) {
    case fsdyn::v1::FlexIntegrator::SCHEME_UNSPECIFIED: break;  // the struct's default (MONOLITHIC)
    case fsdyn::v1::FlexIntegrator::STAGGERED_DIRECT: p.integrator.scheme = fl::Scheme::kStaggeredDirect; break;
    case fsdyn::v1::FlexIntegrator::STAGGERED_ITERATIVE: p.integrator.scheme = fl::Scheme::kStaggeredIterative; break;
    case fsdyn::v1::FlexIntegrator::MONOLITHIC: p.integrator.scheme = fl::Scheme::kMonolithic; break;
    default: out.add("integrator.scheme", "unknown scheme");
  }
  p.integrator.newmark.beta = unset_or(ig.beta(), p.integrator.newmark.beta);
  p.integrator.newmark.gamma = unset_or(ig.gamma(), p.integrator.newmark.gamma);
  p.integrator.dt = unset_or(ig.dt(), p.integrator.dt);
  p.integrator.max_iterations = unset_or(ig.max_iterations(), p.integrator.max_iterations);
  p.integrator.tolerance = unset_or(ig.tolerance(), p.integrator.tolerance);
  p.end_time = s.end_time();
  p.output_interval = s.output_interval();
  p.modal.spin_rate = s.modal().spin_rate();
  p.modal.modes = unset_or(s.modal().modes(), p.modal.modes);
  return p;
}

}  // namespace fsdyn::jobs::flex
