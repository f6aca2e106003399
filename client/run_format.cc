#include "client/run_format.h"

#include <fmt/format.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <ctime>

namespace fsdyn::client {

std::string to_json(const google::protobuf::Message& message) {
  std::string out;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  // Zeros too: proto3 JSON leaves out fields at their default, so a summary entry whose value is 0 would
  // come out with neither a number nor a text (issue 14 part 5); the gateway prints them the same way.
  options.always_print_primitive_fields = true;
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  if (out.empty() || out.back() != '\n') out += '\n';
  return out;
}

std::string format_duration(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "--";
  if (s < 60) return fmt::format("{:.1f}s", s);
  const auto total = static_cast<long long>(std::llround(s));
  if (total < 3600) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}h{:02}m", total / 3600, (total % 3600) / 60);
}

std::string state_name(fsdyn::v1::Run::State state) {
  const std::string& n = fsdyn::v1::Run::State_Name(state);
  return n.empty() ? fmt::format("STATE_{}", static_cast<int>(state)) : n;
}

bool is_terminal(fsdyn::v1::Run::State s) {
  return s == fsdyn::v1::Run::SUCCEEDED || s == fsdyn::v1::Run::FAILED || s == fsdyn::v1::Run::CANCELLED;
}

std::string format_time(const google::protobuf::Timestamp& t) {
  if (t.seconds() == 0 && t.nanos() == 0) return "-";
  const std::time_t secs = static_cast<std::time_t>(t.seconds());
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string format_run_table(const std::vector<fsdyn::v1::Run>& runs) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"ID", "KIND", "STATE", "PROGRESS", "PRIORITY", "CREATED", "TITLE"});
  for (const auto& r : runs)
    rows.push_back({r.id(), r.kind(), state_name(r.state()), fmt::format("{:.0f}%", 100 * r.progress().fraction()),
                    std::to_string(r.priority()), format_time(r.create_time()), r.spec().title()});
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c)
      line += c + 1 < row.size() ? fmt::format("{:<{}}  ", row[c], width[c]) : row[c];
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string format_run_detail(const fsdyn::v1::Run& r) {
  std::string out;
  out += fmt::format("id:        {}\n", r.id());
  out += fmt::format("kind:      {}\n", r.kind());
  if (!r.spec().title().empty()) out += fmt::format("title:     {}\n", r.spec().title());
  out += fmt::format("state:     {}\n", state_name(r.state()));
  const auto& p = r.progress();
  out += fmt::format("progress:  {:.1f}%  sim_time={:g} s  step={}\n", 100 * p.fraction(), p.sim_time(), p.step());
  out += fmt::format("priority:  {}\n", r.priority());
  out += fmt::format("attempt:   {}\n", r.attempt());
  out += fmt::format("created:   {}\n", format_time(r.create_time()));
  out += fmt::format("started:   {}\n", format_time(r.start_time()));
  out += fmt::format("ended:     {}\n", format_time(r.end_time()));
  if (!r.labels().empty()) {
    std::vector<std::string> kv;
    for (const auto& [k, v] : r.labels()) kv.push_back(k + "=" + v);
    std::sort(kv.begin(), kv.end());
    out += "labels:   ";
    for (const auto& s : kv) out += " " + s;
    out += "\n";
  }
  if (r.state() == fsdyn::v1::Run::FAILED || r.state() == fsdyn::v1::Run::CANCELLED || r.error().code() != 0)
    out += fmt::format("error:     code={} {}\n", r.error().code(), r.error().message());
  if (r.channels_size() > 0) {
    out += "channels:\n";
    for (const auto& c : r.channels())
      out += fmt::format("  {:<20} {:<8} {:>10} samples  {}\n", c.name(), c.unit(), c.samples(), c.description());
  }
  if (r.summary_size() > 0) {
    out += "summary:\n";
    for (const auto& s : r.summary()) {
      if (!s.text().empty())
        out += fmt::format("  {:<28} {}\n", s.key(), s.text());
      else
        out += fmt::format("  {:<28} {:.6g} {}\n", s.key(), s.number(), s.unit());
    }
  }
  return out;
}

std::string format_progress(const fsdyn::v1::Progress& p, const std::map<std::string, std::string>& latest,
                            int width) {
  const double f = std::clamp(p.fraction(), 0.0, 1.0);
  const int filled = static_cast<int>(std::lround(f * width));
  std::string bar(static_cast<size_t>(filled), '#');
  bar += std::string(static_cast<size_t>(width - filled), '-');
  const double eta = p.has_eta() ? p.eta().seconds() + 1e-9 * p.eta().nanos() : -1;
  std::string out = fmt::format("[{}] {:5.1f}%  t={:.4g} s  eta {}", bar, 100 * f, p.sim_time(), format_duration(eta));
  for (const auto& [name, value] : latest) out += fmt::format("  {}={}", name, value);
  return out;
}

}  // namespace fsdyn::client
