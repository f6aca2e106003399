// Proto -> solver conversion and validation of the curved-tank messages of slosh_tank.proto (tanks, spin-up
// motion, wall sensors), for jobs/slosh_job.cc. Paths in violations are relative to the message passed
// (the caller scopes them, e.g. out.scoped("sphere")). Conversions require a spec that validated clean.
// Thread safety: pure functions.
#pragma once

#include <string>
#include <vector>

#include "fsdyn/v1/slosh_tank.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/tank/spin_up.h"

namespace fsdyn::jobs::slosh_tank {

void validate_sphere(const fsdyn::v1::SphereTank& tank, FieldViolations& out);
void validate_cylinder(const fsdyn::v1::CylinderTank& tank, FieldViolations& out);
// tank_radius: the tank's radius for the arm rule (0 skips it).
void validate_spin_up(const fsdyn::v1::SpinUpMotion& motion, double tank_radius, FieldViolations& out);
// The same with the gravity (m/s^2) that the run will use; the job validates with it (jobs/slosh_job.cc), so
// that the validated and the run spin-up are one (the 3-argument form takes standard gravity).
void validate_spin_up(const fsdyn::v1::SpinUpMotion& motion, double tank_radius, double gravity, FieldViolations& out);
// Every sensor: name pattern and uniqueness, azimuth range. Paths "[i].name", "[i].azimuth_deg".
void validate_wall_sensors(const google::protobuf::RepeatedPtrField<fsdyn::v1::WallSensor>& sensors,
                           FieldViolations& out);

fsdyn::slosh::TankShape to_shape(const fsdyn::v1::SphereTank& tank);
fsdyn::slosh::TankShape to_shape(const fsdyn::v1::CylinderTank& tank);
// gravity: |g| in m/s^2 (from the SloshSpec).
fsdyn::slosh::SpinUpSpec to_spin_up(const fsdyn::v1::SpinUpMotion& motion, double gravity);

struct WallSensorDef {
  std::string name;
  double azimuth_rad = 0;
};
std::vector<WallSensorDef> to_wall_sensors(const google::protobuf::RepeatedPtrField<fsdyn::v1::WallSensor>& sensors);

}  // namespace fsdyn::jobs::slosh_tank
