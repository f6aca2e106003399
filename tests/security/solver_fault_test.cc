// A solver that throws fails only its own run (issue 8 "Tests: Faults"): the worker pool runs real rig runs
// against a store that makes the solver's first call into its context (declare_channels -> begin_results)
// throw for runs titled "throw". That run ends FAILED with reason INTERNAL and the exception's text; the
// runs around it, on the same single worker, succeed; the worker is still alive afterwards.
#include <filesystem>

#include <gtest/gtest.h>

#include "server/run_service.h"
#include "tests/security/run_error.h"

namespace fsdyn::server {
namespace {

// Delegates to a real store; begin_results of a run titled "throw" throws, as a solver bug would.
class ThrowingStore final : public storage::Store {
 public:
  explicit ThrowingStore(storage::Store& s) : s_(s) {}
  storage::Status insert_run(const storage::RunRecord& r, std::optional<storage::RunRecord>* e) override { return s_.insert_run(r, e); }
  storage::StatusOr<storage::RunRecord> get_run(const std::string& id) override { return s_.get_run(id); }
  storage::RunPage list_runs(const storage::RunQuery& q) override { return s_.list_runs(q); }
  storage::Status delete_run(const std::string& id) override { return s_.delete_run(id); }
  std::optional<storage::RunRecord> claim_next_run(const std::vector<std::string>& skip) override { return s_.claim_next_run(skip); }
  using storage::Store::claim_next_run;
  std::vector<std::string> requeue_interrupted_runs(std::vector<std::string>* c) override { return s_.requeue_interrupted_runs(c); }
  storage::Status requeue_run(const std::string& id, const std::string& n) override { return s_.requeue_run(id, n); }
  storage::Status request_cancel(const std::string& id, storage::RunRecord* a) override { return s_.request_cancel(id, a); }
  int64_t queued_count() override { return s_.queued_count(); }
  std::unique_ptr<storage::RunWriter> begin_results(const std::string& id, const std::vector<storage::ChannelRecord>& c,
                                                    storage::Status* st) override {
    if (auto r = s_.get_run(id); r && r->title == "throw") throw std::runtime_error("injected fault in run " + id);
    return s_.begin_results(id, c, st);
  }
  void update_progress(const std::string& id, const storage::Progress& p) override { s_.update_progress(id, p); }
  storage::Status finish_run(const std::string& id, storage::RunState st, const storage::RunError& e, const std::string& s) override {
    return s_.finish_run(id, st, e, s);
  }
  std::vector<storage::ChannelRecord> channels(const std::string& id) override { return s_.channels(id); }
  std::vector<storage::Chunk> read_chunks(const std::string& id, int64_t a, const std::vector<int>& f, int64_t m) override {
    return s_.read_chunks(id, a, f, m);
  }
  storage::Status read_series(const std::string& id, int c, double t0, double t1, std::vector<double>* t, std::vector<double>* v) override {
    return s_.read_series(id, c, t0, t1, t, v);
  }
  int64_t wait_for_change(const std::string& id, int64_t a, std::chrono::steady_clock::time_point d) override {
    return s_.wait_for_change(id, a, d);
  }
  std::string integrity_check() override { return s_.integrity_check(); }
  void close() override { s_.close(); }

 private:
  storage::Store& s_;
};

TEST(SolverFault, AThrowingSolverFailsOnlyItsOwnRun) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("fsdyn_throw_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  storage::Status st;
  auto real = storage::Store::open((dir / "runs.db").string(), storage::StoreOptions{}, &st);
  ASSERT_TRUE(real) << st.message;
  ThrowingStore store(*real);
  ExecutorOptions eo;
  eo.workers = 1;
  LocalExecutor executor(store, eo);
  RunService service(store, executor, ServerLimits{});
  executor.start();
  std::vector<std::string> ids;
  for (const std::string title : {"ok-1", "throw", "ok-2"}) {
    const auto examples = service.list_examples(fsdyn::v1::ListExamplesRequest{});
    ASSERT_TRUE(examples.ok());
    fsdyn::v1::RunSpec spec;
    for (const auto& e : examples.value().examples())
      if (e.name() == "rig/seed_nominal") spec = e.spec();
    spec.set_title(title);
    fsdyn::v1::CreateRunRequest r;
    *r.mutable_spec() = spec;
    auto made = service.create_run(r);
    ASSERT_TRUE(made.ok()) << made.status().message;
    ids.push_back(made.value().id());
  }
  std::vector<fsdyn::v1::Run> done;
  for (const auto& id : ids) {
    fsdyn::v1::WaitRunRequest w;
    w.set_id(id);
    w.mutable_timeout()->set_seconds(60);
    done.push_back(service.wait_run(w, std::chrono::steady_clock::time_point::max()).value());
  }
  EXPECT_EQ(done[0].state(), fsdyn::v1::Run::SUCCEEDED);
  EXPECT_EQ(done[1].state(), fsdyn::v1::Run::FAILED);
  EXPECT_EQ(security::error_reason(done[1]), "INTERNAL");
  EXPECT_NE(done[1].error().message().find("injected fault"), std::string::npos) << done[1].error().message();
  EXPECT_EQ(done[2].state(), fsdyn::v1::Run::SUCCEEDED);  // same worker, after the throw
  executor.shutdown();
  real->close();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fsdyn::server
