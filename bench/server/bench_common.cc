#include "bench/server/bench_common.h"

#include <fmt/format.h>

#include "solvers/common/heap_reuse.h"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace fsdyn::bench {

namespace {
bool terminal(fsdyn::v1::Run::State s) {
  return s == fsdyn::v1::Run::SUCCEEDED || s == fsdyn::v1::Run::FAILED || s == fsdyn::v1::Run::CANCELLED;
}
}  // namespace

BenchServer::BenchServer(int workers, std::vector<std::string> extra) {
  keep_large_allocations_mapped();  // as fsdynd and fsdyn do (solvers/common/heap_reuse.h)
  server_ = std::make_unique<integration::ServerProcess>(tmp_.path() + "/bench.db", std::move(extra), workers);
  if (!server_->start()) {
    fmt::print(stderr, "fsdynd did not start: {}\n", server_->error());
    std::exit(1);
  }
  fsdyn::client::ConnectionOptions o;
  o.address = server_->grpc_address();
  o.call_timeout = std::chrono::milliseconds(60000);
  conn_ = std::make_unique<fsdyn::client::Connection>(o);
}

fsdyn::v1::Example BenchServer::rig_example() {
  fsdyn::v1::ListExamplesResponse resp;
  auto ctx = conn_->context();
  const grpc::Status s = conn_->runs().ListExamples(ctx.get(), {}, &resp);
  if (!s.ok()) {
    fmt::print(stderr, "ListExamples: {}\n", s.error_message());
    std::exit(1);
  }
  std::optional<fsdyn::v1::Example> found;
  for (const auto& e : resp.examples())
    if (e.kind() == "rig" && (!found || e.name() == "rig/seed_nominal")) found = e;
  fsdyn::v1::CreateRunRequest probe;
  fsdyn::v1::Run run;
  if (found) {
    probe.set_example(found->name());
    probe.set_validate_only(true);
    auto pctx = conn_->context();
    if (!conn_->runs().CreateRun(pctx.get(), probe, &run).ok()) found.reset();
  }
  if (!found) {
    fmt::print("skipped: no runnable rig example on this server (rig kind not built)\n");
    std::exit(0);
  }
  return *found;
}

fsdyn::v1::Run BenchServer::run_to_end(const fsdyn::v1::RunSpec& spec) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = spec;
  fsdyn::v1::Run run;
  auto ctx = conn_->context();
  grpc::Status s = conn_->runs().CreateRun(ctx.get(), req, &run);
  if (!s.ok()) {
    fmt::print(stderr, "CreateRun: {}\n", s.error_message());
    std::exit(1);
  }
  const std::string id = run.id();
  for (;;) {
    fsdyn::v1::WaitRunRequest w;
    w.set_id(id);
    w.mutable_timeout()->set_seconds(30);
    auto wctx = conn_->context(std::chrono::milliseconds(45000));
    s = conn_->runs().WaitRun(wctx.get(), w, &run);
    if (!s.ok()) {
      fmt::print(stderr, "WaitRun: {}\n", s.error_message());
      std::exit(1);
    }
    if (terminal(run.state())) break;
  }
  if (run.state() != fsdyn::v1::Run::SUCCEEDED) {
    fmt::print(stderr, "run {} ended {}: {}\n", id, fsdyn::v1::Run::State_Name(run.state()), run.error().message());
    std::exit(1);
  }
  return run;
}

namespace {
// Multiplies the double field `name` of the spec's kind message; false when there is none (or it is 0,
// which means "the default" in these specs and cannot be scaled).
bool scale_field(fsdyn::v1::RunSpec& spec, const char* name, double factor) {
  const auto* refl = spec.GetReflection();
  const auto* kind = refl->GetOneofFieldDescriptor(spec, spec.GetDescriptor()->FindOneofByName("kind"));
  if (kind == nullptr) return false;
  google::protobuf::Message* m = refl->MutableMessage(&spec, kind);
  const auto* f = m->GetDescriptor()->FindFieldByName(name);
  if (f == nullptr || f->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE || f->is_repeated())
    return false;
  const double v = m->GetReflection()->GetDouble(*m, f);
  if (v == 0) return false;
  m->GetReflection()->SetDouble(m, f, v * factor);
  return true;
}
}  // namespace

fsdyn::v1::RunSpec scale_end_time(const fsdyn::v1::RunSpec& spec, double factor) {
  fsdyn::v1::RunSpec out = spec;
  for (const char* name : {"end_time", "t_end", "duration"})
    if (scale_field(out, name, factor)) break;
  return out;
}

fsdyn::v1::RunSpec BenchServer::spec_with_samples(const fsdyn::v1::Example& ex, double samples) {
  const fsdyn::v1::Run nominal = run_to_end(ex.spec());
  if (nominal.channels_size() == 0 || nominal.channels(0).samples() < 2) {
    fmt::print(stderr, "the nominal run stored no samples\n");
    std::exit(1);
  }
  const double factor = 1.02 * samples / static_cast<double>(nominal.channels(0).samples());
  // More samples per simulated second where the spec has an output rate (cheap: dense output), more
  // simulated time for the rest; at most 20x longer so that the solver time stays short.
  const double time_factor = std::min(factor, 20.0);
  fsdyn::v1::RunSpec spec = scale_end_time(ex.spec(), time_factor);
  if (!scale_field(spec, "sample_rate", factor / time_factor)) spec = scale_end_time(ex.spec(), factor);
  return spec;
}

void print_figure(const std::string& name, double value, const std::string& unit, double target,
                  bool higher_is_better) {
  const double ratio = value / target;
  const bool meets = higher_is_better ? ratio >= 1 : ratio <= 1;
  fmt::print("{}: {:.4g} {}  (target {} {} {}; ratio {:.3f}, {} the target)\n", name, value, unit,
             higher_is_better ? ">=" : "<=", target, unit, ratio, meets ? "meets" : "misses");
}

}  // namespace fsdyn::bench
