#include "server/run_convert.h"

#include <chrono>
#include <cmath>

#include "google/rpc/error_details.pb.h"

namespace fsdyn::server {

storage::Micros now_micros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

google::protobuf::Timestamp to_timestamp(storage::Micros us) {
  google::protobuf::Timestamp ts;
  ts.set_seconds(us / 1000000);
  ts.set_nanos(static_cast<int32_t>((us % 1000000) * 1000));
  return ts;
}

fsdyn::v1::Run to_api_run(const storage::RunRecord& r, const std::vector<storage::ChannelRecord>& channels) {
  fsdyn::v1::Run run;
  run.set_id(r.id);
  run.set_name("runs/" + r.id);
  run.mutable_spec()->ParseFromString(r.spec);
  run.set_kind(r.kind);
  run.set_state(static_cast<fsdyn::v1::Run::State>(r.state));
  run.set_owner(r.owner);
  for (const auto& [k, v] : r.labels) (*run.mutable_labels())[k] = v;
  run.set_priority(r.priority);
  if (r.create_time) *run.mutable_create_time() = to_timestamp(r.create_time);
  if (r.start_time) *run.mutable_start_time() = to_timestamp(r.start_time);
  if (r.end_time) *run.mutable_end_time() = to_timestamp(r.end_time);
  run.set_request_id(r.request_id);
  run.set_attempt(r.attempt);
  run.set_last_seq(r.last_seq);
  if (r.max_wall_time_ms > 0) {
    run.mutable_max_wall_time()->set_seconds(r.max_wall_time_ms / 1000);
    run.mutable_max_wall_time()->set_nanos(static_cast<int32_t>((r.max_wall_time_ms % 1000) * 1000000));
  }
  if (r.state != storage::RunState::kQueued) {
    auto* p = run.mutable_progress();
    p->set_sim_time(r.progress.sim_time);
    p->set_fraction(r.progress.fraction);
    p->set_step(r.progress.step);
    if (r.progress.eta_seconds >= 0 && !storage::is_terminal(r.state)) {
      p->mutable_eta()->set_seconds(static_cast<int64_t>(r.progress.eta_seconds));
      p->mutable_eta()->set_nanos(static_cast<int32_t>(std::fmod(r.progress.eta_seconds, 1.0) * 1e9));
    }
    if (r.progress.update_time) *p->mutable_update_time() = to_timestamp(r.progress.update_time);
  }
  if (r.error.code != 0) {
    auto* e = run.mutable_error();
    e->set_code(r.error.code);
    e->set_message(r.error.message);
    google::rpc::ErrorInfo info;
    info.set_reason(r.error.reason);
    info.set_domain("fsdyn.v1");
    for (const auto& [k, v] : r.error.metadata) (*info.mutable_metadata())[k] = v;
    e->add_details()->PackFrom(info);
  }
  for (const auto& c : channels) {
    auto* ch = run.add_channels();
    ch->set_name(c.name);
    ch->set_unit(c.unit);
    ch->set_description(c.description);
    ch->set_samples(c.samples);
  }
  if (!r.summary.empty()) {
    fsdyn::v1::Run holder;
    if (holder.ParseFromString(r.summary)) *run.mutable_summary() = holder.summary();
  }
  return run;
}

}  // namespace fsdyn::server
