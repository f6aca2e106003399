// The defects of issue 14 that RunService answers in-process (a real SQLite store and worker pool, the real
// rig solver): every violation of a spec in one answer, bounded text fields, a request_id reused with another
// payload, request-id retention, keyset paging with one channel query per page, a storage fault that is not
// NOT_FOUND, the cancel of ended runs, a US-units message quoting the value as written, control characters in
// artifact names, and a sweep's progress. Each test states what today's main answered instead.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "server/run_service.h"

namespace fsdyn::server {
namespace {

// Delegates to a real store; counts channel reads and can make get_run fail as a broken disk would.
class ProbeStore final : public storage::Store {
 public:
  explicit ProbeStore(storage::Store& s) : s_(s) {}
  std::atomic<bool> fail_get_run{false};
  std::atomic<int> channels_calls{0}, channels_of_calls{0};

  storage::Status insert_run(const storage::RunRecord& r, std::optional<storage::RunRecord>* e) override { return s_.insert_run(r, e); }
  storage::StatusOr<storage::RunRecord> get_run(const std::string& id) override {
    if (fail_get_run) return storage::Status::Internal("injected: disk I/O error reading run " + id);
    return s_.get_run(id);
  }
  storage::RunPage list_runs(const storage::RunQuery& q) override { return s_.list_runs(q); }
  storage::StatusOr<int64_t> prune_request_ids(storage::Micros before) override { return s_.prune_request_ids(before); }
  storage::Status delete_run(const std::string& id) override { return s_.delete_run(id); }
  std::optional<storage::RunRecord> claim_next_run(const std::vector<std::string>& skip) override { return s_.claim_next_run(skip); }
  using storage::Store::claim_next_run;
  std::vector<std::string> requeue_interrupted_runs(std::vector<std::string>* c) override { return s_.requeue_interrupted_runs(c); }
  storage::Status requeue_run(const std::string& id, const std::string& n) override { return s_.requeue_run(id, n); }
  storage::Status request_cancel(const std::string& id, storage::RunRecord* a) override { return s_.request_cancel(id, a); }
  int64_t queued_count() override { return s_.queued_count(); }
  std::unique_ptr<storage::RunWriter> begin_results(const std::string& id, const std::vector<storage::ChannelRecord>& c,
                                                    storage::Status* st) override {
    return s_.begin_results(id, c, st);
  }
  void update_progress(const std::string& id, const storage::Progress& p) override { s_.update_progress(id, p); }
  storage::Status finish_run(const std::string& id, storage::RunState st, const storage::RunError& e, const std::string& s) override {
    return s_.finish_run(id, st, e, s);
  }
  std::vector<storage::ChannelRecord> channels(const std::string& id) override {
    ++channels_calls;
    return s_.channels(id);
  }
  std::map<std::string, std::vector<storage::ChannelRecord>> channels_of(const std::vector<std::string>& ids) override {
    ++channels_of_calls;
    return s_.channels_of(ids);
  }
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

class DefectsTest : public ::testing::Test {
 protected:
  void SetUp() override { open_service(ServerLimits{}); }
  void open_service(ServerLimits limits) {
    if (executor_) executor_->shutdown();
    service_.reset();
    executor_.reset();
    probe_.reset();
    if (store_) store_->close();
    store_.reset();
    dir_ = std::filesystem::temp_directory_path() / ("fsdyn_defects_" + std::to_string(::getpid()) + "_" +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    storage::Status st;
    store_ = storage::Store::open((dir_ / "runs.db").string(), storage::StoreOptions{}, &st);
    ASSERT_TRUE(store_) << st.message;
    probe_ = std::make_unique<ProbeStore>(*store_);
    ExecutorOptions eo;
    eo.workers = 1;
    eo.artifact_root = (dir_ / "artifacts").string();
    executor_ = std::make_unique<LocalExecutor>(*probe_, eo);
    service_ = std::make_unique<RunService>(*probe_, *executor_, limits);
  }
  void TearDown() override {
    executor_->shutdown();
    store_->close();
    std::filesystem::remove_all(dir_);
  }

 public:
  static fsdyn::v1::RunSpec example(const std::string& name) {
    for (const auto& e : examples::embedded_examples())
      if (e.name == name) {
        fsdyn::v1::RunSpec spec;
        EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(std::string(e.json), &spec).ok());
        return spec;
      }
    ADD_FAILURE() << "no example " << name;
    return {};
  }

 protected:
  static std::set<std::string> fields_of(const Status& e) {
    std::set<std::string> out;
    for (const auto& v : e.field_violations) out.insert(v.field);
    return out;
  }
  std::string create(const std::string& title, const std::string& request_id = "") {
    fsdyn::v1::CreateRunRequest req;
    *req.mutable_spec() = example("rig/seed_nominal");
    req.mutable_spec()->set_title(title);
    req.set_request_id(request_id);
    auto r = service_->create_run(req);
    EXPECT_TRUE(r.ok()) << r.status().message;
    return r.ok() ? r.value().id() : "";
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<ProbeStore> probe_;
  std::unique_ptr<LocalExecutor> executor_;
  std::unique_ptr<RunService> service_;
};

// Part 3: a NaN and a range error come back together (main named only the NaN: the kind's validation was
// skipped once anything was found), and the NaN field is named once.
TEST_F(DefectsTest, ANanAndARangeErrorAreBothNamed) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = example("rig/seed_nominal");
  req.mutable_spec()->mutable_rig()->mutable_spin()->set_rate(std::nan(""));
  req.mutable_spec()->mutable_rig()->mutable_upper()->set_mass(-1);
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kInvalidArgument);
  const auto fields = fields_of(r.status());
  EXPECT_TRUE(fields.count("rig.spin.rate")) << r.status().message;
  EXPECT_TRUE(fields.count("rig.upper.mass")) << r.status().message;
  EXPECT_EQ(std::count_if(r.status().field_violations.begin(), r.status().field_violations.end(),
                          [](const FieldViolation& v) { return v.field == "rig.spin.rate"; }),
            1);
}

// Part 3: free text is bounded, each field named (main stored a 10 MB title and sent it in every ListRuns).
TEST_F(DefectsTest, OversizedTextFieldsAreRefusedByName) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = example("rig/seed_nominal");
  req.mutable_spec()->set_title(std::string(10 << 20, 't'));
  req.set_request_id(std::string(1000, 'r'));
  for (int i = 0; i < 65; ++i) {
    char key[8];
    std::snprintf(key, sizeof key, "k%d", i);  // (std::to_string here trips GCC 12's -Wrestrict false positive)
    (*req.mutable_labels())[key].assign(1, 'v');
  }
  (*req.mutable_labels())["big"] = std::string(300, 'v');
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  const auto fields = fields_of(r.status());
  for (const char* f : {"title", "request_id", "labels", "labels[big]"}) EXPECT_TRUE(fields.count(f)) << f << ": " << r.status().message;
  EXPECT_LT(r.status().message.size(), 2000u);  // the answer does not echo the text

  fsdyn::v1::ListRunsRequest list;
  list.set_filter(std::string(5000, 'x'));
  list.set_page_token(std::string(1000, 'p'));
  auto l = service_->list_runs(list);
  ASSERT_FALSE(l.ok());
  EXPECT_TRUE(fields_of(l.status()).count("filter"));
  EXPECT_TRUE(fields_of(l.status()).count("page_token"));
}

// Part 3: a retry with the same request_id and another payload is an error naming request_id (main answered
// the old run, exit 0); a true retry still gets the first run.
TEST_F(DefectsTest, ARequestIdReusedWithAnotherSpecIsRefused) {
  const std::string first = create("one", "req-1");
  EXPECT_EQ(create("one", "req-1"), first);  // the same request again: the same run
  fsdyn::v1::CreateRunRequest other;
  *other.mutable_spec() = example("rig/seed_nominal");
  other.mutable_spec()->set_title("two");
  other.set_request_id("req-1");
  auto r = service_->create_run(other);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kInvalidArgument);
  EXPECT_EQ(r.status().reason, "REQUEST_ID_REUSED");
  EXPECT_TRUE(fields_of(r.status()).count("request_id"));
  EXPECT_NE(r.status().message.find(first), std::string::npos);
  // Labels and priority are part of the request too.
  fsdyn::v1::CreateRunRequest relabelled;
  *relabelled.mutable_spec() = example("rig/seed_nominal");
  relabelled.mutable_spec()->set_title("one");
  relabelled.set_request_id("req-1");
  relabelled.set_priority(5);
  EXPECT_FALSE(service_->create_run(relabelled).ok());
}

// Part 6: request ids expire after the retention (main kept them forever): the same id then makes a new run.
TEST_F(DefectsTest, RequestIdsExpireAfterTheRetention) {
  ServerLimits limits;
  limits.request_id_retention = std::chrono::milliseconds(100);
  open_service(limits);
  const std::string first = create("one", "req-x");
  EXPECT_EQ(create("one", "req-x"), first);  // within the retention: a retry
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const std::string later = create("other", "req-x");  // prunes, then creates afresh
  EXPECT_FALSE(later.empty());
  EXPECT_NE(later, first);
  auto old = store_->get_run(first);
  ASSERT_TRUE(old);
  EXPECT_TRUE(old->request_id.empty());  // the run stays; only its request id is forgotten
}

// Part 6: keyset pages stay right when a run of an earlier page is deleted (an offset skipped one run), and
// a page costs one channel query (main queried channels once per run).
TEST_F(DefectsTest, KeysetPagesNeitherSkipNorRepeatAndQueryChannelsOnce) {
  std::vector<std::string> ids;
  for (int i = 0; i < 7; ++i) {
    ids.push_back(create("run " + std::to_string(i)));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // distinct create times (order is by time, id)
  }
  fsdyn::v1::ListRunsRequest req;
  req.set_page_size(3);
  probe_->channels_calls = 0;
  auto page1 = service_->list_runs(req);
  ASSERT_TRUE(page1.ok());
  ASSERT_EQ(page1.value().runs_size(), 3);
  EXPECT_EQ(probe_->channels_calls.load(), 0);
  EXPECT_EQ(probe_->channels_of_calls.load(), 1);
  EXPECT_EQ(page1.value().runs(0).id(), ids[6]);  // newest first
  // Delete the newest run, which page 1 already showed.
  fsdyn::v1::DeleteRunRequest del;
  del.set_id(ids[6]);
  ASSERT_TRUE(service_->delete_run(del).ok());
  std::vector<std::string> seen;
  for (const auto& r : page1.value().runs()) seen.push_back(r.id());
  std::string token = page1.value().next_page_token();
  while (!token.empty()) {
    req.set_page_token(token);
    auto page = service_->list_runs(req);
    ASSERT_TRUE(page.ok()) << page.status().message;
    for (const auto& r : page.value().runs()) seen.push_back(r.id());
    token = page.value().next_page_token();
  }
  const std::vector<std::string> expected(ids.rbegin(), ids.rend());  // all 7, newest first, each once
  EXPECT_EQ(seen, expected);
}

// Part 4: a fault reading a run is INTERNAL on every call that reads one, never NOT_FOUND (main answered
// "run not found" for an SQL error).
TEST_F(DefectsTest, AStorageFaultIsInternalNotNotFound) {
  const std::string id = create("fault");
  probe_->fail_get_run = true;
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  EXPECT_EQ(service_->get_run(g).status().code, Status::Code::kInternal);
  fsdyn::v1::WaitRunRequest w;
  w.set_id(id);
  EXPECT_EQ(service_->wait_run(w, std::chrono::steady_clock::now()).status().code, Status::Code::kInternal);
  fsdyn::v1::ReadTimeHistoryRequest h;
  h.set_id(id);
  EXPECT_EQ(service_->read_time_history(h).status().code, Status::Code::kInternal);
  fsdyn::v1::ListRunArtifactsRequest la;
  la.set_id(id);
  EXPECT_EQ(service_->list_run_artifacts(la).status().code, Status::Code::kInternal);
  fsdyn::v1::ReadRunArtifactRequest ra;
  ra.set_id(id);
  ra.set_name("x.vti");
  EXPECT_EQ(service_->read_run_artifact(ra).status().code, Status::Code::kInternal);
  fsdyn::v1::CancelRunRequest c;
  c.set_id(id);
  auto cancelled = service_->cancel_run(c);
  EXPECT_NE(cancelled.ok() ? Status::Code::kOk : cancelled.status().code, Status::Code::kNotFound);
  fsdyn::v1::StreamRunResultsRequest s;
  s.set_id(id);
  auto err = service_->stream_results(s, [](const fsdyn::v1::ResultChunk&) { return true; }, [] { return false; });
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code, Status::Code::kInternal);
  probe_->fail_get_run = false;
  EXPECT_TRUE(service_->get_run(g).ok());
}

// Part 5: cancelling an ended run. Decided (docs/api.md "CancelRun"): SUCCEEDED and FAILED runs answer
// FAILED_PRECONDITION; a CANCELLED (or CANCELLING) run answers OK with the run as it is, so that a retried
// cancel is safe.
TEST_F(DefectsTest, CancelOfAnEndedRunFollowsTheDocumentedRule) {
  const std::string done = create("done");
  executor_->start();
  fsdyn::v1::WaitRunRequest w;
  w.set_id(done);
  w.mutable_timeout()->set_seconds(60);
  auto finished = service_->wait_run(w, std::chrono::steady_clock::time_point::max());
  ASSERT_TRUE(finished.ok());
  ASSERT_EQ(finished.value().state(), fsdyn::v1::Run::SUCCEEDED);
  fsdyn::v1::CancelRunRequest c;
  c.set_id(done);
  auto r = service_->cancel_run(c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kFailedPrecondition);
  EXPECT_EQ(r.status().reason, "RUN_ALREADY_ENDED");
}

// Part 5: a US-units spec is told the value it wrote (main quoted the SI value: "got -0.3048").
TEST_F(DefectsTest, AUsUnitsViolationQuotesTheValueAsWritten) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = example("rig/seed_nominal");
  ASSERT_EQ(req.spec().rig().units(), fsdyn::v1::RigSpec::US);
  req.mutable_spec()->mutable_rig()->mutable_pendulum()->set_length(-1);  // ft
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  std::string description;
  for (const auto& v : r.status().field_violations)
    if (v.field == "rig.pendulum.length") description = v.description;
  EXPECT_NE(description.find("got -1 as written"), std::string::npos) << description;
  EXPECT_NE(description.find("-0.3048 in SI"), std::string::npos) << description;  // 1 ft = 0.3048 m exactly
}

// Part 3: a NUL in an artifact name is refused naming the field (main opened "slosh.pvd" for
// "slosh.pvd\0.txt": the OS reads a name up to its NUL).
TEST_F(DefectsTest, ArtifactNamesWithControlCharactersAreRefused) {
  const std::string id = create("artifacts");
  const std::string dir = executor_->artifact_dir(id);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/slosh.pvd") << "<VTKFile/>";
  fsdyn::v1::ReadRunArtifactRequest ra;
  ra.set_id(id);
  ra.set_name("slosh.pvd");
  ASSERT_TRUE(service_->read_run_artifact(ra).ok());
  ra.set_name(std::string("slosh.pvd\0.txt", 14));
  auto r = service_->read_run_artifact(ra);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kInvalidArgument);
  EXPECT_EQ(r.status().field_violations.at(0).field, "name");
  ra.set_name("a\tb");
  EXPECT_FALSE(service_->read_run_artifact(ra).ok());
}

// Records every progress report of a run.
class ProgressLog final : public SolverContext {
 public:
  std::vector<double> sim_times, fractions;
  std::vector<int64_t> steps;
  void declare_channels(std::vector<ChannelInfo>) override {}
  void record(double, std::span<const double>) override {}
  void set_summary(SummaryValue) override {}
  bool stop_requested() const override { return false; }
  void report_progress(double sim_time, double fraction, int64_t step) override {
    sim_times.push_back(sim_time);
    fractions.push_back(fraction);
    steps.push_back(step);
  }
  std::string artifact_dir() const override { return {}; }
  void log(std::string_view) override {}
};

// Part 6: a sweep reports points done as the step and fraction, and no simulated time (main reported the
// point count as sim_time, during the run and as the outcome's time, so a finished sweep read "t=40 s").
TEST(SweepProgress, ReportsPointsDoneNotSimulatedTime) {
  const fsdyn::v1::RunSpec spec = DefectsTest::example("rig/sweep_s3_iyy");
  const jobs::JobKind* kind = jobs::find_job_kind(fsdyn::v1::RunSpec::kSweep);
  if (!kind) GTEST_SKIP() << "no sweep kind in this build";
  ProgressLog log;
  const SolverOutcome out = kind->run(spec, log);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  EXPECT_EQ(out.time, 0.0);  // the executor stores an outcome's time as the run's final sim_time
  ASSERT_FALSE(log.fractions.empty());
  for (double t : log.sim_times) EXPECT_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(log.fractions.back(), 1.0);
  int64_t points = 1;
  for (const auto& a : spec.sweep().axes()) points *= a.count();
  EXPECT_EQ(log.steps.back(), points);
}

}  // namespace
}  // namespace fsdyn::server
