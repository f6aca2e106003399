// Synthetic runs for the results tests: a Run message and its time history built from known samples, the
// same messages the server returns from GetRun and ReadTimeHistory.
#pragma once

#include <string>
#include <vector>

#include "results/run_data.h"

namespace fsdyn::results::testing {

struct SyntheticChannel {
  std::string name, unit;
  std::vector<double> v;
};

inline RunData synthetic_run(const std::string& id, const std::string& kind, const std::vector<double>& t,
                             const std::vector<SyntheticChannel>& channels, fsdyn::v1::RunSpec spec = {}) {
  fsdyn::v1::Run run;
  run.set_id(id);
  run.set_kind(kind);
  run.set_state(fsdyn::v1::Run::SUCCEEDED);
  *run.mutable_spec() = spec;
  fsdyn::v1::TimeHistory h;
  h.set_run_id(id);
  for (const auto& c : channels) {
    auto* meta = run.add_channels();
    meta->set_name(c.name);
    meta->set_unit(c.unit);
    meta->set_description("synthetic " + c.name);
    meta->set_samples(static_cast<int64_t>(c.v.size()));
    auto* s = h.add_series();
    s->set_channel(c.name);
    s->set_unit(c.unit);
    for (double x : t) s->add_t(x);
    for (double x : c.v) s->add_values(x);
  }
  return make_run_data(run, h);
}

}  // namespace fsdyn::results::testing
