// The real `fsdyn` binary against a real fsdynd (issue 2 item 6; docs/cli.md). Reference for each check: the
// CLI contract of docs/cli.md (exit codes 0/1/2/3, `field: description` lines) and, for numbers, the same
// data read independently over gRPC (ReadTimeHistory), which must agree exactly.
#include <fmt/format.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "client/run_format.h"
#include "tests/integration/harness.h"

namespace fsdyn::integration {
namespace {

using nlohmann::json;

class CliTest : public SharedServerSuite {
 protected:
  void SetUp() override {
    SharedServerSuite::SetUp();
    if (IsSkipped()) return;
    if (!have_rig()) GTEST_SKIP() << "no rig example on this server: rig kind not built yet";
  }

  // Runs `fsdyn --addr <server> args...`.
  CommandResult cli(std::vector<std::string> args, std::map<std::string, std::string> env = {}) {
    std::vector<std::string> argv = {fsdyn_cli_path(), "--addr", h_->server().grpc_address()};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_command(argv, env);
  }
  std::string write_file(const std::string& name, const std::string& text) {
    const std::string path = h_->dir() + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  const std::string& example_name() const { return (*ex_)->name(); }

};

json parse(const std::string& text) { return json::parse(text); }

TEST_F(CliTest, SubmitWaitThenGetJson) {
  CommandResult r = cli({"submit", "--example", example_name(), "--wait", "--label", "campaign=cli", "-o", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json run = parse(r.out);
  EXPECT_EQ(run["state"], "SUCCEEDED");
  const std::string id = run["id"];

  CommandResult g = cli({"get", id, "-o", "json"});
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const json got = parse(g.out);
  EXPECT_EQ(got["id"], id);
  EXPECT_EQ(got["kind"], "rig");
  EXPECT_EQ(got["state"], "SUCCEEDED");
  EXPECT_EQ(got["labels"]["campaign"], "cli");
  EXPECT_FALSE(got["channels"].empty());

  CommandResult t = cli({"get", "runs/" + id});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("SUCCEEDED"), std::string::npos);
}

TEST_F(CliTest, SubmitFromExampleCaseFile) {
  CommandResult show = cli({"examples", "show", example_name()});
  ASSERT_EQ(show.exit_code, 0) << show.err;
  const std::string path = write_file("from_example.json", show.out);
  CommandResult r = cli({"submit", path, "--wait"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("state:     SUCCEEDED"), std::string::npos) << r.out;

  CommandResult list = cli({"examples"});
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find(example_name()), std::string::npos);
  CommandResult json_list = cli({"examples", "list", "-o", "json"});
  ASSERT_EQ(json_list.exit_code, 0);
  EXPECT_FALSE(parse(json_list.out)["examples"].empty());
}

TEST_F(CliTest, ListFiltersByLabelKindAndState) {
  std::vector<std::string> ids;
  for (const char* label : {"pick=a", "pick=a", "pick=b"}) {
    CommandResult r = cli({"submit", "--example", example_name(), "--label", label, "--label", "suite=list"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ids.push_back(r.out.substr(0, r.out.find('\n')));
  }
  for (const auto& id : ids) h_->wait_terminal(id);

  CommandResult a = cli({"list", "--label", "pick=a", "-o", "json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const json ja = parse(a.out);
  ASSERT_EQ(ja["runs"].size(), 2u);
  for (const auto& run : ja["runs"]) EXPECT_EQ(run["labels"]["pick"], "a");

  CommandResult both = cli({"list", "--label", "suite=list", "--kind", "rig", "--state", "succeeded", "-o", "json"});
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_EQ(parse(both.out)["runs"].size(), 3u);

  CommandResult none = cli({"list", "--label", "suite=list", "--state", "FAILED", "-o", "json"});
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_EQ(parse(none.out).value("runs", json::array()).size(), 0u);

  CommandResult table = cli({"list", "--label", "pick=b"});
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_EQ(table.out.substr(0, 2), "ID");
  EXPECT_NE(table.out.find(ids[2]), std::string::npos);
  EXPECT_EQ(std::count(table.out.begin(), table.out.end(), '\n'), 2);
}

TEST_F(CliTest, HistoryCsvAndJsonMatchGrpc) {
  CommandResult r = cli({"submit", "--example", example_name(), "--wait", "-o", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json run = parse(r.out);
  const std::string id = run["id"];
  ASSERT_FALSE(run["channels"].empty());
  const std::string ch = run["channels"][0]["name"];

  // Independent read over gRPC.
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(id);
  req.add_channels(ch);
  fsdyn::v1::TimeHistory ref;
  auto ctx = h_->conn().context();
  ASSERT_TRUE(h_->conn().runs().ReadTimeHistory(ctx.get(), req, &ref).ok());
  ASSERT_EQ(ref.series_size(), 1);
  const auto& s = ref.series(0);
  ASSERT_GT(s.t_size(), 1);

  CommandResult csv = cli({"history", id, "--channels", ch, "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  std::istringstream in(csv.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t," + ch);
  int row = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(row, s.t_size());
    const auto comma = line.find(',');
    // 17 significant digits: exact float64 round trip.
    EXPECT_EQ(std::stod(line.substr(0, comma)), s.t(row));
    EXPECT_EQ(std::stod(line.substr(comma + 1)), s.values(row));
    ++row;
  }
  EXPECT_EQ(row, s.t_size());

  const std::string out_file = h_->dir() + "/history.json";
  CommandResult js = cli({"history", id, "--channels", ch, "--format", "json", "-o", out_file});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  std::ifstream f(out_file);
  const json hist = json::parse(f);
  ASSERT_EQ(hist["series"].size(), 1u);
  EXPECT_EQ(hist["series"][0]["values"].size(), static_cast<size_t>(s.values_size()));
  EXPECT_EQ(hist["series"][0]["values"][0].get<double>(), s.values(0));

  // Time window and decimation: every row inside [t0, t1], at most max_points rows.
  const double t0 = s.t(s.t_size() / 4), t1 = s.t(3 * s.t_size() / 4);
  CommandResult win = cli({"history", id, "--channels", ch, "--t0", fmt::format("{:.17g}", t0), "--t1",
                           fmt::format("{:.17g}", t1), "--max-points", "10"});
  ASSERT_EQ(win.exit_code, 0) << win.err;
  std::istringstream wi(win.out);
  std::getline(wi, line);
  int rows = 0;
  while (std::getline(wi, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, t0);
    EXPECT_LE(t, t1);
    ++rows;
  }
  EXPECT_GT(rows, 0);
  EXPECT_LE(rows, 10);
}

TEST_F(CliTest, CancelEndsCancelledAndWatchExitsOne) {
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = h_->long_spec(**ex_, 30);
  const fsdyn::v1::Run run = h_->create(req);
  ASSERT_FALSE(run.id().empty());
  h_->wait_state(run.id(), fsdyn::v1::Run::RUNNING, 30);
  CommandResult c = cli({"cancel", run.id()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find(run.id()), std::string::npos);
  const fsdyn::v1::Run done = h_->wait_terminal(run.id(), 30);
  EXPECT_EQ(done.state(), fsdyn::v1::Run::CANCELLED);
  CommandResult w = cli({"watch", run.id()});
  EXPECT_EQ(w.exit_code, 1) << w.err;  // a cancelled run is exit code 1
  EXPECT_NE(w.out.find("CANCELLED"), std::string::npos);
}

TEST_F(CliTest, WatchShowsProgressUntilTheEnd) {
  CommandResult sub = cli({"submit", "--example", example_name()});
  ASSERT_EQ(sub.exit_code, 0) << sub.err;
  const std::string id = sub.out.substr(0, sub.out.find('\n'));
  CommandResult w = cli({"watch", id});
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("eta"), std::string::npos) << w.err;  // the progress line (stderr is not a tty)
  EXPECT_NE(w.err.find("100.0%"), std::string::npos) << w.err;
  EXPECT_NE(w.out.find("SUCCEEDED"), std::string::npos);

  CommandResult f = cli({"submit", "--example", example_name(), "--follow", "-o", "json"});
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(parse(f.out)["state"], "SUCCEEDED");
}

TEST_F(CliTest, DeleteThenGetIsNotFound) {
  CommandResult sub = cli({"submit", "--example", example_name(), "--wait", "-o", "json"});
  ASSERT_EQ(sub.exit_code, 0) << sub.err;
  const std::string id = parse(sub.out)["id"];
  CommandResult d = cli({"delete", id});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  CommandResult g = cli({"get", id});
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.err.find("NOT_FOUND"), std::string::npos) << g.err;
}

TEST_F(CliTest, BadCaseFileNamesEveryViolation) {
  // Structural problems, found by the client before sending: exit 2, one `field: description` line each.
  const std::string bad = write_file("bad.json", R"({"rig": {"bogus_field": 1}, "titel": "x", "title": 3})");
  CommandResult r = cli({"submit", bad});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rig.bogus_field: unknown field"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("titel: unknown field"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("title: must be a string"), std::string::npos) << r.err;

  CommandResult broken = cli({"submit", write_file("broken.json", "{\"rig\": ")});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("malformed JSON"), std::string::npos);

  // Range problems, found by the server: exit 2 and the server's violations, each on its own line.
  fsdyn::v1::RunSpec negative = Harness::stretched((*ex_)->spec(), -1);
  std::string text;
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(negative, &text, o).ok());
  CommandResult srv = cli({"submit", write_file("negative.json", text)});
  EXPECT_EQ(srv.exit_code, 2) << srv.err;
  EXPECT_NE(srv.err.find("INVALID_ARGUMENT"), std::string::npos) << srv.err;
  EXPECT_NE(srv.err.find("\nrig."), std::string::npos) << srv.err;
}

TEST_F(CliTest, UsageErrorsAreExitTwo) {
  EXPECT_EQ(cli({"submit"}).exit_code, 2);
  EXPECT_EQ(cli({"list", "--state", "bogus"}).exit_code, 2);
  EXPECT_EQ(cli({"list", "--label", "novalue"}).exit_code, 2);
  EXPECT_EQ(cli({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(cli({"history", "x"}).exit_code, 2);  // --channels is required
  EXPECT_EQ(cli({"--help"}).exit_code, 0);
}

TEST_F(CliTest, UnreachableServerIsExitThreeAndEnvAddressWorks) {
  CommandResult r = run_command({fsdyn_cli_path(), "--addr", "127.0.0.1:1", "list"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  CommandResult e = run_command({fsdyn_cli_path(), "list"}, {{"FSDYN_ADDR", h_->server().grpc_address()}});
  EXPECT_EQ(e.exit_code, 0) << e.err;
}

TEST_F(CliTest, RigStability) {
  CommandResult r = cli({"rig", "stability", "--example", example_name(), "-o", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(parse(r.out).is_object());
  EXPECT_EQ(cli({"rig", "stability"}).exit_code, 2);
}

// A server started with --token refuses calls without it (UNAUTHENTICATED: exit 2) and takes FSDYN_TOKEN.
TEST(CliTokenTest, TokenFromFlagOrEnvironment) {
  Harness h({"--token", "sesame"});
  if (!h.start()) return;
  const std::string addr = h.server().grpc_address();
  CommandResult no = run_command({fsdyn_cli_path(), "--addr", addr, "list"});
  EXPECT_EQ(no.exit_code, 2);
  EXPECT_NE(no.err.find("UNAUTHENTICATED"), std::string::npos) << no.err;
  EXPECT_EQ(run_command({fsdyn_cli_path(), "--addr", addr, "--token", "sesame", "list"}).exit_code, 0);
  EXPECT_EQ(run_command({fsdyn_cli_path(), "--addr", addr, "list"}, {{"FSDYN_TOKEN", "sesame"}}).exit_code, 0);
}

}  // namespace
}  // namespace fsdyn::integration
