// fsdyn list [--state S] [--kind K] [--label k=v]... [-o table|json]; get ID; cancel ID; delete ID
#include <fmt/format.h>

#include <iostream>

#include "client/commands.h"
#include "client/run_format.h"
#include "client/run_query.h"

namespace fsdyn::client {

namespace {

struct ListArgs {
  std::string state, kind, output = "table", order_by;
  std::vector<std::string> labels;
  int limit = 1000;
};

int run_list(const Globals& g, const ListArgs& a) {
  std::vector<FieldViolation> violations;
  std::optional<std::string> state;
  if (!a.state.empty()) {
    state = normalize_state(a.state);
    if (!state) violations.push_back({"--state", "\"" + a.state + "\" is not one of QUEUED, RUNNING, CANCELLING, "
                                                                  "SUCCEEDED, FAILED, CANCELLED"});
  }
  const auto labels = parse_labels(a.labels, violations);
  if (a.limit <= 0) violations.push_back({"--limit", "must be > 0"});
  if (!violations.empty()) return report_violations(violations);

  Connection conn = connect(g);
  fsdyn::v1::ListRunsResponse all;
  fsdyn::v1::ListRunsRequest req;
  req.set_filter(build_filter(state, a.kind.empty() ? std::nullopt : std::optional(a.kind), labels));
  req.set_order_by(a.order_by);
  // Page through (AIP-158) until the limit or the last page.
  do {
    req.set_page_size(std::min(a.limit - all.runs_size(), 500));
    fsdyn::v1::ListRunsResponse page;
    auto ctx = conn.context();
    const grpc::Status s = conn.runs().ListRuns(ctx.get(), req, &page);
    if (!s.ok()) return report(decode_status(s));
    for (auto& r : *page.mutable_runs()) *all.add_runs() = std::move(r);
    all.set_total_size(page.total_size());
    req.set_page_token(page.next_page_token());
  } while (!req.page_token().empty() && all.runs_size() < a.limit);
  if (a.output == "json") {
    std::cout << to_json(all);
  } else {
    std::cout << format_run_table({all.runs().begin(), all.runs().end()});
  }
  return kExitOk;
}

int run_get(const Globals& g, const std::string& id, const std::string& output) {
  Connection conn = connect(g);
  fsdyn::v1::GetRunRequest req;
  req.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = conn.context();
  const grpc::Status s = conn.runs().GetRun(ctx.get(), req, &run);
  if (!s.ok()) return report(decode_status(s));
  std::cout << (output == "json" ? to_json(run) : format_run_detail(run));
  return kExitOk;
}

int run_cancel(const Globals& g, const std::string& id, const std::string& output) {
  Connection conn = connect(g);
  fsdyn::v1::CancelRunRequest req;
  req.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = conn.context();
  const grpc::Status s = conn.runs().CancelRun(ctx.get(), req, &run);
  if (!s.ok()) return report(decode_status(s));
  std::cout << (output == "json" ? to_json(run) : fmt::format("{} {}\n", run.id(), state_name(run.state())));
  return kExitOk;
}

int run_delete(const Globals& g, const std::string& id) {
  Connection conn = connect(g);
  fsdyn::v1::DeleteRunRequest req;
  req.set_id(id);
  fsdyn::v1::DeleteRunResponse resp;
  auto ctx = conn.context();
  const grpc::Status s = conn.runs().DeleteRun(ctx.get(), req, &resp);
  if (!s.ok()) return report(decode_status(s));
  std::cout << fmt::format("deleted {}\n", id);
  return kExitOk;
}

CLI::Option* add_output(CLI::App* cmd, std::string& output) {
  return cmd->add_option("-o,--output", output, "table or json")->check(CLI::IsMember({"table", "json"}));
}

}  // namespace

void add_runs_commands(CLI::App& app, const Globals& g, int& exit_code) {
  auto list = std::make_shared<ListArgs>();
  CLI::App* cmd = app.add_subcommand("list", "list runs, newest first");
  cmd->add_option("--state", list->state, "QUEUED, RUNNING, CANCELLING, SUCCEEDED, FAILED or CANCELLED");
  cmd->add_option("--kind", list->kind, "rig, sweep, flex, slosh or swim");
  cmd->add_option("--label", list->labels, "label key=value (repeatable; all must match)");
  cmd->add_option("--order-by", list->order_by, "e.g. \"create_time\", \"priority desc\"");
  cmd->add_option("--limit", list->limit, "at most this many runs (default 1000)");
  add_output(cmd, list->output);
  cmd->callback([&g, &exit_code, list] { exit_code = run_list(g, *list); });

  struct IdArgs {
    std::string id, output = "table";
  };
  auto get = std::make_shared<IdArgs>();
  cmd = app.add_subcommand("get", "show one run");
  cmd->add_option("ID", get->id, "run id (ID or runs/ID)")->required();
  add_output(cmd, get->output);
  cmd->callback([&g, &exit_code, get] { exit_code = run_get(g, get->id, get->output); });

  auto cancel = std::make_shared<IdArgs>();
  cmd = app.add_subcommand("cancel", "cancel a queued or running run");
  cmd->add_option("ID", cancel->id, "run id")->required();
  add_output(cmd, cancel->output);
  cmd->callback([&g, &exit_code, cancel] { exit_code = run_cancel(g, cancel->id, cancel->output); });

  auto del = std::make_shared<IdArgs>();
  cmd = app.add_subcommand("delete", "delete a run and its stored results");
  cmd->add_option("ID", del->id, "run id")->required();
  cmd->callback([&g, &exit_code, del] { exit_code = run_delete(g, del->id); });
}

}  // namespace fsdyn::client
