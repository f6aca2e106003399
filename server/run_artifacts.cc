#include "server/run_artifacts.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "server/request_limits.h"

namespace fsdyn::server {
namespace fs = std::filesystem;

fsdyn::v1::ListRunArtifactsResponse list_artifact_files(const std::string& dir) {
  fsdyn::v1::ListRunArtifactsResponse out;
  if (dir.empty()) return out;
  std::error_code ec;
  std::vector<std::pair<std::string, int64_t>> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::error_code fe;
    if (!e.is_regular_file(fe)) continue;
    const auto size = e.file_size(fe);
    files.emplace_back(e.path().filename().string(), fe ? 0 : static_cast<int64_t>(size));
  }
  std::sort(files.begin(), files.end());
  for (const auto& [name, size] : files) {
    auto* a = out.add_artifacts();
    a->set_name(name);
    a->set_size_bytes(size);
  }
  return out;
}

StatusOr<fsdyn::v1::RunArtifact> read_artifact_file(const std::string& dir, const std::string& name,
                                                     int64_t max_bytes) {
  // A name is one path component of the run's own folder: no way out of it. Control characters are refused:
  // the operating system reads a name up to its first NUL ("a.pvd\0.txt" would open "a.pvd").
  if (name.empty() || name.size() > kMaxArtifactNameBytes || name.find('/') != std::string::npos ||
      name.find('\\') != std::string::npos || name.find("..") != std::string::npos || has_control_characters(name))
    return api::invalid_argument("bad artifact name",
                                      {{"name", "must be a file name from ListRunArtifacts (at most 255 bytes; no '/', '..' or control characters)"}});
  if (dir.empty()) return api::run_not_found("artifact " + name);
  const fs::path path = fs::path(dir) / name;
  std::error_code ec;
  if (!fs::exists(path, ec)) return api::run_not_found("artifact " + name);
  if (!fs::is_regular_file(path, ec))
    return api::invalid_argument("not a file", {{"name", "must name a file, not a folder"}});
  const auto size = static_cast<int64_t>(fs::file_size(path, ec));
  if (size > max_bytes)
    return api::limit_exceeded("max_artifact_bytes", "artifact " + name + " holds " + std::to_string(size) +
                                                                   " bytes, over the limit of " + std::to_string(max_bytes), Status::Exhaustion::kTooLarge);
  std::ifstream in(path, std::ios::binary);
  if (!in) return api::internal("cannot read artifact " + name);
  fsdyn::v1::RunArtifact out;
  out.set_name(name);
  out.mutable_content()->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return out;
}

bool remove_artifact_files(const std::string& dir) {
  if (dir.empty()) return true;
  std::error_code ec;
  fs::remove_all(dir, ec);
  return !ec;
}

}  // namespace fsdyn::server
