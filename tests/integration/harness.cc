#include "tests/integration/harness.h"

#include <algorithm>
#include <iostream>
#include <thread>

#include "client/call_error.h"

namespace fsdyn::integration {

bool is_terminal(fsdyn::v1::Run::State s) {
  return s == fsdyn::v1::Run::SUCCEEDED || s == fsdyn::v1::Run::FAILED || s == fsdyn::v1::Run::CANCELLED;
}

Harness::Harness(std::vector<std::string> extra_flags, int workers)
    : db_path_(tmp_.path() + "/fsdyn.db"), extra_(std::move(extra_flags)), workers_(workers) {}

bool Harness::start() {
  server_ = std::make_unique<ServerProcess>(db_path_, extra_, workers_);
  if (!server_->start()) {
    ADD_FAILURE() << "fsdynd did not start: " << server_->error();
    return false;
  }
  fsdyn::client::ConnectionOptions o;
  o.address = server_->grpc_address();
  for (size_t i = 0; i + 1 < extra_.size(); ++i)
    if (extra_[i] == "--token") o.token = extra_[i + 1];
  conn_ = std::make_unique<fsdyn::client::Connection>(o);
  return true;
}

std::optional<fsdyn::v1::Example> Harness::example_of(const std::string& kind) {
  fsdyn::v1::ListExamplesResponse resp;
  auto ctx = conn_->context();
  const grpc::Status s = conn_->runs().ListExamples(ctx.get(), {}, &resp);
  if (!s.ok()) {
    ADD_FAILURE() << "ListExamples: " << s.error_message();
    return std::nullopt;
  }
  std::optional<fsdyn::v1::Example> found;
  for (const auto& e : resp.examples()) {
    if (e.kind() != kind) continue;
    if (!found || e.name() == kind + "/seed_nominal") found = e;
  }
  if (!found) return std::nullopt;
  // Examples are embedded whatever the build; whether the kind runs here, validate_only tells.
  fsdyn::v1::CreateRunRequest probe;
  probe.set_example(found->name());
  probe.set_validate_only(true);
  fsdyn::v1::Run run;
  auto pctx = conn_->context();
  const grpc::Status ps = conn_->runs().CreateRun(pctx.get(), probe, &run);
  if (!ps.ok()) {
    std::cerr << "[ skip    ] " << found->name() << " does not validate on this server: " << ps.error_message()
              << "\n";
    return std::nullopt;
  }
  return found;
}

fsdyn::v1::RunSpec Harness::stretched(const fsdyn::v1::RunSpec& spec, double factor) {
  fsdyn::v1::RunSpec out = spec;
  const auto* oneof = out.GetDescriptor()->FindOneofByName("kind");
  const auto* refl = out.GetReflection();
  const auto* kind_field = refl->GetOneofFieldDescriptor(out, oneof);
  if (kind_field == nullptr) return out;
  google::protobuf::Message* kind_msg = refl->MutableMessage(&out, kind_field);
  // A sweep nests its rig under "base"; stretch the innermost message that has a time field.
  for (int depth = 0; depth < 2 && kind_msg != nullptr; ++depth) {
    const auto* d = kind_msg->GetDescriptor();
    for (const char* name : {"end_time", "t_end", "duration"}) {
      const auto* f = d->FindFieldByName(name);
      if (f != nullptr && f->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE && !f->is_repeated()) {
        const auto* r = kind_msg->GetReflection();
        r->SetDouble(kind_msg, f, r->GetDouble(*kind_msg, f) * factor);
        return out;
      }
    }
    const auto* base = d->FindFieldByName("base");
    kind_msg = (base && base->message_type()) ? kind_msg->GetReflection()->MutableMessage(kind_msg, base) : nullptr;
  }
  return out;
}

fsdyn::v1::RunSpec Harness::long_spec(const fsdyn::v1::Example& example, double wall_seconds) {
  if (nominal_wall_ < 0) {
    fsdyn::v1::CreateRunRequest req;
    *req.mutable_spec() = example.spec();
    const fsdyn::v1::Run done = wait_terminal(create(req).id());
    const auto secs = [](const google::protobuf::Timestamp& t) { return t.seconds() + 1e-9 * t.nanos(); };
    // The solver's own time (summary wall_time) where the run reports it: start to end also counts a batch
    // worker's start-up (about a second under Slurm), which would stretch a "long" run far too little.
    double wall = secs(done.end_time()) - secs(done.start_time());
    for (const auto& e : done.summary())
      if (e.key() == "wall_time" && e.number() > 0) wall = std::min(wall, e.number());
    nominal_wall_ = std::max(1e-3, wall);
  }
  return stretched(example.spec(), std::clamp(wall_seconds / nominal_wall_, 2.0, 1e5));
}

fsdyn::v1::Run Harness::create(const fsdyn::v1::CreateRunRequest& req) {
  fsdyn::v1::Run run;
  auto ctx = conn_->context();
  const grpc::Status s = conn_->runs().CreateRun(ctx.get(), req, &run);
  EXPECT_TRUE(s.ok()) << "CreateRun: " << fsdyn::client::format_error(fsdyn::client::decode_status(s));
  return run;
}

fsdyn::v1::Run Harness::get(const std::string& id) {
  fsdyn::v1::GetRunRequest req;
  req.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = conn_->context();
  const grpc::Status s = conn_->runs().GetRun(ctx.get(), req, &run);
  EXPECT_TRUE(s.ok()) << "GetRun " << id << ": " << s.error_message();
  return run;
}

fsdyn::v1::Run Harness::wait_terminal(const std::string& id, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  fsdyn::v1::Run run;
  while (std::chrono::steady_clock::now() < deadline) {
    fsdyn::v1::WaitRunRequest req;
    req.set_id(id);
    req.mutable_timeout()->set_seconds(5);
    auto ctx = conn_->context(std::chrono::milliseconds(15000));
    const grpc::Status s = conn_->runs().WaitRun(ctx.get(), req, &run);
    if (!s.ok()) {
      ADD_FAILURE() << "WaitRun " << id << ": " << s.error_message();
      return run;
    }
    if (is_terminal(run.state())) return run;
  }
  ADD_FAILURE() << "run " << id << " not terminal after " << seconds << " s (state "
                << fsdyn::v1::Run::State_Name(run.state()) << ")";
  return run;
}

fsdyn::v1::Run Harness::wait_state(const std::string& id, fsdyn::v1::Run::State state, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  fsdyn::v1::Run run;
  while (std::chrono::steady_clock::now() < deadline) {
    run = get(id);
    if (run.state() == state || is_terminal(run.state())) return run;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return run;
}

}  // namespace fsdyn::integration
