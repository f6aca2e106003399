// "Unset means default": proto3 cannot tell an unset number from 0, so a spec field left at 0 takes the
// default that the solver's parameter struct declares (docs/design.md "Defaults and constants"). The one
// spelling of that rule; converters write `p.cfl = unset_or(spec.cfl(), p.cfl)`, so the default stays with
// the struct member that owns it. Negative values are passed through, for validation to name.
#pragma once

namespace fsdyn {

template <typename T>
constexpr T unset_or(T value, T default_value) {
  return value == T{} ? default_value : value;
}

}  // namespace fsdyn
