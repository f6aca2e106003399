// fsdyn export ID --format hdf5|csv|vtk [-o PATH] [--stride N]: a stored run for other tools (docs/cli.md
// "Plots, comparisons and exports"; layouts in results/hdf5_export.h, results/csv_export.h,
// results/vtk_export.h).
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "client/commands.h"
#include "results/csv_export.h"
#include "results/hdf5_export.h"
#include "results/run_data.h"
#include "results/vtk_export.h"

namespace fsdyn::client {

namespace {

struct ExportArgs {
  std::string id, format = "hdf5", out;
  int stride = 1;
};

int run_export(const Globals& g, const ExportArgs& a) {
  if (a.stride < 1) return report_violations({{"--stride", "must be >= 1, got " + std::to_string(a.stride)}});
  Connection conn = connect(g);
  results::RunData run;
  if (CallError e = fetch_run_data(conn, a.id, &run); !e.ok()) return report(e);
  const std::string id = run.run.id();
  if (a.format == "hdf5") {
    const std::string path = a.out.empty() ? id + ".h5" : a.out;
    if (std::string err = results::write_hdf5(run, path); !err.empty()) return report_violations({{"-o", err}});
    std::cerr << fmt::format("wrote {} ({} channels)\n", path, run.channels.size());
  } else if (a.format == "csv") {
    const std::string text = results::csv_text(run);
    if (a.out == "-") {
      std::cout << text;
      return kExitOk;
    }
    const std::string path = a.out.empty() ? id + ".csv" : a.out;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) return report_violations({{"-o", "cannot write " + path}});
    std::cerr << fmt::format("wrote {} ({} channels)\n", path, run.channels.size());
  } else {
    const std::string dir = a.out.empty() ? id + "_vtk" : a.out;
    FieldViolations v;
    auto out = results::write_vtk(run, dir, run.run.kind(), a.stride, v);
    if (!out) return report_violations(to_client(v));
    std::cerr << fmt::format("wrote {} ({} files; open it in ParaView)\n", out->pvd, out->files.size());
    // The solver's own field files (.vti/.pvd), when it wrote any, beside the channel series.
    fsdyn::v1::ListRunArtifactsResponse list;
    if (CallError e = fetch_artifact_list(conn, id, &list); !e.ok()) return report(e);
    std::vector<std::string> names, written;
    for (const auto& x : list.artifacts()) names.push_back(x.name());
    if (CallError e = download_artifacts(conn, id, names, dir + "/fields", &written); !e.ok()) return report(e);
    if (!written.empty()) std::cerr << fmt::format("wrote {} field files into {}/fields\n", written.size(), dir);
  }
  return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "export a stored run as HDF5, CSV or a VTK series (.pvd) for ParaView");
  cmd->add_option("ID", a->id, "run id")->required();
  cmd->add_option("--format", a->format, "hdf5, csv or vtk")->check(CLI::IsMember({"hdf5", "csv", "vtk"}));
  cmd->add_option("-o,--output", a->out, "file (hdf5, csv; - for stdout) or folder (vtk); default ID.h5, ID.csv, ID_vtk/");
  cmd->add_option("--stride", a->stride, "vtk: keep every N-th sample (and the last)");
  cmd->callback([&g, &exit_code, a] { exit_code = run_export(g, *a); });
}

}  // namespace fsdyn::client
