// fsdyn artifacts ID [NAME...] [-o DIR] [-o json]: the field files a run's solver wrote (the slosh solver's
// VTK .vti fields and .pvd series; ListRunArtifacts / ReadRunArtifact), listed, or downloaded into DIR
// (default ID_artifacts/) for ParaView. Also fetch_artifact, which `plot --view vof --artifact` and
// `export --format vtk` use.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include <google/protobuf/util/json_util.h>

#include "client/commands.h"

namespace fsdyn::client {

CallError fetch_artifact_list(Connection& conn, const std::string& id, fsdyn::v1::ListRunArtifactsResponse* out) {
  fsdyn::v1::ListRunArtifactsRequest r;
  r.set_id(id);
  auto ctx = conn.context();
  return decode_status(conn.runs().ListRunArtifacts(ctx.get(), r, out));
}

CallError fetch_artifact(Connection& conn, const std::string& id, const std::string& name, std::string* bytes) {
  fsdyn::v1::ReadRunArtifactRequest r;
  r.set_id(id);
  r.set_name(name);
  fsdyn::v1::RunArtifact a;
  auto ctx = conn.context(std::chrono::milliseconds(120000));  // field files can be tens of MB
  CallError e = decode_status(conn.runs().ReadRunArtifact(ctx.get(), r, &a));
  if (e.ok()) *bytes = std::move(*a.mutable_content());
  return e;
}

CallError download_artifacts(Connection& conn, const std::string& id, const std::vector<std::string>& names,
                             const std::string& dir, std::vector<std::string>* written) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const auto& name : names) {
    std::string bytes;
    if (CallError e = fetch_artifact(conn, id, name, &bytes); !e.ok()) return e;
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream f(path, std::ios::binary);
    f << bytes;
    if (!f) {
      CallError e;
      e.code = grpc::StatusCode::INVALID_ARGUMENT;
      e.message = "cannot write " + path;
      e.violations = {{"--dir", e.message}};
      return e;
    }
    written->push_back(path);
  }
  return {};
}

namespace {

struct ArtifactsArgs {
  std::string id, out, output_format = "table";
  std::vector<std::string> names;
  bool all = false;
};

int run_artifacts(const Globals& g, const ArtifactsArgs& a) {
  Connection conn = connect(g);
  fsdyn::v1::ListRunArtifactsResponse list;
  if (CallError e = fetch_artifact_list(conn, a.id, &list); !e.ok()) return report(e);
  std::vector<std::string> names = a.names;
  if (a.all)
    for (const auto& x : list.artifacts()) names.push_back(x.name());
  if (names.empty()) {
    if (a.output_format == "json") {
      std::string json;
      google::protobuf::util::JsonPrintOptions o;
      o.add_whitespace = true;
      (void)google::protobuf::util::MessageToJsonString(list, &json, o);
      std::cout << json;
      return kExitOk;
    }
    if (list.artifacts().empty()) std::cerr << "run " << a.id << " has no artifacts\n";
    for (const auto& x : list.artifacts()) std::cout << fmt::format("{:>12}  {}\n", x.size_bytes(), x.name());
    return kExitOk;
  }
  std::vector<std::string> written;
  const std::string dir = a.out.empty() ? a.id + "_artifacts" : a.out;
  if (CallError e = download_artifacts(conn, a.id, names, dir, &written); !e.ok()) return report(e);
  std::cerr << fmt::format("wrote {} files into {}\n", written.size(), dir);
  return kExitOk;
}

}  // namespace

void add_artifacts_command(CLI::App& app, const Globals& g, int& exit_code) {
  auto a = std::make_shared<ArtifactsArgs>();
  CLI::App* cmd = app.add_subcommand("artifacts", "list or download the field files (VTK) a run wrote");
  cmd->add_option("ID", a->id, "run id")->required();
  cmd->add_option("NAME", a->names, "files to download (default: list them)");
  cmd->add_flag("--all", a->all, "download every file");
  cmd->add_option("-d,--dir", a->out, "folder to download into (default ID_artifacts/)");
  cmd->add_option("-o,--output", a->output_format, "listing format: table or json")->check(CLI::IsMember({"table", "json"}));
  cmd->callback([a, &g, &exit_code] { exit_code = run_artifacts(g, *a); });
}

}  // namespace fsdyn::client
