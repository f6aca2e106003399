// fsdyn compare ID --reference FILE.csv --channel NAME: a run's channel against measured or published points
// (docs/cli.md "Plots, comparisons and exports"; the figures and the best-fit time shift are those of
// results/compare.h). Prints a table or JSON; --plot FILE also draws both curves.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "client/commands.h"
#include "results/compare.h"
#include "results/csv_table.h"
#include "results/line_plot.h"
#include "results/render.h"
#include "results/run_data.h"

namespace fsdyn::client {

namespace {

struct CompareArgs {
  std::string id, channel, output = "table", plot_file;
  ReferenceArgs reference;
  double t_scale = 1, scale = 1, max_shift = 0;
  bool fit_offset = false;
};

std::string figures_json(const results::ErrorFigures& f) {
  return fmt::format(R"({{"points":{},"rms":{:.17g},"max_abs":{:.17g},"bias":{:.17g},"deviation":{:.17g}}})", f.points,
                     f.rms, f.max_abs, f.bias, f.deviation);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

int run_compare(const Globals& g, const CompareArgs& a) {
  std::vector<FieldViolation> violations;
  results::Curve ref;
  read_reference(a.reference, violations, &ref);
  if (!std::isfinite(a.t_scale) || a.t_scale == 0) violations.push_back({"--t-scale", "must be a finite non-zero number"});
  if (!std::isfinite(a.scale) || a.scale == 0) violations.push_back({"--scale", "must be a finite non-zero number"});
  if (!std::isfinite(a.max_shift)) violations.push_back({"--max-shift", "must be a finite number"});
  if (a.plot_file.size() && !results::image_format_of(a.plot_file))
    violations.push_back({"--plot", "must end in .png, .svg or .pdf, got " + a.plot_file});
  if (!violations.empty()) return report_violations(violations);

  Connection conn = connect(g);
  results::RunData run;
  if (CallError e = fetch_run_data(conn, a.id, &run); !e.ok()) return report(e);
  FieldViolations v;
  auto channel = run.find_or_derive(a.channel, "--channel", v);
  if (!channel) return report_violations(to_client(v));
  // The run in the reference's variables: t' = t_scale t, v' = scale v; NaN samples (e.g. a front before
  // the liquid moved) are left out.
  std::vector<double> mt, mv;
  for (std::size_t k = 0; k < channel->t.size(); ++k) {
    if (!std::isfinite(channel->v[k])) continue;
    const double t = channel->t[k] * a.t_scale;
    if (!mt.empty() && t <= mt.back()) continue;  // repeated time stamps: keep the first
    mt.push_back(t);
    mv.push_back(channel->v[k] * a.scale);
  }
  results::CompareOptions o;
  o.max_shift = a.max_shift;
  o.fit_offset = a.fit_offset;
  auto c = results::compare(mt, mv, ref.x, ref.y, o, v);
  if (!c) return report_violations(to_client(v));

  if (a.output == "json") {
    std::cout << fmt::format(
        R"({{"run":{},"channel":{},"unit":{},"t_scale":{:.17g},"scale":{:.17g},"reference":{{"file":{},"x":{},"y":{},"where":{},"points":{}}},"fit_offset":{},"unshifted":{},"shift":{:.17g},"shifted":{}}})"
        "\n",
        json_string(run.run.id()), json_string(channel->name), json_string(channel->unit), a.t_scale, a.scale,
        json_string(a.reference.file), json_string(ref.x_name), json_string(ref.y_name), json_string(a.reference.where),
        ref.x.size(), o.fit_offset ? "true" : "false", figures_json(c->unshifted), c->shift, figures_json(c->shifted));
  } else {
    std::cout << fmt::format("run {} channel {} ({}) against {} ({} vs {}{}, {} points)\n", run.run.id(), channel->name,
                             channel->unit.empty() ? "1" : channel->unit, a.reference.file, ref.y_name, ref.x_name,
                             a.reference.where.empty() ? "" : ", " + a.reference.where, ref.x.size());
    if (a.t_scale != 1 || a.scale != 1)
      std::cout << fmt::format("run scaled: time x {:.6g}, values x {:.6g}\n", a.t_scale, a.scale);
    std::cout << fmt::format("{:<14} {:>6} {:>12} {:>12} {:>12} {:>12}\n", "", "points", "rms", "max |error|", "bias", "deviation");
    auto row = [](const char* name, const results::ErrorFigures& f) {
      return fmt::format("{:<14} {:>6} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g}\n", name, f.points, f.rms, f.max_abs, f.bias, f.deviation);
    };
    std::cout << row("as recorded", c->unshifted) << row("after shift", c->shifted);
    std::cout << fmt::format("best-fit time shift {:.6g} ({}; error = run - reference, {})\n", c->shift,
                             c->shift > 0 ? "the run is ahead of the reference" : c->shift < 0 ? "the run lags the reference" : "none",
                             o.fit_offset ? "shift and offset fitted together" : "the shift minimises the RMS");
  }
  if (!a.plot_file.empty()) {
    results::LinePlotOptions p;
    p.channels = {a.channel};
    p.x_scale = a.t_scale;
    p.y_scale = a.scale;
    p.reference = ref;
    p.reference_label = a.reference.file.substr(a.reference.file.find_last_of('/') + 1);
    p.x_label = a.t_scale == 1 ? "" : ref.x_name;
    p.y_label = a.scale == 1 ? "" : ref.y_name;
    auto f = results::line_plot({run}, p, v);
    if (!f) return report_violations(to_client(v));
    std::ofstream out(a.plot_file, std::ios::binary);
    out << results::render(*f, *results::image_format_of(a.plot_file));
    if (!out) return report_violations({{"--plot", "cannot write " + a.plot_file}});
  }
  return kExitOk;
}

}  // namespace

void add_compare_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "compare a run's channel with measured or published points: RMS, max error, best-fit time shift");
  cmd->add_option("ID", a->id, "run id")->required();
  cmd->add_option("--reference", a->reference.file, "CSV of the reference points")->required();
  cmd->add_option("--channel", a->channel, "the run's channel (surge_front: derived from slosh probes)")->required();
  add_reference_options(cmd, a->reference);
  cmd->add_option("--t-scale", a->t_scale, "multiply the run's time by this first (e.g. sqrt(2 g / a) for T)");
  cmd->add_option("--scale", a->scale, "multiply the run's values by this first (e.g. 1 / a for Z)");
  cmd->add_option("--max-shift", a->max_shift, "largest time shift tried (0: a quarter of the overlap; < 0: none)");
  cmd->add_flag("--fit-offset", a->fit_offset, "fit shift and offset together (default: the time shift alone, by the RMS)");
  cmd->add_option("-o,--output", a->output, "table or json")->check(CLI::IsMember({"table", "json"}));
  cmd->add_option("--plot", a->plot_file, "also draw the run and the reference into this .png, .svg or .pdf");
  cmd->callback([&g, &exit_code, a] { exit_code = run_compare(g, *a); });
}

}  // namespace fsdyn::client
