// fsdyn examples [list|show NAME] [-o table|json]: the server's built-in case files (ListExamples).
#include <fmt/format.h>
#include <google/protobuf/util/json_util.h>

#include <iostream>

#include "client/commands.h"
#include "client/run_format.h"

namespace fsdyn::client {

CallError fetch_examples(Connection& conn, fsdyn::v1::ListExamplesResponse& out) {
  fsdyn::v1::ListExamplesRequest req;
  auto ctx = conn.context();
  return decode_status(conn.runs().ListExamples(ctx.get(), req, &out));
}

namespace {

int run_list(const Globals& g, const std::string& output) {
  Connection conn = connect(g);
  fsdyn::v1::ListExamplesResponse resp;
  if (CallError e = fetch_examples(conn, resp); !e.ok()) return report(e);
  if (output == "json") {
    std::cout << to_json(resp);
    return kExitOk;
  }
  size_t w = 4;
  for (const auto& e : resp.examples()) w = std::max(w, e.name().size());
  std::cout << fmt::format("{:<{}}  {:<6}  {}\n", "NAME", w, "KIND", "TITLE");
  for (const auto& e : resp.examples()) std::cout << fmt::format("{:<{}}  {:<6}  {}\n", e.name(), w, e.kind(), e.title());
  return kExitOk;
}

int run_show(const Globals& g, const std::string& name) {
  Connection conn = connect(g);
  fsdyn::v1::ListExamplesResponse resp;
  if (CallError e = fetch_examples(conn, resp); !e.ok()) return report(e);
  for (const auto& e : resp.examples()) {
    if (e.name() != name) continue;
    // Printed as a case file: proto field names, so the output can be saved, edited and submitted.
    std::string out;
    google::protobuf::util::JsonPrintOptions options;
    options.add_whitespace = true;
    options.preserve_proto_field_names = true;
    (void)google::protobuf::util::MessageToJsonString(e.spec(), &out, options);
    std::cout << out;
    return kExitOk;
  }
  return report_violations({{"NAME", "no example named \"" + name + "\" (see `fsdyn examples list`)"}});
}

}  // namespace

void add_examples_command(CLI::App& app, const Globals& g, int& exit_code) {
  struct Args {
    std::string name, output = "table";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("examples", "list or show the built-in example case files");
  cmd->require_subcommand(0, 1);
  cmd->add_option("-o,--output", a->output, "table or json")->check(CLI::IsMember({"table", "json"}));
  CLI::App* list = cmd->add_subcommand("list", "list the examples (the default)");
  list->add_option("-o,--output", a->output, "table or json")->check(CLI::IsMember({"table", "json"}));
  CLI::App* show = cmd->add_subcommand("show", "print an example as a case file");
  show->add_option("NAME", a->name, "example name, e.g. rig/seed_nominal")->required();
  list->callback([&g, &exit_code, a] { exit_code = run_list(g, a->output); });
  show->callback([&g, &exit_code, a] { exit_code = run_show(g, a->name); });
  cmd->callback([&g, &exit_code, a, cmd] {
    if (cmd->get_subcommands().empty()) exit_code = run_list(g, a->output);
  });
}

}  // namespace fsdyn::client
