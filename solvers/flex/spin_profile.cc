#include "solvers/flex/spin_profile.h"

#include <cmath>
#include <numbers>

namespace fsdyn::flex {

SpinProfile::Value SpinProfile::at(double t) const {
  constexpr double pi = std::numbers::pi;
  const double w = rate, ts = ramp_time;
  Value v;
  switch (kind) {
    case Kind::kConstant:
      v = {w * t, w, 0};
      break;
    case Kind::kCosineRamp:
      if (t <= ts)
        v = {0.5 * w * (t - ts / pi * std::sin(pi * t / ts)), 0.5 * w * (1 - std::cos(pi * t / ts)),
             0.5 * pi * w / ts * std::sin(pi * t / ts)};
      else
        v = {0.5 * w * ts + w * (t - ts), w, 0};
      break;
    case Kind::kSimoVuQuoc: {
      const double c = ts / (2 * pi);
      if (t <= ts)
        v = {w / ts * (0.5 * t * t + c * c * (std::cos(t / c) - 1)), w / ts * (t - c * std::sin(t / c)),
             w / ts * (1 - std::cos(t / c))};
      else
        v = {w * ts / 2 + w * (t - ts), w, 0};
      break;
    }
  }
  return v;
}

}  // namespace fsdyn::flex
