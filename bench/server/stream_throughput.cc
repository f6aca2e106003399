// StreamRunResults samples per second to one client (issue 2, Speed: target 5 million/s). A finished run
// with about 2 million stored samples (all channels) is streamed from seq 0 to its terminal message;
// the figure is values received / wall time, best of three.
#include <fmt/format.h>

#include <algorithm>

#include "bench/server/bench_common.h"

int main(int argc, char** argv) {
  using namespace fsdyn;
  const double target_samples = argc > 1 ? std::atof(argv[1]) : 2e6;
  bench::BenchServer server(2);
  const fsdyn::v1::Example ex = server.rig_example();
  // Samples are per channel in spec_with_samples; divide by the channel count for a total near the target.
  const fsdyn::v1::Run nominal = server.run_to_end(ex.spec());
  const double channels = std::max(1, nominal.channels_size());
  const fsdyn::v1::Run run = server.run_to_end(server.spec_with_samples(ex, target_samples / channels));

  double best = 0;
  int64_t total = 0;
  for (int rep = 0; rep < 3; ++rep) {
    fsdyn::v1::StreamRunResultsRequest req;
    req.set_id(run.id());
    auto ctx = server.conn().context(std::chrono::milliseconds(120000));
    const auto t0 = std::chrono::steady_clock::now();
    auto reader = server.conn().runs().StreamRunResults(ctx.get(), req);
    fsdyn::v1::ResultChunk chunk;
    int64_t samples = 0, messages = 0;
    while (reader->Read(&chunk)) {
      samples += chunk.values_size();
      ++messages;
    }
    const grpc::Status s = reader->Finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!s.ok()) {
      fmt::print(stderr, "stream: {}\n", s.error_message());
      return 1;
    }
    fmt::print("rep {}: {} samples in {} messages, {:.3f} s\n", rep, samples, messages, secs);
    best = std::max(best, samples / secs);
    total = samples;
  }
  fmt::print("run {}: {} channels, {} samples stored\n", run.id(), run.channels_size(), total);
  bench::print_figure("StreamRunResults to one client", best, "samples/s", 5e6, true);
  return 0;
}
