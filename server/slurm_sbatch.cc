#include "server/slurm_sbatch.h"

#include <algorithm>
#include <cmath>

namespace fsdyn::server {

int64_t batch_time_minutes(int64_t wall_time_ms) {
  const int64_t ms = std::max<int64_t>(wall_time_ms, 1);
  return (ms + 59999) / 60000 + 1;
}

int64_t batch_memory_mib(double estimate_bytes) {
  const double mib = std::isfinite(estimate_bytes) && estimate_bytes > 0 ? estimate_bytes / (1024.0 * 1024.0) : 0;
  return std::max<int64_t>(256, static_cast<int64_t>(std::ceil(mib)) + 64);
}

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string batch_job_command(const BatchJobRequest& r) {
  // Words appended one by one (GCC 12 warns falsely, -Wrestrict, on chains of string + string here).
  std::vector<std::string> words = {"exec"};
  if (r.ranks > 1) words.insert(words.end(), {"srun", "-n", std::to_string(r.ranks)});
  words.insert(words.end(), {shell_quote(r.worker), "--db", shell_quote(r.db_path)});
  if (!r.artifact_dir.empty()) words.insert(words.end(), {"--artifact-dir", shell_quote(r.artifact_dir)});
  words.insert(words.end(), {"--wall-time", std::to_string((std::max<int64_t>(r.wall_time_ms, 1) + 999) / 1000)});
  if (r.array_tasks > 0) words.insert(words.end(), {"--point-offset", std::to_string(r.point_offset)});
  if (r.array_tasks > 0 && r.points_per_task > 1)
    words.insert(words.end(), {"--points-per-task", std::to_string(r.points_per_task)});
  words.push_back(shell_quote(r.run_id));
  std::string cmd;
  for (const auto& w : words) {
    if (!cmd.empty()) cmd.push_back(' ');
    cmd.append(w);
  }
  return cmd;
}

std::vector<std::string> sbatch_command(const BatchJobRequest& r) {
  std::vector<std::string> argv = {r.sbatch, "--parsable", "--job-name=" + r.run_id,
                                   "--time=" + std::to_string(batch_time_minutes(r.wall_time_ms)),
                                   "--cpus-per-task=" + std::to_string(std::max(1, r.cpus)),
                                   "--mem=" + std::to_string(batch_memory_mib(r.memory_bytes)) + "M",
                                   "--signal=B:USR1@" + std::to_string(std::max(1, r.signal_seconds)),
                                   "--no-requeue"};
  if (r.ranks > 1) argv.push_back("--ntasks=" + std::to_string(r.ranks));
  if (!r.partition.empty()) argv.push_back("--partition=" + r.partition);
  if (!r.account.empty()) argv.push_back("--account=" + r.account);
  if (r.array_tasks > 0) {
    argv.push_back("--array=0-" + std::to_string(r.array_tasks - 1));
    if (!r.log_dir.empty()) argv.push_back("--output=" + r.log_dir + "/" + r.run_id + "-%A_%a.out");
  } else if (!r.log_dir.empty()) {
    argv.push_back("--output=" + r.log_dir + "/" + r.run_id + "-%j.out");
  }
  argv.push_back("--wrap=" + batch_job_command(r));
  return argv;
}

std::string parse_sbatch_job_id(const std::string& out) {
  std::size_t begin = out.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  std::size_t end = begin;
  while (end < out.size() && out[end] >= '0' && out[end] <= '9') ++end;
  if (end == begin) return {};
  // "1234" alone, or "1234;cluster"
  if (end < out.size() && out[end] != ';' && out[end] != '\n' && out[end] != '\r' && out[end] != ' ') return {};
  return out.substr(begin, end - begin);
}

std::vector<ArrayChunk> split_array(int64_t points, int64_t max_array_size) {
  std::vector<ArrayChunk> chunks;
  const int64_t size = std::max<int64_t>(1, max_array_size);
  for (int64_t offset = 0; offset < points; offset += size)
    chunks.push_back({offset, std::min(size, points - offset)});
  return chunks;
}

}  // namespace fsdyn::server
