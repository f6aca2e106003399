// fsdyn history ID --channels a,b [--t0 T --t1 T --max-points N] [--format csv|json] [-o FILE]
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <optional>

#include "client/commands.h"
#include "client/history_format.h"

namespace fsdyn::client {

namespace {

struct HistoryArgs {
  std::string id, format = "csv", out_file;
  std::vector<std::string> channels;
  std::optional<double> t0, t1;
  int max_points = 0;
};

int run_history(const Globals& g, const HistoryArgs& a) {
  std::vector<FieldViolation> violations;
  if (a.max_points < 0) violations.push_back({"--max-points", "must be >= 0 (0: no decimation)"});
  if (a.t0 && a.t1 && *a.t0 > *a.t1) violations.push_back({"--t1", "must be >= --t0"});
  for (const auto& c : a.channels)
    if (c.empty()) violations.push_back({"--channels", "channel names must not be empty"});
  if (!violations.empty()) return report_violations(violations);

  Connection conn = connect(g);
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(a.id);
  for (const auto& c : a.channels) req.add_channels(c);
  if (a.t0) req.set_t0(*a.t0);
  if (a.t1) req.set_t1(*a.t1);
  req.set_max_points(a.max_points);
  fsdyn::v1::TimeHistory history;
  auto ctx = conn.context(std::chrono::milliseconds(60000));
  const grpc::Status s = conn.runs().ReadTimeHistory(ctx.get(), req, &history);
  if (!s.ok()) return report(decode_status(s));
  const std::string text = a.format == "json" ? history_json(history) : history_csv(history);
  if (a.out_file.empty()) {
    std::cout << text;
  } else {
    std::ofstream out(a.out_file, std::ios::binary);
    out << text;
    if (!out) return report_violations({{"-o", "cannot write " + a.out_file}});
    std::cerr << fmt::format("wrote {} series to {}\n", history.series_size(), a.out_file);
  }
  return kExitOk;
}

}  // namespace

void add_history_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<HistoryArgs>();
  CLI::App* cmd = app.add_subcommand("history", "fetch stored time histories as CSV or JSON");
  cmd->add_option("ID", a->id, "run id")->required();
  cmd->add_option("--channels", a->channels, "channels, comma-separated")->delimiter(',')->required();
  cmd->add_option("--t0", a->t0, "start time, s (inclusive)");
  cmd->add_option("--t1", a->t1, "end time, s (inclusive)");
  cmd->add_option("--max-points", a->max_points, "decimate to at most N points per channel, keeping peaks");
  cmd->add_option("--format", a->format, "csv or json")->check(CLI::IsMember({"csv", "json"}));
  cmd->add_option("-o,--output", a->out_file, "write to FILE instead of stdout");
  cmd->callback([&g, &exit_code, a] { exit_code = run_history(g, *a); });
}

}  // namespace fsdyn::client
