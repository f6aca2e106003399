// Submissions per second of tiny runs over gRPC with 8 concurrent clients (issue 2, Speed: target 1,000/s
// on the 2-core machine). Each client thread has its own channel (its own HTTP/2 connection) and sends
// CreateRun with a fresh request_id in a closed loop; the figure is total accepted runs / wall time.
#include <fmt/format.h>

#include <atomic>
#include <thread>
#include <vector>

#include "bench/server/bench_common.h"
#include "client/create_run.h"

int main(int argc, char** argv) {
  using namespace fsdyn;
  const int clients = 8;
  const int per_client = argc > 1 ? std::atoi(argv[1]) : 500;
  bench::BenchServer server(1, {"--max-queued", "1000000"});
  const fsdyn::v1::Example ex = server.rig_example();
  // The tiniest run: the example with its end time cut to a hundredth.
  const fsdyn::v1::RunSpec tiny = bench::scale_end_time(ex.spec(), 0.01);

  std::atomic<int> ok{0}, failed{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      fsdyn::client::ConnectionOptions o;
      o.address = server.address();
      // Distinct channel arguments keep gRPC from sharing one subchannel among the clients.
      grpc::ChannelArguments args;
      args.SetInt("fsdyn.bench.client", c);
      auto channel = grpc::CreateCustomChannel(o.address, grpc::InsecureChannelCredentials(), args);
      auto stub = fsdyn::v1::Runs::NewStub(channel);
      channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(10));
      while (!go.load()) std::this_thread::yield();
      for (int i = 0; i < per_client; ++i) {
        fsdyn::v1::CreateRunRequest req;
        *req.mutable_spec() = tiny;
        req.set_request_id(fsdyn::client::new_request_id());
        fsdyn::v1::Run run;
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
        (stub->CreateRun(&ctx, req, &run).ok() ? ok : failed)++;
      }
    });
  }
  const auto t0 = std::chrono::steady_clock::now();
  go = true;
  for (auto& t : threads) t.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("submitted {} tiny runs from {} clients in {:.3f} s ({} refused)\n", ok.load(), clients, secs,
             failed.load());
  bench::print_figure("CreateRun throughput, 8 clients", ok.load() / secs, "runs/s", 1000, true);
  return failed.load() == 0 ? 0 : 1;
}
