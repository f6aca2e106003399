// Conversion of the rig's proto specs (proto/fsdyn/v1/rig.proto) into the solver's plain parameters, in SI,
// with every violation named by its field path relative to the given prefix view. Used by jobs/rig_job.cc.
#pragma once

#include "fsdyn/v1/rig.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/common/physical_constants.h"
#include "solvers/rig/rig_params.h"
#include "solvers/rig/sweep.h"

namespace fsdyn::jobs::rig_spec {

// US customary -> SI factors (docs/reference/rigid-pendulum.md section 0).
inline constexpr double kSlug = 14.593903;     // kg
inline constexpr double kFoot = 0.3048;        // m
inline constexpr double kSlugFt2 = kSlug * kFoot * kFoot;  // kg m^2 (= N m s^2)
// N m s per ft lbf s (damping torque per rad/s): 1 ft lbf = 1 slug ft^2/s^2 exactly, so the same factor as
// slug ft^2 (the spec's 1.3558179 is this value to 8 digits).
inline constexpr double kFtLbfS = kSlugFt2;
inline constexpr double kStandardGravitySi = kStandardGravity;     // m/s^2 (solvers/common/physical_constants.h)
inline constexpr double kStandardGravityUs = fsdyn::kStandardGravityUs;  // ft/s^2, the seed's value

// Fills *out (SI) from spec and appends every violation to `v` (paths relative to the RigSpec).
void to_params(const fsdyn::v1::RigSpec& spec, FieldViolations& v, fsdyn::rig::RigParams* out);

// Standard gravity of the spec's unit system, in m/s^2 (the 1-g balance of an unset cg_height).
double standard_gravity_si(const fsdyn::v1::RigSpec& spec);

// SI factor of a sweep parameter given in the spec's unit system (1 for angles, rates and unknown names).
double sweep_parameter_factor(const std::string& name, fsdyn::v1::RigSpec::Units units);

// A solver's rule on an SI value ("must be > 0, got -0.3048") quoting the value as the spec wrote it in
// `units` ("... got -1 as written (-0.3048 in SI)"); unchanged for SI specs and unitless fields.
std::string quote_as_written(const std::string& field, const std::string& description, fsdyn::v1::RigSpec::Units units);

// Fills *out from a SweepSpec (base converted to SI, axis values converted with the base's units);
// paths relative to the SweepSpec ("base.upper.mass", "axes[0].count").
void to_sweep_params(const fsdyn::v1::SweepSpec& spec, FieldViolations& v, fsdyn::rig::SweepParams* out);

}  // namespace fsdyn::jobs::rig_spec
