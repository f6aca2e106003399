// fsdyn submit FILE|--example NAME [--priority P] [--label k=v]... [--wait|--follow] [-o table|json]
#include <fmt/format.h>

#include <iostream>

#include "client/case_file.h"
#include "client/commands.h"
#include "client/create_run.h"
#include "client/run_format.h"
#include "client/run_query.h"

namespace fsdyn::client {

namespace {

struct SubmitArgs {
  std::string file, example, output = "table", request_id;
  int priority = 0;
  double max_wall_time = 0;
  std::vector<std::string> labels, channels;
  bool wait = false, follow = false, validate_only = false;
};

int run_submit(const Globals& g, const SubmitArgs& a) {
  std::vector<FieldViolation> violations;
  fsdyn::v1::CreateRunRequest req;
  if (a.file.empty() == a.example.empty()) {
    violations.push_back({"FILE", "give exactly one of a case file or --example NAME"});
  } else if (!a.file.empty()) {
    CaseFile c = load_case_file(a.file);
    violations.insert(violations.end(), c.violations.begin(), c.violations.end());
    *req.mutable_spec() = std::move(c.spec);
  } else {
    req.set_example(a.example);
  }
  for (const auto& [k, v] : parse_labels(a.labels, violations)) (*req.mutable_labels())[k] = v;
  if (!(a.max_wall_time >= 0)) violations.push_back({"--max-wall-time", "must be >= 0 seconds"});
  if (!violations.empty()) return report_violations(violations);

  req.set_priority(a.priority);
  req.set_validate_only(a.validate_only);
  req.set_request_id(a.request_id);
  if (a.max_wall_time > 0) {
    req.mutable_max_wall_time()->set_seconds(static_cast<int64_t>(a.max_wall_time));
    req.mutable_max_wall_time()->set_nanos(
        static_cast<int32_t>((a.max_wall_time - static_cast<double>(static_cast<int64_t>(a.max_wall_time))) * 1e9));
  }
  Connection conn = connect(g);
  CreateRunResult created = create_run(conn, req);
  if (!created.error.ok()) return report(created.error);
  const bool json = a.output == "json";
  const fsdyn::v1::Run& run = created.run;
  if (a.validate_only) {
    std::cout << (json ? to_json(run) : fmt::format("valid: {} spec\n", run.kind()));
    return kExitOk;
  }
  if (a.follow) {
    std::cerr << fmt::format("submitted {}\n", run.id());
    return follow_run(conn, run.id(), a.channels, json);
  }
  if (a.wait) {
    std::cerr << fmt::format("submitted {}, waiting\n", run.id());
    fsdyn::v1::Run final_run;
    CallError e = wait_for_run(conn, run.id(), final_run);
    if (!e.ok()) return report(e);
    std::cout << (json ? to_json(final_run) : format_run_detail(final_run));
    return exit_code_of(final_run);
  }
  std::cout << (json ? to_json(run) : run.id() + "\n");
  return kExitOk;
}

}  // namespace

void add_submit_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto args = std::make_shared<SubmitArgs>();
  CLI::App* cmd = app.add_subcommand("submit", "queue a run from a case file or a built-in example");
  auto* file = cmd->add_option("FILE", args->file, "case file: RunSpec JSON");
  auto* example = cmd->add_option("--example", args->example, "built-in example name, e.g. rig/seed_nominal");
  file->excludes(example);
  cmd->add_option("--priority", args->priority, "higher runs first (default 0)");
  cmd->add_option("--label", args->labels, "label key=value (repeatable)");
  auto* wait = cmd->add_flag("--wait", args->wait, "wait for the run to end; exit 1 unless it succeeds");
  auto* follow = cmd->add_flag("--follow", args->follow, "follow progress and results live (as watch)");
  wait->excludes(follow);
  cmd->add_option("--channels", args->channels, "with --follow: channels whose latest values to show")
      ->delimiter(',');
  cmd->add_option("--request-id", args->request_id, "idempotency key (default: a fresh UUID)");
  cmd->add_option("--max-wall-time", args->max_wall_time, "wall-time limit in seconds (0: server default)");
  cmd->add_flag("--validate-only", args->validate_only, "validate on the server; queue nothing");
  cmd->add_option("-o,--output", args->output, "table or json")->check(CLI::IsMember({"table", "json"}));
  cmd->callback([&g, &exit_code, args] { exit_code = run_submit(g, *args); });
}

}  // namespace fsdyn::client
