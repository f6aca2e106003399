#include "server/run_service.h"

#include <algorithm>
#include <random>
#include <thread>

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/json_util.h>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "server/caller.h"
#include "server/decimate.h"
#include "server/page_token.h"
#include "server/request_limits.h"
#include "server/run_artifacts.h"
#include "server/run_convert.h"
#include "server/run_filter.h"
#include "server/spec_checks.h"
#ifdef FSDYN_HAVE_RIG
#include "jobs/rig_job.h"
#endif

namespace fsdyn::server {

namespace {

constexpr int kDefaultPageSize = 50;
constexpr int kMaxPageSize = 1000;
constexpr int64_t kStreamBatchSamples = 1 << 20;  // samples read from the store per stream batch

std::string new_run_id() {
  // 16 characters of [a-z0-9], random: URL-safe, unguessable enough for ids, unique in practice
  // (62^16 space is not needed; 36^16 ~ 8e24).
  static thread_local std::mt19937_64 rng{std::random_device{}() ^
                                          (uint64_t)std::hash<std::thread::id>{}(std::this_thread::get_id())};
  static const char* alphabet = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string id(16, 'a');
  for (auto& c : id) c = alphabet[rng() % 36];
  return id;
}

bool valid_label_key(const std::string& k) {
  if (k.empty() || k.size() > 63) return false;
  return std::all_of(k.begin(), k.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.'; });
}

// Indexes of the requested channel names in a run's channels; each unknown name is a violation
// "channels[i]". Requested names must be non-empty (an empty list means "all" to both callers).
std::vector<FieldViolation> channel_indexes(const std::vector<storage::ChannelRecord>& channels,
                                            const google::protobuf::RepeatedPtrField<std::string>& names,
                                            std::vector<int>* indexes) {
  std::vector<FieldViolation> bad;
  for (int i = 0; i < names.size(); ++i) {
    auto it = std::find_if(channels.begin(), channels.end(), [&](const auto& c) { return c.name == names.Get(i); });
    if (it == channels.end()) bad.push_back({"channels[" + std::to_string(i) + "]", "run has no channel '" + names.Get(i) + "'"});
    else indexes->push_back(static_cast<int>(it - channels.begin()));
  }
  return bad;
}

// The API error of a failed Store::get_run: NOT_FOUND only when the run is absent; a storage fault stays a
// fault (INTERNAL, UNAVAILABLE, DATA_LOSS), never "not found" (issue 14 part 4).
Status run_lookup_error(const storage::Status& st, const std::string& id) {
  switch (st.code) {
    case storage::Status::Code::kNotFound: return api::run_not_found(id);
    case storage::Status::Code::kUnavailable:
      return Status::Unavailable("the run store is unavailable reading run " + id + ": " + st.message).with_reason("INTERNAL");
    case storage::Status::Code::kDataLoss: return api::data_loss("run " + id + ": " + st.message);
    default: return api::internal("could not read run " + id + ": " + st.message);
  }
}

// An id is a run id or "runs/ID", bounded, without control characters.
std::optional<Status> check_id(const std::string& id) {
  if (id.empty()) return api::invalid_argument("id: must be set", {{"id", "must be set"}});
  if (id.size() > kMaxIdBytes || has_control_characters(id))
    return api::invalid_argument("id: not a run id", {{"id", "must be at most " + std::to_string(kMaxIdBytes) +
                                                                      " printable characters"}});
  return std::nullopt;
}

StatusOr<fsdyn::v1::Run> load_run(storage::Store& store, const std::string& name) {
  const std::string id = run_id_of(name);
  if (auto bad = check_id(id)) return *bad;
  auto rec = store.get_run(id);
  if (!rec) return run_lookup_error(rec.status(), id);
  return to_api_run(*rec, store.channels(id));
}

// Bounds of the channel names a read asks for (request_limits.h).
std::vector<FieldViolation> check_channel_names(const google::protobuf::RepeatedPtrField<std::string>& names) {
  FieldViolations out;
  if (static_cast<size_t>(names.size()) > kMaxChannelsRequested)
    out.add("channels", "at most " + std::to_string(kMaxChannelsRequested) + " channels, got " + std::to_string(names.size()));
  for (int i = 0; i < names.size(); ++i)
    check_length("channels[" + std::to_string(i) + "]", names.Get(i), kMaxChannelNameBytes, out);
  return out.list();
}

// Hash of the canonical request a request_id stands for (spec, labels, priority, wall time; the title is in
// the spec): a retry must send the same, docs/api.md "Retries". FNV-1a over the deterministic serialization,
// stable across processes and builds of the same proto.
std::string request_hash(const fsdyn::v1::RunSpec& spec, const fsdyn::v1::CreateRunRequest& request) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream raw(&bytes);
    google::protobuf::io::CodedOutputStream out(&raw);
    out.SetSerializationDeterministic(true);
    spec.SerializeToCodedStream(&out);
  }
  const std::map<std::string, std::string> labels(request.labels().begin(), request.labels().end());
  for (const auto& [k, v] : labels) bytes.append("\x1fL").append(k).append("=").append(v);
  bytes.append("\x1fP").append(std::to_string(request.priority()));
  bytes.append("\x1fW").append(std::to_string(request.max_wall_time().seconds())).append(".").append(std::to_string(request.max_wall_time().nanos()));
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char hex[24];
  std::snprintf(hex, sizeof hex, "f1.%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

std::string run_id_of(const std::string& name) { return name.rfind("runs/", 0) == 0 ? name.substr(5) : name; }

RunService::RunService(storage::Store& store, Executor& executor, ServerLimits limits, bool require_caller)
    : scoped_(store, require_caller), store_(scoped_), executor_(executor), limits_(limits), require_caller_(require_caller) {}

// A held slot of one client's streams; gives it back on destruction.
class RunService::ClientStreamLease final : public StreamLease {
 public:
  ClientStreamLease(RunService& service, std::string client) : service_(service), client_(std::move(client)) {}
  ~ClientStreamLease() override {
    std::lock_guard lock(service_.streams_mu_);
    if (auto it = service_.streams_.find(client_); it != service_.streams_.end() && --it->second <= 0) service_.streams_.erase(it);
  }

 private:
  RunService& service_;
  const std::string client_;
};

StatusOr<std::shared_ptr<StreamLease>> RunService::acquire_stream_lease() {
  const Caller* caller = current_caller();
  const std::string client = caller ? caller->client : std::string(kLocalUser);
  std::lock_guard lock(streams_mu_);
  int64_t& open = streams_[client];
  if (limits_.max_streams_per_client > 0 && open >= limits_.max_streams_per_client) {
    if (open == 0) streams_.erase(client);
    ++counters_.limit_refusals;
    return api::limit_exceeded("max_streams_per_client",
                                        "client " + client + " already has " + std::to_string(open) +
                                            " result streams open, the limit of max_streams_per_client = " +
                                            std::to_string(limits_.max_streams_per_client) + "; close one first", Status::Exhaustion::kTooMany);
  }
  ++open;
  return std::shared_ptr<StreamLease>(std::make_shared<ClientStreamLease>(*this, client));
}

int64_t RunService::open_streams() const {
  std::lock_guard lock(streams_mu_);
  int64_t n = 0;
  for (const auto& [client, open] : streams_) n += open;
  return n;
}

std::optional<Status> RunService::validate_spec(const fsdyn::v1::RunSpec& spec, std::vector<FieldViolation>* violations,
                                                  const fsdyn::v1::CreateRunRequest& request) {
  FieldViolations out;
  if (spec.kind_case() == fsdyn::v1::RunSpec::KIND_NOT_SET) {
    out.add("spec", "must set exactly one job kind: rig, sweep, flex, slosh or swim");
  }
  if (static_cast<size_t>(request.labels().size()) > kMaxLabels)
    out.add("labels", "at most " + std::to_string(kMaxLabels) + " labels, got " + std::to_string(request.labels().size()));
  for (const auto& [k, v] : request.labels()) {
    // A bad key is named by its first characters only: the key itself may be the oversized text.
    const std::string name = "labels[" + (k.size() > kMaxLabelKeyBytes ? k.substr(0, kMaxLabelKeyBytes) + "..." : k) + "]";
    if (!valid_label_key(k)) out.add(name, "label keys are 1-63 characters of [a-z0-9_.-]");
    if (v.size() > kMaxLabelValueBytes) out.add(name, "label values are at most 255 characters");
    else if (has_control_characters(v)) out.add(name, "label values must not hold control characters");
  }
  if (check_length("request_id", request.request_id(), kMaxRequestIdBytes, out) && has_control_characters(request.request_id()))
    out.add("request_id", "must not hold control characters");
  if (request.priority() < -1000 || request.priority() > 1000) out.add("priority", "must be in [-1000, 1000]");
  if (request.max_wall_time().seconds() < 0 || request.max_wall_time().nanos() < 0)
    out.add("max_wall_time", "must be >= 0");
  check_spec_fields(spec, kMaxSpecStringBytes, out);
  const jobs::JobKind* kind = nullptr;
  if (spec.kind_case() != fsdyn::v1::RunSpec::KIND_NOT_SET) {
    kind = jobs::find_job_kind(spec.kind_case());
    if (!kind) out.add(jobs::kind_name(spec), "job kind '" + jobs::kind_name(spec) + "' is not available in this server build");
  }
  // The one conversion of the spec (JobKind::prepare): its violations, the bound it is over, or its estimate.
  // It runs whatever was found above, so that one answer names every problem (a NaN and a range error both);
  // a field already reported is not reported twice (a NaN also fails "must be > 0").
  std::optional<StatusOr<jobs::PreparedRun>> prepared;
  if (kind) {
    try {
      prepared = kind->prepare(spec);
    } catch (const std::exception& ex) {
      out.add(jobs::kind_name(spec), std::string("validation failed: ") + ex.what());
    }
  }
  *violations = out.list();
  if (prepared && !prepared->ok() && prepared->status().code != Status::Code::kResourceExhausted) {
    std::vector<FieldViolation> by_kind = prepared->status().field_violations;
    if (by_kind.empty()) by_kind.push_back({jobs::kind_name(spec), prepared->status().message});
    for (const auto& v : by_kind) {
      const bool seen = std::any_of(violations->begin(), violations->end(), [&](const FieldViolation& o) { return o.field == v.field; });
      if (!seen) violations->push_back(v);
    }
  }
  if (!violations->empty() || !prepared) return std::nullopt;
  if (!prepared->ok()) {  // over a bound the job itself knows (e.g. slosh.numerics.max_steps)
    const Status& st = prepared->status();
    return api::limit_exceeded(st.quota_subject, st.message, Status::Exhaustion::kTooLarge);
  }
  const jobs::ResourceEstimate& est = (*prepared)->estimate;
  auto over = [](double v, double limit) { return limit > 0 && v > limit; };
  auto fmt = [](double v) { return FieldViolations::format(v); };
  if (over(est.cells, limits_.max_cells))
    return api::limit_exceeded("max_cells", "run needs " + fmt(est.cells) + " cells, over the limit of " + fmt(limits_.max_cells), Status::Exhaustion::kTooLarge);
  if (over(est.steps, limits_.max_steps))
    return api::limit_exceeded("max_steps", "run needs " + fmt(est.steps) + " steps, over the limit of " + fmt(limits_.max_steps), Status::Exhaustion::kTooLarge);
  if (over(est.samples, limits_.max_samples))
    return api::limit_exceeded("max_samples", "run would record " + fmt(est.samples) + " samples, over the limit of " + fmt(limits_.max_samples), Status::Exhaustion::kTooLarge);
  if (over(est.memory_bytes, limits_.max_memory_bytes))
    return api::limit_exceeded("max_memory_bytes", "run needs an estimated " + fmt(est.memory_bytes) + " bytes of memory, over the limit of " + fmt(limits_.max_memory_bytes), Status::Exhaustion::kTooLarge);
  const int64_t wall_ms = request.max_wall_time().seconds() * 1000 + request.max_wall_time().nanos() / 1000000;
  if (wall_ms > limits_.max_wall_time.count())
    return api::limit_exceeded("max_wall_time", "max_wall_time of " + std::to_string(wall_ms / 1000) + " s is over the server's limit of " + std::to_string(limits_.max_wall_time.count() / 1000) + " s", Status::Exhaustion::kTooLarge);
  return std::nullopt;
}

void RunService::prune_request_ids_if_due() {
  const int64_t retention_us = limits_.request_id_retention.count() * 1000;
  if (retention_us <= 0) return;
  const int64_t now = now_micros();
  int64_t due = next_prune_us_.load();
  if (now < due) return;
  const int64_t interval = std::min<int64_t>(60'000'000, std::max<int64_t>(retention_us / 2, 100'000));
  if (!next_prune_us_.compare_exchange_strong(due, now + interval)) return;  // another call prunes
  // A failure leaves the ids a while longer: retention is housekeeping, not worth failing a CreateRun over.
  (void)scoped_.base().prune_request_ids(now - retention_us);
}

StatusOr<fsdyn::v1::Run> RunService::create_run(const fsdyn::v1::CreateRunRequest& request) {
  prune_request_ids_if_due();
  if (draining_) return api::draining("server is shutting down; retry on another instance or later");
  const Caller* caller = current_caller();
  if (caller == nullptr && require_caller_) return api::unauthenticated();
  const std::string owner = caller ? caller->user : std::string(kLocalUser);
  fsdyn::v1::RunSpec spec = request.spec();
  if (request.example().size() > kMaxExampleNameBytes)
    return api::invalid_argument("example: name too long", {{"example", "must be at most " + std::to_string(kMaxExampleNameBytes) + " bytes"}});
  if (!request.example().empty()) {
    if (request.has_spec()) return api::invalid_argument("set spec or example, not both", {{"example", "must be empty when spec is set"}});
    const auto& all = examples::embedded_examples();
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& e) { return e.name == request.example(); });
    if (it == all.end()) return api::invalid_argument("unknown example", {{"example", "no built-in example named '" + request.example() + "' (see ListExamples)"}});
    auto st = google::protobuf::util::JsonStringToMessage(std::string(it->json), &spec);
    if (!st.ok()) return api::internal("built-in example " + request.example() + " does not parse: " + std::string(st.message()));
  }
  std::vector<FieldViolation> violations;
  if (auto err = validate_spec(spec, &violations, request)) {
    ++counters_.runs_rejected;
    return *err;
  }
  if (!violations.empty()) {
    ++counters_.runs_rejected;
    std::string msg = "the run spec has " + std::to_string(violations.size()) + " problem" + (violations.size() > 1 ? "s" : "") + ": ";
    for (size_t i = 0; i < violations.size() && i < 3; ++i) msg += (i ? "; " : "") + violations[i].field + ": " + violations[i].description;
    if (violations.size() > 3) msg += "; ...";
    Status e = api::invalid_argument(msg, violations);
    e.reason = "INVALID_SPEC";
    return e;
  }

  storage::RunRecord rec;
  rec.id = new_run_id();
  rec.kind = jobs::kind_name(spec);
  rec.title = spec.title();
  rec.spec = spec.SerializeAsString();
  rec.request_id = request.request_id();
  if (!rec.request_id.empty()) rec.request_hash = request_hash(spec, request);
  rec.owner = owner;
  rec.labels = {request.labels().begin(), request.labels().end()};
  rec.priority = request.priority();
  rec.state = storage::RunState::kQueued;
  rec.create_time = now_micros();
  rec.max_wall_time_ms = request.max_wall_time().seconds() * 1000 + request.max_wall_time().nanos() / 1000000;
  if (request.validate_only()) {
    rec.id.clear();
    return to_api_run(rec, {});
  }
  // A retry (a request_id already used) creates nothing, so the queue limits do not apply to it: it gets the
  // run it made before (or, for another user's request_id, ALREADY_EXISTS from the insert below).
  storage::RunQuery same_request;
  same_request.request_id = rec.request_id;
  same_request.limit = 0;  // the count only
  const bool retry = !rec.request_id.empty() && scoped_.base().list_runs(same_request).total > 0;
  if (!retry && store_.queued_count() >= limits_.max_queued) {
    ++counters_.limit_refusals;
    return api::limit_exceeded("max_queued", "the queue holds " + std::to_string(limits_.max_queued) + " runs, its limit; retry later", Status::Exhaustion::kTooMany);
  }
  if (!retry && limits_.max_queued_per_user > 0) {
    storage::RunQuery mine;
    mine.owner = owner;
    mine.states = {storage::RunState::kQueued};
    mine.limit = 0;  // the count only
    const int64_t queued = scoped_.base().list_runs(mine).total;
    if (queued >= limits_.max_queued_per_user) {
      ++counters_.limit_refusals;
      return api::limit_exceeded("max_queued_per_user",
                                          "user " + owner + " has " + std::to_string(queued) +
                                              " queued runs, the limit of max_queued_per_user = " +
                                              std::to_string(limits_.max_queued_per_user) + "; retry when some have started", Status::Exhaustion::kTooMany);
    }
  }
  std::optional<storage::RunRecord> existing;
  auto st = store_.insert_run(rec, &existing);
  if (st.code == storage::Status::Code::kResourceExhausted)
    return api::limit_exceeded("db_max_bytes", "the database is full (its disk, or --db-max-bytes): " + st.message, Status::Exhaustion::kStorageFull);
  if (st.code == storage::Status::Code::kAlreadyExists) return Status::AlreadyExists(st.message).with_reason("REQUEST_ID_IN_USE");
  if (!st.ok()) return api::internal("could not store the run: " + st.message);
  if (existing) {
    // A retry is the same request again; the same request_id with another payload is a client bug that
    // would otherwise silently get the old run (runs stored before hashes were kept have none: taken as same).
    if (!existing->request_hash.empty() && existing->request_hash != rec.request_hash) {
      ++counters_.runs_rejected;
      Status e = api::invalid_argument(
          "request_id '" + rec.request_id + "' was used for another request (run " + existing->id +
              "); a retry must send the same spec, title, labels, priority and max_wall_time, a new request a new request_id",
          {{"request_id", "already used by run " + existing->id + " with a different request"}});
      e.reason = "REQUEST_ID_REUSED";
      e.metadata["run"] = existing->id;
      return e;
    }
    return to_api_run(*existing, store_.channels(existing->id));
  }
  ++counters_.runs_created;
  executor_.wake();
  return to_api_run(rec, {});
}

StatusOr<fsdyn::v1::Run> RunService::get_run(const fsdyn::v1::GetRunRequest& request) { return load_run(store_, request.id()); }

StatusOr<fsdyn::v1::ListRunsResponse> RunService::list_runs(const fsdyn::v1::ListRunsRequest& request) {
  if (request.page_size() < 0) return api::invalid_argument("page_size must be >= 0", {{"page_size", "must be >= 0"}});
  FieldViolations too_long;
  check_length("filter", request.filter(), kMaxFilterBytes, too_long);
  check_length("order_by", request.order_by(), kMaxOrderByBytes, too_long);
  check_length("page_token", request.page_token(), kMaxPageTokenBytes, too_long);
  if (!too_long.empty()) return api::invalid_argument("ListRuns parameters too long", too_long.list());
  storage::RunQuery q;
  q.limit = request.page_size() == 0 ? kDefaultPageSize : std::min(request.page_size(), kMaxPageSize);
  if (Status e = parse_run_filter(request.filter(), &q); !e.ok()) return e;
  if (Status e = parse_run_order(request.order_by(), &q); !e.ok()) return e;
  const std::string query_key = request.filter() + "|" + request.order_by();
  if (!request.page_token().empty()) {
    storage::RunCursor after;
    if (!decode_page_token(request.page_token(), query_key, &after))
      return api::invalid_argument("page_token is invalid or was made for another filter/order_by",
                                        {{"page_token", "invalid, or the filter or order_by changed"}});
    q.after = std::move(after);
  }
  // One row more than the page tells whether a next page exists (keyset paging cannot compare an offset
  // with the total, which counts the rows before the cursor too).
  const int page_size = q.limit;
  q.limit = page_size + 1;
  storage::RunPage page = store_.list_runs(q);
  const bool more = static_cast<int>(page.runs.size()) > page_size;
  if (more) page.runs.resize(static_cast<size_t>(page_size));
  std::vector<std::string> ids;
  for (const auto& r : page.runs) ids.push_back(r.id);
  const auto channels = store_.channels_of(ids);  // one query for the page
  static const std::vector<storage::ChannelRecord> kNone;
  fsdyn::v1::ListRunsResponse resp;
  for (const auto& r : page.runs) {
    auto it = channels.find(r.id);
    *resp.add_runs() = to_api_run(r, it == channels.end() ? kNone : it->second);
  }
  resp.set_total_size(static_cast<int32_t>(page.total));
  if (more && !page.runs.empty()) {
    const auto& last = page.runs.back();
    resp.set_next_page_token(encode_page_token(query_key, storage::RunCursor{last.priority, last.create_time, last.id}));
  }
  return resp;
}

StatusOr<fsdyn::v1::Run> RunService::cancel_run(const fsdyn::v1::CancelRunRequest& request) {
  const std::string id = run_id_of(request.id());
  storage::RunRecord after;
  auto st = store_.request_cancel(id, &after);
  if (st.code == storage::Status::Code::kNotFound) return api::run_not_found(id);
  if (st.code == storage::Status::Code::kFailedPrecondition)
    return api::failed_precondition("run " + id + " has already ended (" + st.message + "); only QUEUED or RUNNING runs can be cancelled", "RUN_ALREADY_ENDED");
  if (!st.ok()) return api::internal(st.message);
  executor_.cancel(id);
  return load_run(store_, id);
}

StatusOr<fsdyn::v1::DeleteRunResponse> RunService::delete_run(const fsdyn::v1::DeleteRunRequest& request) {
  const std::string id = run_id_of(request.id());
  auto st = store_.delete_run(id);
  if (st.code == storage::Status::Code::kNotFound) return api::run_not_found(id);
  if (st.code == storage::Status::Code::kFailedPrecondition)
    return api::failed_precondition("run " + id + " is running; cancel it first", "RUN_IS_RUNNING");
  if (!st.ok()) return api::internal(st.message);
  remove_artifact_files(executor_.artifact_dir(id));  // best effort: the run's record is gone either way
  return fsdyn::v1::DeleteRunResponse{};
}

StatusOr<fsdyn::v1::ListRunArtifactsResponse> RunService::list_run_artifacts(
    const fsdyn::v1::ListRunArtifactsRequest& request) {
  const std::string id = run_id_of(request.id());
  if (auto bad = check_id(id)) return *bad;
  if (auto rec = store_.get_run(id); !rec) return run_lookup_error(rec.status(), id);
  return list_artifact_files(executor_.artifact_dir(id));
}

StatusOr<fsdyn::v1::RunArtifact> RunService::read_run_artifact(const fsdyn::v1::ReadRunArtifactRequest& request) {
  const std::string id = run_id_of(request.id());
  if (auto bad = check_id(id)) return *bad;
  if (auto rec = store_.get_run(id); !rec) return run_lookup_error(rec.status(), id);
  return read_artifact_file(executor_.artifact_dir(id), request.name(), limits_.max_artifact_bytes);
}

StatusOr<fsdyn::v1::Run> RunService::wait_run(const fsdyn::v1::WaitRunRequest& request, std::chrono::steady_clock::time_point deadline) {
  const std::string id = run_id_of(request.id());
  auto timeout = std::chrono::seconds(request.timeout().seconds()) + std::chrono::nanoseconds(request.timeout().nanos());
  if (timeout < std::chrono::nanoseconds(0)) return api::invalid_argument("timeout must be >= 0", {{"timeout", "must be >= 0"}});
  if (timeout > std::chrono::minutes(10)) timeout = std::chrono::minutes(10);
  const auto until = std::min(deadline, std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout));
  while (true) {
    auto rec = store_.get_run(id);
    if (!rec) return run_lookup_error(rec.status(), id);
    if (storage::is_terminal(rec->state) || std::chrono::steady_clock::now() >= until || draining_)
      return to_api_run(*rec, store_.channels(id));
    store_.wait_for_change(id, INT64_MAX, std::min(until, std::chrono::steady_clock::now() + std::chrono::milliseconds(500)));
  }
}

std::optional<Status> RunService::stream_results(const fsdyn::v1::StreamRunResultsRequest& request,
                                                   const std::function<bool(const fsdyn::v1::ResultChunk&)>& emit,
                                                   const std::function<bool()>& cancelled,
                                                   std::shared_ptr<StreamLease> lease) {
  const std::string id = run_id_of(request.id());
  if (auto bad = check_id(id)) return *bad;
  if (auto bad = check_channel_names(request.channels()); !bad.empty()) return api::invalid_argument("bad channel names", bad);
  auto rec = store_.get_run(id);
  if (!rec) return run_lookup_error(rec.status(), id);
  if (!lease) {
    auto taken = acquire_stream_lease();
    if (!taken.ok()) return taken.status();
    lease = std::move(taken.value());
  }
  if (request.after_seq() < 0) return api::invalid_argument("after_seq must be >= 0", {{"after_seq", "must be >= 0"}});
  int64_t seq = request.after_seq();
  std::vector<storage::ChannelRecord> channels;
  std::vector<int> filter;
  bool filter_resolved = request.channels().empty();
  auto resolve = [&]() -> std::optional<Status> {
    channels = store_.channels(id);
    if (filter_resolved || channels.empty()) return std::nullopt;
    auto bad = channel_indexes(channels, request.channels(), &filter);
    if (!bad.empty()) return api::invalid_argument("unknown channel", bad);
    filter_resolved = true;
    return std::nullopt;
  };
  if (auto e = resolve()) return e;
  auto last_sent = std::chrono::steady_clock::now();
  // Progress goes out at least every kProgressInterval while the run is live, whether or not chunks flow:
  // a run that records steadily never leaves the stream idle long enough for a heartbeat, and a watcher's
  // bar would never move (issue 14 part 5).
  constexpr auto kProgressInterval = std::chrono::milliseconds(500);
  auto last_progress = std::chrono::steady_clock::time_point{};
  int64_t last_progress_update = -1;
  auto progress_message = [&](const storage::RunRecord& run) {
    fsdyn::v1::ResultChunk beat;
    beat.set_seq(seq);
    auto* p = beat.mutable_progress();
    p->set_sim_time(run.progress.sim_time);
    p->set_fraction(run.progress.fraction);
    p->set_step(run.progress.step);
    if (run.progress.eta_seconds >= 0) p->mutable_eta()->set_seconds(static_cast<int64_t>(run.progress.eta_seconds));
    return beat;
  };
  while (!cancelled()) {
    // Read the run before its chunks: if it was terminal then, every chunk was already committed, and an
    // empty read means there is nothing more to send up to pre->last_seq.
    auto pre = store_.get_run(id);
    if (!pre && pre.status().code == storage::Status::Code::kNotFound) return std::nullopt;  // deleted while streaming
    if (!pre) return run_lookup_error(pre.status(), id);
    if (channels.empty() || !filter_resolved) {
      if (auto e = resolve()) return e;
    }
    if (!channels.empty() && filter_resolved) {
      auto chunks = store_.read_chunks(id, seq, filter, kStreamBatchSamples);
      for (auto& c : chunks) {
        fsdyn::v1::ResultChunk msg;
        msg.set_seq(c.seq);
        if (c.channel_index >= 0 && c.channel_index < static_cast<int>(channels.size())) {
          msg.set_channel(channels[c.channel_index].name);
          msg.set_unit(channels[c.channel_index].unit);
        }
        msg.mutable_t()->Assign(c.t.begin(), c.t.end());
        msg.mutable_values()->Assign(c.v.begin(), c.v.end());
        counters_.samples_streamed += static_cast<int64_t>(c.v.size());
        if (!emit(msg)) return std::nullopt;
        seq = c.seq;
        last_sent = std::chrono::steady_clock::now();
      }
      if (!chunks.empty()) {
        const auto now = std::chrono::steady_clock::now();
        if (!storage::is_terminal(pre->state) && pre->progress.update_time != last_progress_update &&
            now - last_progress >= kProgressInterval) {
          if (!emit(progress_message(*pre))) return std::nullopt;
          last_progress = last_sent = now;
          last_progress_update = pre->progress.update_time;
        }
        continue;
      }
      seq = std::max(seq, pre->last_seq);  // chunks up to there exist but are filtered out
    }
    if (storage::is_terminal(pre->state) && pre->last_seq <= seq) {
      fsdyn::v1::ResultChunk last;
      last.set_seq(seq);
      *last.mutable_run() = to_api_run(*pre, store_.channels(id));
      emit(last);
      return std::nullopt;
    }
    if (draining_) return std::nullopt;
    const auto now = std::chrono::steady_clock::now();
    const bool progress_due = pre->progress.update_time != last_progress_update && now - last_progress >= kProgressInterval;
    if (progress_due || now - last_sent >= std::chrono::milliseconds(900)) {
      if (!emit(progress_message(*pre))) return std::nullopt;
      last_progress = last_sent = now;
      last_progress_update = pre->progress.update_time;
    }
    store_.wait_for_change(id, seq, std::chrono::steady_clock::now() + std::chrono::milliseconds(250));
  }
  return std::nullopt;
}

StatusOr<fsdyn::v1::TimeHistory> RunService::read_time_history(const fsdyn::v1::ReadTimeHistoryRequest& request) {
  const std::string id = run_id_of(request.id());
  if (auto bad = check_id(id)) return *bad;
  if (auto bad = check_channel_names(request.channels()); !bad.empty()) return api::invalid_argument("bad channel names", bad);
  auto rec = store_.get_run(id);
  if (!rec) return run_lookup_error(rec.status(), id);
  if (request.max_points() < 0) return api::invalid_argument("max_points must be >= 0", {{"max_points", "must be >= 0"}});
  const double t0 = request.has_t0() ? request.t0() : -std::numeric_limits<double>::infinity();
  const double t1 = request.has_t1() ? request.t1() : std::numeric_limits<double>::infinity();
  if (t0 > t1) return api::invalid_argument("t0 must be <= t1", {{"t0", "must be <= t1"}});
  const auto channels = store_.channels(id);
  std::vector<int> wanted;
  std::vector<FieldViolation> bad;
  if (request.channels().empty()) {
    for (size_t i = 0; i < channels.size(); ++i) wanted.push_back(static_cast<int>(i));
  } else {
    bad = channel_indexes(channels, request.channels(), &wanted);
  }
  if (!bad.empty()) return api::invalid_argument("unknown channel", bad);
  fsdyn::v1::TimeHistory out;
  out.set_run_id(id);
  int64_t total = 0;
  for (int idx : wanted) {
    std::vector<double> t, v;
    auto st = store_.read_series(id, idx, t0, t1, &t, &v);
    if (!st.ok()) return st.code == storage::Status::Code::kDataLoss ? api::data_loss(st.message) : api::internal(st.message);
    auto* s = out.add_series();
    s->set_channel(channels[idx].name);
    s->set_unit(channels[idx].unit);
    s->set_samples_in_range(static_cast<int64_t>(t.size()));
    if (request.max_points() > 0) s->set_decimated(decimate_min_max(&t, &v, static_cast<size_t>(request.max_points())));
    total += static_cast<int64_t>(t.size());
    if (total > limits_.max_history_points)
      return api::limit_exceeded("max_history_points", "response would hold more than " + std::to_string(limits_.max_history_points) + " samples; narrow the time range, pick channels, or set max_points", Status::Exhaustion::kTooLarge);
    s->mutable_t()->Assign(t.begin(), t.end());
    s->mutable_values()->Assign(v.begin(), v.end());
  }
  return out;
}

StatusOr<fsdyn::v1::ListExamplesResponse> RunService::list_examples(const fsdyn::v1::ListExamplesRequest&) {
  fsdyn::v1::ListExamplesResponse resp;
  for (const auto& e : examples::embedded_examples()) {
    fsdyn::v1::RunSpec spec;
    if (!google::protobuf::util::JsonStringToMessage(std::string(e.json), &spec).ok()) continue;
    auto* ex = resp.add_examples();
    ex->set_name(std::string(e.name));
    ex->set_kind(jobs::kind_name(spec));
    ex->set_title(spec.title());
    *ex->mutable_spec() = std::move(spec);
  }
  return resp;
}

StatusOr<fsdyn::v1::RigStabilityReport> RunService::analyze_rig_stability(const fsdyn::v1::AnalyzeRigStabilityRequest& request) {
#ifdef FSDYN_HAVE_RIG
  FieldViolations pre("rig");
  check_all_numbers_finite(request.rig(), pre);
  if (!pre.empty()) return api::invalid_argument("the rig spec has non-finite numbers", pre.list());
  fsdyn::v1::RigStabilityReport report;
  FieldViolations v = jobs::analyze_rig_stability(request.rig(), &report);
  if (!v.empty()) return api::invalid_argument("the rig spec is invalid", v.list());
  return report;
#else
  (void)request;
  return Status::Unimplemented("this server was built without the rig solver").with_reason("KIND_NOT_BUILT");
#endif
}

}  // namespace fsdyn::server
