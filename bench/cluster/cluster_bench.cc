// fsdyn_bench_cluster: what running on Slurm costs on one 2-core node (docs/operations.md "Cluster").
//   1. A 1,000-point stability sweep (rig/sweep_s1_ixx_iyy cut to 100 x 10): time from CreateRun to SUCCEEDED
//      on the local executor (2 worker threads, the sweep's own threads) and as one Slurm job array (one
//      point per task); ratio Slurm / local.
//      The same with --slurm-points-per-task 50 (20 tasks).
//   2. Submit-to-RUNNING latency: start_time - create_time of 10 small rig runs (server timestamps: the
//      worker's start under Slurm, the claim on the local executor), one after another; median and max,
//      ratio to the local executor's median.
// Wall times on a shared machine are noisy: the figures are medians or single long runs, and the point is
// the ratio. The cluster is started in a temporary folder and stopped at the end.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "bench/server/bench_common.h"

namespace {

using fsdyn::bench::BenchServer;

double seconds(const google::protobuf::Timestamp& t) { return t.seconds() + 1e-9 * t.nanos(); }

fsdyn::v1::RunSpec sweep_spec(BenchServer& server) {
  fsdyn::v1::ListExamplesResponse resp;
  auto ctx = server.conn().context();
  server.conn().runs().ListExamples(ctx.get(), {}, &resp);
  for (const auto& e : resp.examples())
    if (e.name() == "rig/sweep_s1_ixx_iyy") {
      fsdyn::v1::RunSpec spec = e.spec();
      spec.mutable_sweep()->mutable_axes(1)->set_count(10);  // 100 x 10 = 1,000 points
      return spec;
    }
  fmt::print("skipped: no rig/sweep_s1_ixx_iyy example in this build\n");
  std::exit(0);
}

double run_seconds(BenchServer& server, const fsdyn::v1::RunSpec& spec) {
  const auto t0 = std::chrono::steady_clock::now();
  const fsdyn::v1::Run r = server.run_to_end(spec);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.state() != fsdyn::v1::Run::SUCCEEDED) {
    fmt::print(stderr, "run {} ended {}: {}\n", r.id(), fsdyn::v1::Run::State_Name(r.state()), r.error().message());
    std::exit(1);
  }
  return s;
}

std::vector<double> start_latencies(BenchServer& server, int n) {
  const fsdyn::v1::Example ex = server.rig_example();
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const fsdyn::v1::Run r = server.run_to_end(ex.spec());
    out.push_back(seconds(r.start_time()) - seconds(r.create_time()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int main() {
  fsdyn::integration::TempDir tmp;
  const std::string cluster = tmp.path() + "/slurm";
  const std::string src = FSDYN_SOURCE_DIR;
  const auto started = fsdyn::integration::run_command({src + "/tests/cluster/start_slurm.sh", cluster});
  if (started.exit_code != 0) {
    fmt::print(stderr, "the test cluster did not start:\n{}{}\n", started.out, started.err);
    return 1;
  }
  setenv("SLURM_CONF", (cluster + "/slurm.conf").c_str(), 1);
  int status = 0;
  {
    BenchServer local(2);
    BenchServer slurm(2, {"--executor", "slurm", "--poll-interval", "0.2"});
    const fsdyn::v1::RunSpec sweep = sweep_spec(local);

    const double t_local = run_seconds(local, sweep);
    const double t_slurm = run_seconds(slurm, sweep);
    fmt::print("sweep of 1000 points, local executor: {:.3f} s to SUCCEEDED\n", t_local);
    fmt::print("sweep of 1000 points, Slurm job array (1 point per task, 2 CPUs): {:.1f} s to SUCCEEDED "
               "({:.1f} ms per point; ratio to local {:.0f})\n",
               t_slurm, 1000 * t_slurm / 1000, t_slurm / t_local);

    {
      // The same sweep with 50 points per array task: 20 tasks.
      BenchServer chunked(2, {"--executor", "slurm", "--poll-interval", "0.2", "--slurm-points-per-task", "50"});
      const double t_chunked = run_seconds(chunked, sweep);
      fmt::print("sweep of 1000 points, Slurm job array of 20 tasks (--slurm-points-per-task 50): {:.1f} s "
                 "(ratio to local {:.0f}, to one point per task {:.3f})\n",
                 t_chunked, t_chunked / t_local, t_chunked / t_slurm);
    }
    const auto lat_local = start_latencies(local, 10);
    const auto lat_slurm = start_latencies(slurm, 10);
    const double med_local = lat_local[lat_local.size() / 2], med_slurm = lat_slurm[lat_slurm.size() / 2];
    fmt::print("submit-to-RUNNING, local executor: median {:.1f} ms, max {:.1f} ms\n", 1e3 * med_local,
               1e3 * lat_local.back());
    fmt::print("submit-to-RUNNING, Slurm: median {:.0f} ms, max {:.0f} ms (ratio to local {:.0f})\n", 1e3 * med_slurm,
               1e3 * lat_slurm.back(), med_slurm / std::max(med_local, 1e-6));
    fsdyn::bench::print_figure("submit-to-RUNNING under Slurm (median)", med_slurm, "s", 1.0, false);
  }
  fsdyn::integration::run_command({src + "/tests/cluster/stop_slurm.sh", cluster});
  return status;
}
