// RunService end to end in-process: a real SQLite store, a real worker pool and the real rig solver.
// Checks the contracts of docs/api.md: idempotent create, validate_only, every violation at once, limits,
// wait, stream resume by after_seq with a terminal last message, decimated history, cancel and paging.
#include "server/run_service.h"
#include "server/status_mapping.h"

#include <filesystem>
#include <fstream>
#include <set>

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "examples/embedded_examples.h"

namespace fsdyn::server {
namespace {

class RunServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fsdyn_rs_" + std::to_string(::getpid()) + "_" +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    storage::Status st;
    store_ = storage::Store::open((dir_ / "runs.db").string(), storage::StoreOptions{}, &st);
    ASSERT_TRUE(store_) << st.message;
    ExecutorOptions eo;
    eo.workers = 1;
    eo.artifact_root = (dir_ / "artifacts").string();
    executor_ = std::make_unique<LocalExecutor>(*store_, eo);
    service_ = std::make_unique<RunService>(*store_, *executor_, limits_);
  }
  void TearDown() override {
    executor_->shutdown();
    store_->close();
    std::filesystem::remove_all(dir_);
  }
  fsdyn::v1::RunSpec example(const std::string& name) {
    for (const auto& e : examples::embedded_examples())
      if (e.name == name) {
        fsdyn::v1::RunSpec spec;
        EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(std::string(e.json), &spec).ok());
        return spec;
      }
    ADD_FAILURE() << "no example " << name;
    return {};
  }
  fsdyn::v1::Run wait(const std::string& id) {
    fsdyn::v1::WaitRunRequest w;
    w.set_id(id);
    w.mutable_timeout()->set_seconds(60);
    auto r = service_->wait_run(w, std::chrono::steady_clock::time_point::max());
    EXPECT_TRUE(r.ok());
    return r.value();
  }

  std::filesystem::path dir_;
  ServerLimits limits_;
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<LocalExecutor> executor_;
  std::unique_ptr<RunService> service_;
};

TEST_F(RunServiceTest, MissingKindIsOneViolationNamedSpec) {
  fsdyn::v1::CreateRunRequest req;
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kInvalidArgument);
  ASSERT_EQ(r.status().field_violations.size(), 1u);
  EXPECT_EQ(r.status().field_violations[0].field, "spec");
}

TEST_F(RunServiceTest, UnknownExampleNamesTheField) {
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/no_such_case");
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().field_violations.at(0).field, "example");
}

#ifdef FSDYN_HAVE_RIG
TEST_F(RunServiceTest, NonFiniteNumbersAndBadLabelsAllReportedAtOnce) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = example("rig/seed_nominal");
  req.mutable_spec()->mutable_rig()->set_end_time(std::numeric_limits<double>::quiet_NaN());
  (*req.mutable_labels())["Bad Key"] = "x";
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  std::set<std::string> fields;
  for (const auto& v : r.status().field_violations) fields.insert(v.field);
  EXPECT_TRUE(fields.count("rig.end_time")) << r.status().message;
  EXPECT_TRUE(fields.count("labels[Bad Key]")) << r.status().message;
}

TEST_F(RunServiceTest, ValidateOnlyStoresNothing) {
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  req.set_validate_only(true);
  auto r = service_->create_run(req);
  ASSERT_TRUE(r.ok()) << r.status().message;
  EXPECT_TRUE(r.value().id().empty());
  EXPECT_EQ(service_->list_runs({}).value().total_size(), 0);
}

TEST_F(RunServiceTest, RequestIdMakesCreateIdempotent) {
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  req.set_request_id("6f1c2d3e-0000-4000-8000-000000000001");
  auto a = service_->create_run(req);
  auto b = service_->create_run(req);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().id(), b.value().id());
  EXPECT_EQ(service_->list_runs({}).value().total_size(), 1);
}

TEST_F(RunServiceTest, SizeLimitIsResourceExhaustedNamingTheLimit) {
  limits_.max_samples = 10;
  service_ = std::make_unique<RunService>(*store_, *executor_, limits_);
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  auto r = service_->create_run(req);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code, Status::Code::kResourceExhausted);
  EXPECT_EQ(r.status().quota_subject, "max_samples");
  EXPECT_EQ(http_status_of(r.status()), 413);
}

TEST_F(RunServiceTest, RunCompletesAndStreamsEverySampleOnceWithResume) {
  executor_->start();
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  auto created = service_->create_run(req);
  ASSERT_TRUE(created.ok()) << created.status().message;
  const std::string id = created.value().id();

  // Stream from the start while the run goes: collect data chunks until the terminal message.
  std::vector<fsdyn::v1::ResultChunk> chunks;
  fsdyn::v1::Run last;
  fsdyn::v1::StreamRunResultsRequest sreq;
  sreq.set_id(id);
  auto err = service_->stream_results(
      sreq,
      [&](const fsdyn::v1::ResultChunk& c) {
        if (c.has_run()) last = c.run();
        else if (!c.channel().empty()) chunks.push_back(c);
        return true;
      },
      [] { return false; });
  ASSERT_FALSE(err);
  ASSERT_EQ(last.state(), fsdyn::v1::Run::SUCCEEDED) << last.error().message();
  ASSERT_FALSE(chunks.empty());
  int64_t samples = 0;
  for (size_t i = 1; i < chunks.size(); ++i) EXPECT_GT(chunks[i].seq(), chunks[i - 1].seq());
  for (const auto& c : chunks) samples += c.values_size();
  int64_t stored = 0;
  for (const auto& ch : last.channels()) stored += ch.samples();
  EXPECT_EQ(samples, stored);  // every stored sample streamed exactly once

  // Resume after the middle chunk: exactly the remaining chunks come again.
  const size_t mid = chunks.size() / 2;
  sreq.set_after_seq(chunks[mid].seq());
  size_t resumed = 0;
  service_->stream_results(sreq, [&](const fsdyn::v1::ResultChunk& c) { resumed += !c.channel().empty(); return true; },
                           [] { return false; });
  EXPECT_EQ(resumed, chunks.size() - mid - 1);

  // The history of one channel, whole and decimated.
  fsdyn::v1::ReadTimeHistoryRequest h;
  h.set_id(id);
  h.add_channels(last.channels(0).name());
  auto whole = service_->read_time_history(h);
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole.value().series(0).t_size(), last.channels(0).samples());
  h.set_max_points(20);
  auto small = service_->read_time_history(h);
  ASSERT_TRUE(small.ok());
  EXPECT_LE(small.value().series(0).t_size(), 20);
  EXPECT_TRUE(small.value().series(0).decimated());
  h.clear_channels();
  h.add_channels("no_such_channel");
  auto bad = service_->read_time_history(h);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().field_violations.at(0).field, "channels[0]");
}

TEST_F(RunServiceTest, CancelOfQueuedRunEndsItIdempotentlyAndDeleteRemovesIt) {
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  auto created = service_->create_run(req);  // executor not started: stays QUEUED
  ASSERT_TRUE(created.ok());
  fsdyn::v1::CancelRunRequest c;
  c.set_id("runs/" + created.value().id());
  auto r = service_->cancel_run(c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().state(), fsdyn::v1::Run::CANCELLED);
  auto again = service_->cancel_run(c);  // idempotent on CANCELLED
  EXPECT_TRUE(again.ok());
  fsdyn::v1::DeleteRunRequest d;
  d.set_id(created.value().id());
  EXPECT_TRUE(service_->delete_run(d).ok());
  fsdyn::v1::GetRunRequest g;
  g.set_id(created.value().id());
  EXPECT_EQ(service_->get_run(g).status().code, Status::Code::kNotFound);
}

TEST_F(RunServiceTest, PagesCoverEveryRunOnceAndTokensAreBound) {
  for (int i = 0; i < 7; ++i) {
    fsdyn::v1::CreateRunRequest req;
    req.set_example("rig/seed_nominal");
    (*req.mutable_labels())["batch"] = i % 2 ? "odd" : "even";
    ASSERT_TRUE(service_->create_run(req).ok());
  }
  std::set<std::string> seen;
  fsdyn::v1::ListRunsRequest l;
  l.set_page_size(3);
  l.set_filter(R"(labels.batch = "even")");
  int pages = 0;
  do {
    auto page = service_->list_runs(l);
    ASSERT_TRUE(page.ok()) << page.status().message;
    for (const auto& r : page.value().runs()) EXPECT_TRUE(seen.insert(r.id()).second);
    EXPECT_EQ(page.value().total_size(), 4);
    l.set_page_token(page.value().next_page_token());
    ++pages;
  } while (!l.page_token().empty());
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_EQ(pages, 2);
  auto first = service_->list_runs([] { fsdyn::v1::ListRunsRequest r; r.set_page_size(3); return r; }());
  l.set_page_token(first.value().next_page_token());  // made for no filter
  EXPECT_FALSE(service_->list_runs(l).ok());
}

// ListRunArtifacts / ReadRunArtifact serve the files in <artifact root>/<run id> byte for byte, refuse names
// that leave the folder, and DeleteRun removes the folder with the run.
TEST_F(RunServiceTest, ArtifactsListedReadExactlyConfinedToTheRunAndDeletedWithIt) {
  fsdyn::v1::CreateRunRequest req;
  req.set_example("rig/seed_nominal");
  auto created = service_->create_run(req);
  ASSERT_TRUE(created.ok()) << created.status().message;
  const std::string id = created.value().id();
  executor_->start();
  EXPECT_EQ(wait(id).state(), fsdyn::v1::Run::SUCCEEDED);
  const auto folder = dir_ / "artifacts" / id;
  std::filesystem::create_directories(folder / "sub");
  const std::string bytes("<VTKFile>\0\xff binary-safe</VTKFile>", 34);
  { std::ofstream(folder / "fields_0001.vti", std::ios::binary) << bytes; }
  { std::ofstream(folder / "fields.pvd") << "<Collection/>"; }
  std::ofstream(dir_ / "secret.txt") << "outside";

  fsdyn::v1::ListRunArtifactsRequest l;
  l.set_id("runs/" + id);
  auto list = service_->list_run_artifacts(l);
  ASSERT_TRUE(list.ok()) << list.status().message;
  ASSERT_EQ(list.value().artifacts_size(), 2);  // files only, by name: the sub-folder is not one
  EXPECT_EQ(list.value().artifacts(0).name(), "fields.pvd");
  EXPECT_EQ(list.value().artifacts(1).name(), "fields_0001.vti");
  EXPECT_EQ(list.value().artifacts(1).size_bytes(), 34);

  fsdyn::v1::ReadRunArtifactRequest r;
  r.set_id(id);
  r.set_name("fields_0001.vti");
  auto file = service_->read_run_artifact(r);
  ASSERT_TRUE(file.ok()) << file.status().message;
  EXPECT_EQ(file.value().content(), bytes);
  for (const char* bad : {"../secret.txt", "..", "sub/x", "", "sub"}) {
    r.set_name(bad);
    auto refused = service_->read_run_artifact(r);
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_EQ(refused.status().code, Status::Code::kInvalidArgument) << bad;
    EXPECT_EQ(refused.status().field_violations.at(0).field, "name") << bad;
  }
  r.set_name("absent.vti");
  EXPECT_EQ(service_->read_run_artifact(r).status().code, Status::Code::kNotFound);
  l.set_id("no-such-run");
  EXPECT_EQ(service_->list_run_artifacts(l).status().code, Status::Code::kNotFound);

  fsdyn::v1::DeleteRunRequest d;
  d.set_id(id);
  ASSERT_TRUE(service_->delete_run(d).ok());
  EXPECT_FALSE(std::filesystem::exists(folder));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "secret.txt"));
}
#endif

}  // namespace
}  // namespace fsdyn::server
