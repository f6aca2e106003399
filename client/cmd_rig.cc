// fsdyn rig stability FILE|--example NAME [-o text|json]: the Analysis service's rig stability report,
// answered at once without a queued run.
#include <google/protobuf/text_format.h>

#include <iostream>

#include "client/case_file.h"
#include "client/commands.h"
#include "client/run_format.h"

namespace fsdyn::client {

CallError fetch_examples(Connection& conn, fsdyn::v1::ListExamplesResponse& out);  // cmd_examples.cc

namespace {

struct StabilityArgs {
  std::string file, example, output = "text";
};

int run_stability(const Globals& g, const StabilityArgs& a) {
  if (a.file.empty() == a.example.empty())
    return report_violations({{"FILE", "give exactly one of a case file or --example NAME"}});
  Connection conn = connect(g);
  fsdyn::v1::RunSpec spec;
  if (!a.file.empty()) {
    CaseFile c = load_case_file(a.file);
    if (!c.ok()) return report_violations(c.violations);
    spec = std::move(c.spec);
  } else {
    fsdyn::v1::ListExamplesResponse resp;
    if (CallError e = fetch_examples(conn, resp); !e.ok()) return report(e);
    bool found = false;
    for (const auto& e : resp.examples())
      if (e.name() == a.example) spec = e.spec(), found = true;
    if (!found) return report_violations({{"--example", "no example named \"" + a.example + "\""}});
  }
  if (spec.kind_case() != fsdyn::v1::RunSpec::kRig)
    return report_violations({{"kind", "rig stability needs a rig spec (the case's \"rig\" field)"}});
  fsdyn::v1::AnalyzeRigStabilityRequest req;
  *req.mutable_rig() = spec.rig();
  fsdyn::v1::RigStabilityReport report_msg;
  auto ctx = conn.context(std::chrono::milliseconds(60000));
  const grpc::Status s = conn.analysis().AnalyzeRigStability(ctx.get(), req, &report_msg);
  if (!s.ok()) return report(decode_status(s));
  if (a.output == "json") {
    std::cout << to_json(report_msg);
  } else {
    std::string text;
    google::protobuf::TextFormat::PrintToString(report_msg, &text);
    std::cout << text;
  }
  return kExitOk;
}

}  // namespace

void add_rig_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<StabilityArgs>();
  CLI::App* rig = app.add_subcommand("rig", "rig analyses");
  rig->require_subcommand(1);
  CLI::App* cmd = rig->add_subcommand("stability", "linear stability of a rig spec (eigenvalues, verdict)");
  auto* file = cmd->add_option("FILE", a->file, "case file with a rig spec");
  auto* example = cmd->add_option("--example", a->example, "built-in rig example");
  file->excludes(example);
  cmd->add_option("-o,--output", a->output, "text or json")->check(CLI::IsMember({"text", "table", "json"}));
  cmd->callback([&g, &exit_code, a] { exit_code = run_stability(g, *a); });
}

}  // namespace fsdyn::client
