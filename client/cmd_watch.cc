// fsdyn watch ID [--channels a,b] [-o table|json]: a live progress bar with ETA and the latest values of the
// chosen channels, from StreamRunResults. A stream that closes is not a finished run
// (docs/reference/service-conventions.md 1.9): only a last message carrying the terminal state ends the watch; otherwise
// the stream is resumed with after_seq = the last sequence number received.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "client/commands.h"
#include "client/run_format.h"

namespace fsdyn::client {

namespace {

// Draws the progress line: rewritten in place on a terminal, at most once a second otherwise.
class ProgressView {
 public:
  ProgressView() : tty_(isatty(STDERR_FILENO) != 0) {}

  void update(const fsdyn::v1::Progress& p, const std::map<std::string, std::string>& latest, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    const auto min_gap = tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
    if (!force && now - last_ < min_gap) return;
    last_ = now;
    const std::string line = format_progress(p, latest);
    if (tty_) {
      std::cerr << "\r\033[K" << line << std::flush;
      drawn_ = true;
    } else {
      std::cerr << line << "\n";
    }
  }
  void finish() {
    if (drawn_) std::cerr << "\n";
    drawn_ = false;
  }

 private:
  bool tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

int follow_run(Connection& conn, const std::string& id, const std::vector<std::string>& channels, bool json) {
  int64_t after_seq = 0;
  std::map<std::string, std::string> latest;
  fsdyn::v1::Progress progress;
  ProgressView view;
  int failures = 0;
  for (;;) {
    fsdyn::v1::StreamRunResultsRequest req;
    req.set_id(id);
    req.set_after_seq(after_seq);
    for (const auto& c : channels) req.add_channels(c);
    auto ctx = conn.context(std::chrono::milliseconds(-1));
    auto reader = conn.runs().StreamRunResults(ctx.get(), req);
    fsdyn::v1::ResultChunk chunk;
    while (reader->Read(&chunk)) {
      failures = 0;
      if (!chunk.channel().empty()) {
        after_seq = std::max(after_seq, chunk.seq());
        // Without --channels, show the first four channels seen, to keep the line short.
        if (!chunk.values().empty() && (!channels.empty() || latest.count(chunk.channel()) || latest.size() < 4))
          latest[chunk.channel()] = fmt::format("{:.4g}", chunk.values(chunk.values_size() - 1));
      }
      if (chunk.has_progress()) progress = chunk.progress();
      if (chunk.has_run() && is_terminal(chunk.run().state())) {
        ctx->TryCancel();
        const fsdyn::v1::Run final_run = chunk.run();
        if (final_run.has_progress()) progress = final_run.progress();
        view.update(progress, latest, /*force=*/true);
        view.finish();
        std::cout << (json ? to_json(final_run) : format_run_detail(final_run));
        return exit_code_of(final_run);
      }
      view.update(progress, latest);
    }
    const grpc::Status s = reader->Finish();
    view.finish();
    if (!s.ok()) {
      CallError e = decode_status(s);
      if (e.code != grpc::StatusCode::UNAVAILABLE || ++failures >= 30) return report(e);
    }
    // Closed without a terminal message: the run may still be live. Check, then resume after after_seq.
    fsdyn::v1::GetRunRequest get;
    get.set_id(id);
    fsdyn::v1::Run run;
    auto gctx = conn.context();
    const grpc::Status gs = conn.runs().GetRun(gctx.get(), get, &run);
    if (gs.ok() && is_terminal(run.state()) && run.last_seq() <= after_seq) {
      std::cout << (json ? to_json(run) : format_run_detail(run));
      return exit_code_of(run);
    }
    if (!gs.ok()) {
      CallError e = decode_status(gs);
      if (e.code != grpc::StatusCode::UNAVAILABLE || ++failures >= 30) return report(e);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(failures > 0 ? 1000 : 50));
  }
}

void add_watch_command(CLI::App& app, const Globals& g, int& exit_code) {
  struct Args {
    std::string id, output = "table";
    std::vector<std::string> channels;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("watch", "follow a run live: progress, ETA, latest values");
  cmd->add_option("ID", a->id, "run id")->required();
  cmd->add_option("--channels", a->channels, "channels whose latest values to show (default: first four)")
      ->delimiter(',');
  cmd->add_option("-o,--output", a->output, "how to print the final run: table or json")
      ->check(CLI::IsMember({"table", "json"}));
  cmd->callback([&g, &exit_code, a] {
    Connection conn = connect(g);
    exit_code = follow_run(conn, a->id, a->channels, a->output == "json");
  });
}

}  // namespace fsdyn::client
