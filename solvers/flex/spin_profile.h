// A SpinProfile is the driven lower-shaft angle lambda3(t) with its rate and acceleration
// (docs/reference/flexible-rig.md 4.1, 6.2 R4). lambda3(0) = 0.
//   kConstant      lambda3' = rate for all t
//   kCosineRamp    lambda3' = rate/2 (1 - cos(pi t/ramp_time)) for t <= ramp_time, then rate   (spec 4.1, 7 #15)
//   kSimoVuQuoc    lambda3' = rate/T (t - T/(2 pi) sin(2 pi t/T)) for t <= T = ramp_time, then rate (spec R4)
// Invariants: none. Thread safety: value type, pure.
#pragma once

namespace fsdyn::flex {

struct SpinProfile {
  enum class Kind { kConstant, kCosineRamp, kSimoVuQuoc };
  Kind kind = Kind::kCosineRamp;
  double rate = 0;       // [rad/s] final spin rate
  double ramp_time = 1;  // [s]

  struct Value {
    double angle = 0, rate = 0, accel = 0;  // [rad], [rad/s], [rad/s^2]
  };
  Value at(double t) const;
};

}  // namespace fsdyn::flex
