// CreateRun-to-first-streamed-sample latency on an idle server (issue 2, Speed: target 20 ms). Each of 30
// trials sends CreateRun for the example, opens StreamRunResults as soon as it returns, and stops the clock
// at the first message that carries samples; the figure is the median (p90 printed too). Runs one at a
// time, each waited for, so the server is idle at every start.
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "bench/server/bench_common.h"

int main(int argc, char** argv) {
  using namespace fsdyn;
  const int trials = argc > 1 ? std::atoi(argv[1]) : 30;
  bench::BenchServer server(2);
  const fsdyn::v1::Example ex = server.rig_example();
  server.run_to_end(ex.spec());  // warm-up: first-run costs (page cache, lazy init) are not the figure
  std::vector<double> ms;
  for (int i = 0; i < trials; ++i) {
    fsdyn::v1::CreateRunRequest req;
    *req.mutable_spec() = ex.spec();
    fsdyn::v1::Run run;
    const auto t0 = std::chrono::steady_clock::now();
    auto cctx = server.conn().context();
    if (!server.conn().runs().CreateRun(cctx.get(), req, &run).ok()) return 1;
    fsdyn::v1::StreamRunResultsRequest sreq;
    sreq.set_id(run.id());
    auto sctx = server.conn().context(std::chrono::milliseconds(60000));
    auto reader = server.conn().runs().StreamRunResults(sctx.get(), sreq);
    fsdyn::v1::ResultChunk chunk;
    bool got = false;
    while (reader->Read(&chunk)) {
      if (chunk.values_size() > 0) {
        got = true;
        break;
      }
    }
    const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    sctx->TryCancel();
    reader->Finish();
    if (!got) {
      fmt::print(stderr, "trial {}: stream ended without samples\n", i);
      return 1;
    }
    ms.push_back(dt);
    // Let the run end so that the next trial starts on an idle server.
    fsdyn::v1::WaitRunRequest w;
    w.set_id(run.id());
    w.mutable_timeout()->set_seconds(60);
    fsdyn::v1::Run done;
    auto wctx = server.conn().context(std::chrono::milliseconds(70000));
    server.conn().runs().WaitRun(wctx.get(), w, &done);
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2], p90 = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
  fmt::print("{} trials: min {:.2f} ms, median {:.2f} ms, p90 {:.2f} ms, max {:.2f} ms\n", ms.size(), ms.front(),
             median, p90, ms.back());
  bench::print_figure("CreateRun to first streamed sample (median)", median, "ms", 20, false);
  return 0;
}
