// fsdyn: the command-line client of fsdynd (docs/cli.md).
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>

#include "solvers/common/heap_reuse.h"
#include "client/commands.h"

int main(int argc, char** argv) {
  fsdyn::keep_large_allocations_mapped();  // big history answers parse into warm heap
  using namespace fsdyn::client;
  CLI::App app{"fsdyn: submit, watch and query simulation runs on an fsdynd server"};
  app.require_subcommand(1);
  Globals g;
  app.add_option("--addr", g.addr, "server address host:port (env FSDYN_ADDR, default 127.0.0.1:7450)");
  app.add_option("--token", g.token, "bearer token (env FSDYN_TOKEN)");
  // TLS files travel to the connection through the environment variables they default to
  // (client/connection.h resolve_options), so every command gets them.
  std::string ca_file, cert_file, key_file;
  app.add_option("--ca-file", ca_file, "PEM CA certificates to verify the server's TLS certificate (env FSDYN_CA_FILE)");
  app.add_option("--cert", cert_file, "PEM client certificate for mTLS (env FSDYN_CERT)");
  app.add_option("--key", key_file, "PEM private key of --cert (env FSDYN_KEY)");
  app.parse_complete_callback([&] {
    if (!ca_file.empty()) setenv("FSDYN_CA_FILE", ca_file.c_str(), 1);
    if (!cert_file.empty()) setenv("FSDYN_CERT", cert_file.c_str(), 1);
    if (!key_file.empty()) setenv("FSDYN_KEY", key_file.c_str(), 1);
  });
  int exit_code = kExitOk;
  add_submit_command(app, g, exit_code);
  add_runs_commands(app, g, exit_code);
  add_watch_command(app, g, exit_code);
  add_history_command(app, g, exit_code);
  add_examples_command(app, g, exit_code);
  add_rig_command(app, g, exit_code);
  add_plot_command(app, g, exit_code);
  add_compare_command(app, g, exit_code);
  add_export_command(app, g, exit_code);
  add_artifacts_command(app, g, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help is success; every other parse problem is a usage error (exit 2), not CLI11's own codes.
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return exit_code;
}
