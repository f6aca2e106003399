#include "server/run_context.h"


#include "server/log.h"
#include "server/run_convert.h"

namespace fsdyn::server {

RunContext::RunContext(storage::Store& store, std::string run_id, std::shared_ptr<StopSignal> stop,
                       std::chrono::steady_clock::time_point deadline, std::string artifact_dir)
    : store_(store),
      run_id_(std::move(run_id)),
      stop_(std::move(stop)),
      deadline_(deadline),
      started_(std::chrono::steady_clock::now()),
      artifact_dir_(std::move(artifact_dir)) {}

RunContext::~RunContext() = default;

void RunContext::fail(Status status) {
  if (failure_.ok()) failure_ = std::move(status);
  stop_->raise(StopReason::kStorage);
}

Status RunContext::status() const {
  if (!failure_.ok()) return failure_;
  return writer_ ? writer_->status() : Status::Ok();
}

void RunContext::declare_channels(std::vector<ChannelInfo> channels) {
  if (writer_) return fail(Status::Internal("declare_channels called twice"));
  std::vector<storage::ChannelRecord> records;
  records.reserve(channels.size());
  for (auto& c : channels) records.push_back({c.name, c.unit, c.description, 0});
  channel_count_ = records.size();
  storage::Status st;
  writer_ = store_.begin_results(run_id_, records, &st);
  if (!writer_) fail(Status(st.code, "store refused to start results of run " + run_id_ + ": " + st.message));
}

void RunContext::record(double t, std::span<const double> values) {
  if (!failure_.ok()) return;  // the run is stopping; nothing more is stored
  if (!writer_) return fail(Status::Internal("record before declare_channels"));
  if (values.size() != channel_count_) return fail(Status::Internal("record: value count does not match the channels"));
  writer_->append_row(t, values.data(), static_cast<int>(values.size()));
}

void RunContext::set_summary(SummaryValue value) {
  for (auto& e : summary_)
    if (e.key() == value.key) {
      e.set_number(value.text.empty() ? value.number : 0);
      e.set_text(value.text);
      e.set_unit(value.unit);
      return;
    }
  auto* e = summary_.Add();
  e->set_key(value.key);
  e->set_number(value.text.empty() ? value.number : 0);
  e->set_text(value.text);
  e->set_unit(value.unit);
}

void RunContext::add_summary(const std::string& key, double number, const std::string& unit) {
  set_summary({key, number, "", unit});
}

bool RunContext::stop_requested() const {
  if (stop_->reason() != StopReason::kNone) return true;
  if (!failure_.ok() || (writer_ && !writer_->status().ok())) {
    stop_->raise(StopReason::kStorage);
    return true;
  }
  if (std::chrono::steady_clock::now() > deadline_) {
    stop_->raise(StopReason::kWallTime);
    return true;
  }
  return false;
}

void RunContext::report_progress(double sim_time, double fraction, int64_t step) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < std::chrono::milliseconds(250)) return;
  last_progress_ = now;
  storage::Progress p;
  p.sim_time = sim_time;
  p.fraction = fraction < 0 ? 0 : (fraction > 1 ? 1 : fraction);
  p.step = step;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  p.eta_seconds = p.fraction > 1e-6 ? elapsed * (1 - p.fraction) / p.fraction : -1;
  p.update_time = now_micros();
  store_.update_progress(run_id_, p);
}

void RunContext::log(std::string_view message) {
  log_event(LogLevel::kInfo, "solver_log", {{"run", run_id_}, {"message", std::string(message)}});
}

void RunContext::flush() {
  if (writer_) writer_->flush(/*wait=*/true);
}

}  // namespace fsdyn::server
