// ReadTimeHistory of 1 million samples of one channel (issue 2, Speed: target at most 100 ms). A finished
// run whose first channel stores at least 1e6 samples is read whole (no decimation) five times over gRPC;
// the figure is the median wall time of the call, decoding of the answer included.
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "bench/server/bench_common.h"

int main(int argc, char** argv) {
  using namespace fsdyn;
  const double samples = argc > 1 ? std::atof(argv[1]) : 1e6;
  bench::BenchServer server(2);
  const fsdyn::v1::Example ex = server.rig_example();
  const fsdyn::v1::Run run = server.run_to_end(server.spec_with_samples(ex, samples));
  const std::string channel = run.channels(0).name();
  std::vector<double> ms;
  int64_t n = 0;
  for (int rep = 0; rep < 5; ++rep) {
    fsdyn::v1::ReadTimeHistoryRequest req;
    req.set_id(run.id());
    req.add_channels(channel);
    fsdyn::v1::TimeHistory hist;
    auto ctx = server.conn().context(std::chrono::milliseconds(60000));
    const auto t0 = std::chrono::steady_clock::now();
    const grpc::Status s = server.conn().runs().ReadTimeHistory(ctx.get(), req, &hist);
    const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!s.ok() || hist.series_size() != 1) {
      fmt::print(stderr, "ReadTimeHistory: {}\n", s.error_message());
      return 1;
    }
    n = hist.series(0).values_size();
    ms.push_back(dt);
    fmt::print("rep {}: {} samples of {} in {:.1f} ms\n", rep, n, channel, dt);
  }
  std::sort(ms.begin(), ms.end());
  if (n < samples) fmt::print("note: only {} samples returned (server response cap?)\n", n);
  bench::print_figure(fmt::format("ReadTimeHistory of {} samples (median)", n), ms[ms.size() / 2], "ms", 100, false);
  return 0;
}
