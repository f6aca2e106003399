#include "jobs/slosh/tank_convert.h"

#include <numbers>
#include <set>

#include "solvers/common/physical_constants.h"
#include "solvers/slosh/slosh_params.h"

namespace fsdyn::jobs::slosh_tank {
namespace {
using fsdyn::slosh::CylinderAxis;
using fsdyn::slosh::CylinderEnds;
using fsdyn::slosh::SpinUpSpec;
using fsdyn::slosh::TankShape;
constexpr double kMaxSize = fsdyn::slosh::SloshParams::kMaxContainerSize;  // m: a larger tank is a unit mistake

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}
}  // namespace

void validate_sphere(const fsdyn::v1::SphereTank& t, FieldViolations& out) {
  if (out.require_positive("radius", t.radius()) && t.radius() > kMaxSize)
    out.add("radius", "must be <= 100 m, got " + FieldViolations::format(t.radius()));
  out.require_in_open_range("fill_fraction", t.fill_fraction(), 0, 1);
}

void validate_cylinder(const fsdyn::v1::CylinderTank& t, FieldViolations& out) {
  if (out.require_positive("radius", t.radius()) && t.radius() > kMaxSize)
    out.add("radius", "must be <= 100 m, got " + FieldViolations::format(t.radius()));
  const bool hemi = t.ends() == fsdyn::v1::CylinderTank::HEMISPHERICAL;
  if (hemi ? out.require_non_negative("length", t.length()) : out.require_positive("length", t.length())) {
    if (t.length() > kMaxSize) out.add("length", "must be <= 100 m, got " + FieldViolations::format(t.length()));
  }
  if (!fsdyn::v1::CylinderTank::Orientation_IsValid(t.orientation()))
    out.add("orientation", "unknown orientation " + std::to_string(t.orientation()));
  if (!fsdyn::v1::CylinderTank::Ends_IsValid(t.ends())) out.add("ends", "unknown ends " + std::to_string(t.ends()));
  out.require_in_open_range("fill_fraction", t.fill_fraction(), 0, 1);
}

SpinUpSpec to_spin_up(const fsdyn::v1::SpinUpMotion& m, double gravity) {
  SpinUpSpec s;
  switch (m.kind()) {
    case fsdyn::v1::SpinUpMotion::IMPULSIVE: s.kind = SpinUpSpec::Kind::kImpulsive; break;
    case fsdyn::v1::SpinUpMotion::RAMP: s.kind = SpinUpSpec::Kind::kRamp; break;
    case fsdyn::v1::SpinUpMotion::TABLE: s.kind = SpinUpSpec::Kind::kTable; break;
    default: s.kind = SpinUpSpec::Kind::kCapped; break;
  }
  s.final_rpm = m.final_rpm();
  s.arm = m.arm();
  s.ramp_start = m.ramp_start();
  s.ramp_duration = m.ramp_duration();
  for (const auto& row : m.table()) {
    s.table_time.push_back(row.time());
    s.table_rpm.push_back(row.rpm());
  }
  s.smoothing_time = m.smoothing_time();
  const auto& n = m.nutation();
  s.roll_amplitude_deg = n.roll_amplitude_deg();
  s.roll_frequency_hz = n.roll_frequency_hz();
  s.roll_phase_deg = n.roll_phase_deg();
  s.pitch_amplitude_deg = n.pitch_amplitude_deg();
  s.pitch_frequency_hz = n.pitch_frequency_hz();
  s.pitch_phase_deg = n.pitch_phase_deg();
  s.gravity = gravity;
  return s;
}

void validate_spin_up(const fsdyn::v1::SpinUpMotion& m, double tank_radius, double gravity, FieldViolations& out) {
  if (!fsdyn::v1::SpinUpMotion::Kind_IsValid(m.kind())) out.add("kind", "unknown kind " + std::to_string(m.kind()));
  // The solver-side rules (paths equal the proto field names); gravity is checked by the SloshSpec.
  fsdyn::slosh::validate_spin_up(to_spin_up(m, gravity), tank_radius, out);
}

void validate_spin_up(const fsdyn::v1::SpinUpMotion& m, double tank_radius, FieldViolations& out) {
  validate_spin_up(m, tank_radius, kStandardGravity, out);
}

void validate_wall_sensors(const google::protobuf::RepeatedPtrField<fsdyn::v1::WallSensor>& sensors,
                           FieldViolations& out) {
  std::set<std::string> seen;
  for (int i = 0; i < sensors.size(); ++i) {
    // Built piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string temporaries.
    std::string at = "[";
    at += std::to_string(i);
    at += ']';
    const auto& s = sensors[i];
    if (!valid_name(s.name()))
      out.add(at + ".name", "must match [a-z0-9_]+, got \"" + s.name() + "\"");
    else if (!seen.insert(s.name()).second)
      out.add(at + ".name", "duplicate sensor name \"" + s.name() + "\"");
    if (out.require_finite(at + ".azimuth_deg", s.azimuth_deg()) && (s.azimuth_deg() < 0 || s.azimuth_deg() >= 360))
      out.add(at + ".azimuth_deg", "must be in [0, 360), got " + FieldViolations::format(s.azimuth_deg()));
  }
}

TankShape to_shape(const fsdyn::v1::SphereTank& t) { return TankShape::sphere(t.radius()); }

TankShape to_shape(const fsdyn::v1::CylinderTank& t) {
  return TankShape::cylinder(t.radius(), t.length(),
                             t.orientation() == fsdyn::v1::CylinderTank::HORIZONTAL ? CylinderAxis::kHorizontal
                                                                                     : CylinderAxis::kVertical,
                             t.ends() == fsdyn::v1::CylinderTank::HEMISPHERICAL ? CylinderEnds::kHemispherical
                                                                                : CylinderEnds::kFlat);
}

std::vector<WallSensorDef> to_wall_sensors(const google::protobuf::RepeatedPtrField<fsdyn::v1::WallSensor>& sensors) {
  std::vector<WallSensorDef> out;
  for (const auto& s : sensors) out.push_back({s.name(), s.azimuth_deg() * std::numbers::pi / 180});
  return out;
}

}  // namespace fsdyn::jobs::slosh_tank
