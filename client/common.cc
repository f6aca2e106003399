#include <fmt/format.h>

#include <iostream>
#include <thread>

#include "client/commands.h"
#include "client/run_format.h"

namespace fsdyn::client {

Connection connect(const Globals& g) { return Connection(resolve_options(g.addr, g.token)); }

int report(const CallError& error) {
  std::cerr << format_error(error);
  if (exit_code_for(error) == kExitUnreachable) std::cerr << "(is fsdynd running? see --addr / FSDYN_ADDR)\n";
  return exit_code_for(error);
}

int report_violations(const std::vector<FieldViolation>& violations) {
  for (const auto& v : violations) std::cerr << v.field << ": " << v.description << "\n";
  return kExitUsage;
}

int exit_code_of(const fsdyn::v1::Run& run) {
  return run.state() == fsdyn::v1::Run::SUCCEEDED ? kExitOk : kExitRunFailed;
}

CallError wait_for_run(Connection& conn, const std::string& id, fsdyn::v1::Run& run) {
  // WaitRun is clamped by the server (10 min) and by our deadline; a 30 s wait per call keeps each call
  // short, so a restarted server is noticed soon. Up to ~30 s of UNAVAILABLE is ridden out.
  int unavailable = 0;
  for (;;) {
    fsdyn::v1::WaitRunRequest req;
    req.set_id(id);
    req.mutable_timeout()->set_seconds(30);
    auto ctx = conn.context(std::chrono::milliseconds(40000));
    run.Clear();
    const grpc::Status s = conn.runs().WaitRun(ctx.get(), req, &run);
    if (s.ok()) {
      unavailable = 0;
      if (is_terminal(run.state())) return {};
      continue;
    }
    CallError e = decode_status(s);
    if (e.code == grpc::StatusCode::UNAVAILABLE && ++unavailable < 30) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      continue;
    }
    return e;
  }
}

}  // namespace fsdyn::client
