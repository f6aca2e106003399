// fsdyn plot ID [ID...] [--channels a,b] [--x CH] [--view ...] [-o FILE.png|svg|pdf]: pictures of stored runs
// (docs/cli.md "Plots, comparisons and exports", docs/results.md). Also fetch_run_data, which the compare
// and export commands share: a run (GetRun) with the full time histories of its channels (ReadTimeHistory,
// no decimation).
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "client/commands.h"
#include "results/csv_table.h"
#include "results/render.h"
#include "results/run_data.h"
#include "results/view.h"
#include "results/vof_slice.h"

namespace fsdyn::client {

CallError fetch_run_data(Connection& conn, const std::string& id, results::RunData* out) {
  fsdyn::v1::GetRunRequest get;
  get.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = conn.context();
  grpc::Status s = conn.runs().GetRun(ctx.get(), get, &run);
  if (!s.ok()) return decode_status(s);
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(run.id());
  fsdyn::v1::TimeHistory history;
  auto hctx = conn.context(std::chrono::milliseconds(120000));
  s = conn.runs().ReadTimeHistory(hctx.get(), req, &history);
  if (!s.ok()) return decode_status(s);
  *out = results::make_run_data(run, history);
  return {};
}

std::vector<FieldViolation> to_client(const FieldViolations& v) {
  std::vector<FieldViolation> out;
  for (const auto& x : v.list()) {
    // Library paths name options without dashes ("channels", "times[2]"); the CLI shows its own flags, and
    // problems with the run itself (its kind, spec or stored history) under ID.
    std::string f = x.field;
    if (f.rfind("--", 0) == 0) {
      // already a flag
    } else if (f == "kind" || f == "spec" || f == "history" || f == "runs" || f == "model") {
      f = "ID";
    } else if (f == "x_scale") {
      f = "--t-scale";
    } else if (f == "y_scale") {
      f = "--scale";
    } else if (f == "reference") {
      f = "--reference";
    } else {
      f = "--" + f.substr(0, f.find('['));
    }
    out.push_back({f, x.description});
  }
  return out;
}

bool read_reference(const ReferenceArgs& a, std::vector<FieldViolation>& violations, results::Curve* curve) {
  std::ifstream in(a.file, std::ios::binary);
  if (!in) {
    violations.push_back({"--reference", "cannot read " + a.file});
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  FieldViolations v;
  auto table = results::parse_csv(text.str(), "--reference", v);
  std::optional<results::Curve> c;
  if (table) c = results::select_curve(*table, {a.x, a.y, a.where}, "--ref", v);
  if (c) *curve = std::move(*c);
  for (const auto& x : v.list()) {
    std::string f = x.field;
    if (f == "--ref.x") f = "--ref-x";
    if (f == "--ref.y") f = "--ref-y";
    if (f == "--ref.where") f = "--ref-where";
    violations.push_back({f, x.description});
  }
  return v.empty();
}

void add_reference_options(CLI::App* cmd, ReferenceArgs& a) {
  cmd->add_option("--ref-x", a.x, "reference column for x (default: t, T or time, else the first)");
  cmd->add_option("--ref-y", a.y, "reference column for y (default: the last)");
  cmd->add_option("--ref-where", a.where, "use only rows with column=value, e.g. series_a_in=2.25");
}

namespace {

struct PlotArgs {
  std::vector<std::string> ids, channels;
  std::string x_channel, out_file, view = "auto", title, x_label, y_label, field_file, artifact, array = "volume_fraction";
  ReferenceArgs reference;
  std::string reference_label;
  std::vector<double> times;
  double t_scale = 1, scale = 1;
  int width = 0, height = 0, layer = -1;
};

int write_image(const results::Figure& f, const std::string& path) {
  const auto format = results::image_format_of(path);
  const std::string bytes = results::render(f, *format);
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) return report_violations({{"-o", "cannot write " + path}});
  std::cerr << fmt::format("wrote {} ({} x {}, {} bytes)\n", path, f.width, f.height, bytes.size());
  return kExitOk;
}

int run_plot(const Globals& g, PlotArgs a) {
  std::vector<FieldViolation> violations;
  if (a.out_file.empty()) a.out_file = (a.ids.empty() ? std::string("plot") : a.ids.front()) + ".png";
  if (!results::image_format_of(a.out_file)) violations.push_back({"-o", "must end in .png, .svg or .pdf, got " + a.out_file});
  if (a.view == "vof" && a.field_file.empty() == a.artifact.empty())
    violations.push_back({"--field", "the vof view reads one .vti field file: a local --field FILE or ID --artifact NAME"});
  if (!a.artifact.empty() && a.ids.size() != 1) violations.push_back({"ID", "--artifact reads a file of one run"});
  if (a.view != "vof" && a.ids.empty()) violations.push_back({"ID", "name at least one run"});
  std::optional<results::Curve> reference;
  if (!a.reference.file.empty() && !read_reference(a.reference, violations, &reference.emplace())) reference.reset();
  if (!violations.empty()) return report_violations(violations);

  FieldViolations v;
  std::optional<results::Figure> figure;
  auto size = [&](auto& o) {
    if (a.width) o.width = a.width;
    if (a.height) o.height = a.height;
    o.title = a.title;
  };
  if (a.view == "vof") {
    std::string text;
    if (!a.artifact.empty()) {
      Connection conn = connect(g);
      if (CallError e = fetch_artifact(conn, a.ids.front(), a.artifact, &text); !e.ok()) return report(e);
    } else {
      std::ifstream in(a.field_file, std::ios::binary);
      if (!in) return report_violations({{"--field", "cannot read " + a.field_file}});
      std::ostringstream s;
      s << in.rdbuf();
      text = s.str();
    }
    auto image = results::parse_vti(text, a.artifact.empty() ? "--field" : "--artifact", v);
    if (image) {
      results::VofSliceOptions o;
      size(o);
      o.array = a.array;
      o.k = a.layer;
      figure = results::vof_slice(*image, o, v);
    }
    if (!figure) return report_violations(to_client(v));
    return write_image(*figure, a.out_file);
  }

  Connection conn = connect(g);
  std::vector<results::RunData> runs(a.ids.size());
  for (std::size_t i = 0; i < a.ids.size(); ++i)
    if (CallError e = fetch_run_data(conn, a.ids[i], &runs[i]); !e.ok()) return report(e);
  results::ViewRequest r;
  r.view = a.view;
  r.channels = a.channels;
  r.x_channel = a.x_channel;
  r.times = a.times;
  r.x_scale = a.t_scale;
  r.y_scale = a.scale;
  r.reference = reference;
  r.reference_label = a.reference_label.empty() && reference ? a.reference.file.substr(a.reference.file.find_last_of('/') + 1)
                                                             : a.reference_label;
  r.title = a.title;
  r.x_label = a.x_label;
  r.y_label = a.y_label;
  r.width = a.width;
  r.height = a.height;
  figure = results::make_view(runs, r, v);
  if (!figure) return report_violations(to_client(v));
  return write_image(*figure, a.out_file);
}

}  // namespace

void add_plot_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "draw stored runs as PNG, SVG or PDF: time histories, sweep maps, beam shapes, free surfaces");
  cmd->add_option("ID", a->ids, "run ids (several: overlaid)");
  cmd->add_option("--channels", a->channels, "channels to plot, comma-separated (surge_front: derived from slosh probes)")->delimiter(',');
  cmd->add_option("--x", a->x_channel, "channel for the x axis (default: time)");
  cmd->add_option("-o,--output", a->out_file, "image file: .png, .svg or .pdf (default ID.png)");
  cmd->add_option("--view", a->view, "auto, line, map (sweep), shapes (swim), surface (slosh probes), vof (--field)")
      ->check(CLI::IsMember({"auto", "line", "map", "shapes", "surface", "vof"}));
  cmd->add_option("--times", a->times, "times of beam shapes or surface profiles, s, comma-separated")->delimiter(',');
  cmd->add_option("--field", a->field_file, "a local slosh field file (.vti) for --view vof");
  cmd->add_option("--artifact", a->artifact, "a field file of run ID for --view vof (names: fsdyn artifacts ID)");
  cmd->add_option("--array", a->array, "cell array of --field to draw (default volume_fraction)");
  cmd->add_option("--layer", a->layer, "z layer of a 3-D --field (default: the middle)");
  cmd->add_option("--reference", a->reference.file, "CSV of measured or published points, overlaid as markers");
  add_reference_options(cmd, a->reference);
  cmd->add_option("--ref-label", a->reference_label, "legend entry of the reference (default: its file name)");
  cmd->add_option("--t-scale", a->t_scale, "multiply the runs' x values (time) by this (e.g. sqrt(2 g / a))");
  cmd->add_option("--scale", a->scale, "multiply the runs' values by this (e.g. 1 / a)");
  cmd->add_option("--width", a->width, "pixels (PNG) or points (SVG, PDF)");
  cmd->add_option("--height", a->height, "pixels (PNG) or points (SVG, PDF)");
  cmd->add_option("--title", a->title, "figure title");
  cmd->add_option("--x-label", a->x_label, "x axis title (default: channel and unit)");
  cmd->add_option("--y-label", a->y_label, "y axis title (default: channels and units)");
  cmd->callback([&g, &exit_code, a] { exit_code = run_plot(g, *a); });
}

}  // namespace fsdyn::client
