// Plain HTTP/JSON requests (cpp-httplib client) against a real fsdynd's gateway: every route of the contract,
// SSE with Last-Event-ID, NDJSON, error JSON with the matching HTTP status, and the OpenAPI document.
// References: the route list and error shape of the gateway contract (docs/cli.md "HTTP"; AIP-193 JSON
// error form; W3C server-sent events, "Last-Event-ID"), and the same data over gRPC for numbers.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/integration/harness.h"

namespace fsdyn::integration {
namespace {

using nlohmann::json;

class HttpTest : public SharedServerSuite {
 protected:
  void SetUp() override {
    SharedServerSuite::SetUp();
    if (IsSkipped()) return;
    if (h_->server().http_port() <= 0) GTEST_SKIP() << "HTTP gateway is off";
    http_ = std::make_unique<httplib::Client>("127.0.0.1", h_->server().http_port());
    http_->set_read_timeout(60, 0);
  }

  json post_json(const std::string& path, const json& body, int expect_status = 200) {
    auto res = http_->Post(path.c_str(), body.dump(), "application/json");
    EXPECT_TRUE(res) << path;
    if (!res) return {};
    EXPECT_EQ(res->status, expect_status) << path << ": " << res->body;
    return json::parse(res->body, nullptr, false);
  }
  json get_json(const std::string& path, int expect_status = 200) {
    auto res = http_->Get(path.c_str());
    EXPECT_TRUE(res) << path;
    if (!res) return {};
    EXPECT_EQ(res->status, expect_status) << path << ": " << res->body;
    return json::parse(res->body, nullptr, false);
  }
  // A finished run created over HTTP, shared by the read-only tests.
  json finished_run() {
    static json run;
    if (run.is_null()) {
      json created = post_json("/v1/runs", {{"example", ex().name()}, {"labels", {{"via", "http"}}}});
      run = post_json("/v1/runs/" + created["id"].get<std::string>() + ":wait", {{"timeout", "60s"}});
    }
    return run;
  }

  std::unique_ptr<httplib::Client> http_;
};

#define REQUIRE_RIG() \
  if (!have_rig()) GTEST_SKIP() << "no rig example on this server: rig kind not built yet"

// The AIP-193 JSON error body: {"error": {"code", "status", "message", "details"}} with the HTTP status.
void expect_error(const json& body, int http_status, const std::string& status) {
  ASSERT_TRUE(body.contains("error")) << body.dump();
  EXPECT_EQ(body["error"]["code"], http_status);
  EXPECT_EQ(body["error"]["status"], status);
  EXPECT_TRUE(body["error"]["message"].is_string());
}

std::vector<json> field_violations(const json& body) {
  std::vector<json> out;
  for (const auto& d : body["error"].value("details", json::array()))
    if (d.value("@type", "") == "type.googleapis.com/google.rpc.BadRequest")
      for (const auto& v : d.value("fieldViolations", json::array())) out.push_back(v);
  return out;
}

TEST_F(HttpTest, HealthzAndOpenApi) {
  auto res = http_->Get("/healthz");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  const json doc = get_json("/v1/openapi.json");
  ASSERT_TRUE(doc.is_object()) << "openapi.json does not parse";
  EXPECT_TRUE(doc.contains("openapi"));
  for (const char* path : {"/v1/runs", "/v1/runs/{id}", "/v1/examples"})
    EXPECT_TRUE(doc["paths"].contains(path)) << path;
}

TEST_F(HttpTest, ExamplesList) {
  const json body = get_json("/v1/examples");
  ASSERT_TRUE(body.is_object());
  for (const auto& e : body.value("examples", json::array())) {
    EXPECT_TRUE(e.contains("name"));
    EXPECT_TRUE(e["spec"].contains(e["kind"].get<std::string>()));
  }
}

TEST_F(HttpTest, CreateGetWaitInLowerCamelCase) {
  REQUIRE_RIG();
  const json run = finished_run();
  EXPECT_EQ(run["state"], "SUCCEEDED");
  const std::string id = run["id"];
  const json got = get_json("/v1/runs/" + id);
  EXPECT_EQ(got["id"], id);
  EXPECT_TRUE(got.contains("createTime"));
  EXPECT_TRUE(got.contains("lastSeq"));
  EXPECT_FALSE(got.contains("create_time"));
  EXPECT_EQ(got["labels"]["via"], "http");
}

TEST_F(HttpTest, RequestsAcceptProtoNamesAndRequestIdIsIdempotent) {
  REQUIRE_RIG();
  const json body = {{"example", ex().name()}, {"request_id", "7d1e3c52-8b0a-4f6e-a2c4-5e9f8d7b6a10"},
                     {"labels", {{"idem", "http"}}}};
  const json a = post_json("/v1/runs", body);
  const json b = post_json("/v1/runs", body);
  EXPECT_EQ(a["id"], b["id"]);
  const json camel = post_json("/v1/runs", {{"example", ex().name()}, {"validateOnly", true}});
  EXPECT_EQ(camel["kind"], "rig");
  post_json("/v1/runs/" + a["id"].get<std::string>() + ":wait", {{"timeout", "60s"}});
}

TEST_F(HttpTest, ListWithFilterAndPages) {
  REQUIRE_RIG();
  for (int i = 0; i < 3; ++i) post_json("/v1/runs", {{"example", ex().name()}, {"labels", {{"pager", "http"}}}});
  const std::string filter = httplib::detail::encode_query_param("labels.pager = \"http\"");
  json page = get_json("/v1/runs?filter=" + filter + "&page_size=2");
  ASSERT_EQ(page["runs"].size(), 2u);
  EXPECT_EQ(page["totalSize"], 3);
  ASSERT_TRUE(page.contains("nextPageToken"));
  const std::string token = page["nextPageToken"];
  json next = get_json("/v1/runs?filter=" + filter + "&page_size=2&page_token=" + httplib::detail::encode_query_param(token));
  EXPECT_EQ(next["runs"].size(), 1u);
  EXPECT_NE(next["runs"][0]["id"], page["runs"][0]["id"]);
  EXPECT_NE(next["runs"][0]["id"], page["runs"][1]["id"]);
  expect_error(get_json("/v1/runs?page_size=-1", 400), 400, "INVALID_ARGUMENT");
}

TEST_F(HttpTest, HistoryJsonAndCsvAgree) {
  REQUIRE_RIG();
  const json run = finished_run();
  const std::string id = run["id"];
  const std::string ch = run["channels"][0]["name"];
  const json hist = get_json("/v1/runs/" + id + "/history?channels=" + ch + "&format=json");
  ASSERT_EQ(hist["series"].size(), 1u);
  const auto& values = hist["series"][0]["values"];
  ASSERT_GT(values.size(), 1u);
  EXPECT_EQ(values.size(), run["channels"][0]["samples"].is_string()
                               ? std::stoul(run["channels"][0]["samples"].get<std::string>())
                               : run["channels"][0]["samples"].get<size_t>());

  auto res = http_->Get(("/v1/runs/" + id + "/history?channels=" + ch + "&format=csv").c_str());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  std::istringstream in(res->body);
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find(ch), std::string::npos) << line;
  size_t rows = 0;
  while (std::getline(in, line))
    if (!line.empty()) ++rows;
  EXPECT_EQ(rows, values.size());

  const json dec = get_json("/v1/runs/" + id + "/history?channels=" + ch + "&max_points=8");
  EXPECT_LE(dec["series"][0]["values"].size(), 8u);
  EXPECT_EQ(dec["series"][0]["decimated"], true);
}

TEST_F(HttpTest, NdjsonStreamEndsWithTerminalRun) {
  REQUIRE_RIG();
  const json run = finished_run();
  auto res = http_->Get(("/v1/runs/" + run["id"].get<std::string>() + "/results:stream?format=ndjson").c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  std::istringstream in(res->body);
  std::string line;
  std::vector<json> msgs;
  while (std::getline(in, line))
    if (!line.empty()) msgs.push_back(json::parse(line));
  ASSERT_GE(msgs.size(), 2u);
  for (const auto& m : msgs) ASSERT_TRUE(m.contains("result")) << m.dump();
  EXPECT_EQ(msgs.back()["result"]["run"]["state"], "SUCCEEDED");
  size_t samples = 0;
  for (const auto& m : msgs) samples += m["result"].value("values", json::array()).size();
  size_t expected = 0;
  for (const auto& c : run["channels"])
    expected += c["samples"].is_string() ? std::stoul(c["samples"].get<std::string>()) : c["samples"].get<size_t>();
  EXPECT_EQ(samples, expected);
}

// A data message names its channel; heartbeats and the terminal message have none (or "").
bool is_data(const json& msg) { return !msg.value("channel", std::string()).empty(); }

// Parses an SSE body into (id, data) events.
std::vector<std::pair<long long, json>> parse_sse(const std::string& body) {
  std::vector<std::pair<long long, json>> events;
  std::istringstream in(body);
  std::string line, data;
  long long id = -1;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("id:", 0) == 0) id = std::stoll(line.substr(3));
    if (line.rfind("data:", 0) == 0) data += line.substr(line[5] == ' ' ? 6 : 5);
    if (line.empty() && !data.empty()) {
      events.emplace_back(id, json::parse(data));
      data.clear();
      id = -1;
    }
  }
  if (!data.empty()) events.emplace_back(id, json::parse(data));
  return events;
}

TEST_F(HttpTest, SseResumesFromLastEventId) {
  REQUIRE_RIG();
  const json run = finished_run();
  const std::string path = "/v1/runs/" + run["id"].get<std::string>() + "/results:stream?format=sse";
  auto res = http_->Get(path.c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_NE(res->get_header_value("Content-Type").find("text/event-stream"), std::string::npos);
  const auto all = parse_sse(res->body);
  std::vector<long long> data_ids;
  for (const auto& [id, msg] : all)
    if (is_data(msg)) data_ids.push_back(id);
  ASSERT_GE(data_ids.size(), 2u);
  for (size_t i = 1; i < data_ids.size(); ++i) EXPECT_GT(data_ids[i], data_ids[i - 1]);
  EXPECT_TRUE(all.back().second.contains("run"));

  const long long mid = data_ids[data_ids.size() / 2];
  auto resumed = http_->Get(path.c_str(), {{"Last-Event-ID", std::to_string(mid)}});
  ASSERT_TRUE(resumed);
  std::vector<long long> rest;
  for (const auto& [id, msg] : parse_sse(resumed->body))
    if (is_data(msg)) rest.push_back(id);
  EXPECT_EQ(rest, std::vector<long long>(std::upper_bound(data_ids.begin(), data_ids.end(), mid), data_ids.end()));

  auto by_query = http_->Get((path + "&after_seq=" + std::to_string(mid)).c_str());
  ASSERT_TRUE(by_query);
  size_t n = 0;
  for (const auto& [id, msg] : parse_sse(by_query->body)) n += is_data(msg) ? 1 : 0;
  EXPECT_EQ(n, rest.size());
}

TEST_F(HttpTest, ErrorsAreJsonWithMatchingStatus) {
  // Malformed JSON body.
  auto res = http_->Post("/v1/runs", "{\"example\": ", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  expect_error(json::parse(res->body), 400, "INVALID_ARGUMENT");

  // Unknown field: named.
  const json unknown = post_json("/v1/runs", {{"spec", {{"bogus", 1}}}}, 400);
  expect_error(unknown, 400, "INVALID_ARGUMENT");
  EXPECT_NE(unknown.dump().find("bogus"), std::string::npos) << unknown.dump();

  // Unknown run: 404.
  expect_error(get_json("/v1/runs/no-such-run", 404), 404, "NOT_FOUND");

  // Invalid values: 400 with every field violation.
  REQUIRE_RIG();
  std::string spec_json;
  google::protobuf::util::JsonPrintOptions o;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(Harness::stretched(ex().spec(), -1), &spec_json, o).ok());
  const json bad = post_json("/v1/runs", {{"spec", json::parse(spec_json)}}, 400);
  expect_error(bad, 400, "INVALID_ARGUMENT");
  const auto violations = field_violations(bad);
  ASSERT_FALSE(violations.empty()) << bad.dump();
  for (const auto& v : violations) EXPECT_EQ(v["field"].get<std::string>().rfind("rig.", 0), 0u) << v.dump();
}

TEST_F(HttpTest, CancelAndDelete) {
  REQUIRE_RIG();
  std::string spec_json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(h_->long_spec(ex(), 30), &spec_json).ok());
  const json created = post_json("/v1/runs", {{"spec", json::parse(spec_json)}});
  const std::string id = created["id"];
  h_->wait_state(id, fsdyn::v1::Run::RUNNING);
  const json cancelled = post_json("/v1/runs/" + id + ":cancel", json::object());
  EXPECT_TRUE(cancelled["state"] == "CANCELLING" || cancelled["state"] == "CANCELLED") << cancelled.dump();
  const json done = post_json("/v1/runs/" + id + ":wait", {{"timeout", "10s"}});
  EXPECT_EQ(done["state"], "CANCELLED");
  auto del = http_->Delete(("/v1/runs/" + id).c_str());
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 200);
  expect_error(get_json("/v1/runs/" + id, 404), 404, "NOT_FOUND");
}

TEST_F(HttpTest, RigStability) {
  REQUIRE_RIG();
  std::string rig_json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(ex().spec().rig(), &rig_json).ok());
  const json report = post_json("/v1/rig:stability", {{"rig", json::parse(rig_json)}});
  EXPECT_TRUE(report.is_object());
}

TEST(HttpTokenTest, MissingTokenIs401) {
  Harness h({"--token", "sesame"});
  if (!h.start()) return;
  httplib::Client c("127.0.0.1", h.server().http_port());
  auto no = c.Get("/v1/runs");
  ASSERT_TRUE(no);
  EXPECT_EQ(no->status, 401);
  expect_error(json::parse(no->body), 401, "UNAUTHENTICATED");
  auto yes = c.Get("/v1/runs", {{"Authorization", "Bearer sesame"}});
  ASSERT_TRUE(yes);
  EXPECT_EQ(yes->status, 200);
}

}  // namespace
}  // namespace fsdyn::integration
