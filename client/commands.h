// The command groups of the `fsdyn` CLI (docs/cli.md), one file each: submit, list/get/cancel/delete
// (cmd_runs.cc), watch, history, examples, rig, plot, compare, export. Each add_*_command registers its
// subcommands on the app; the callback of the one that runs stores the process exit code in `exit_code`:
//   0 success, 1 run failed or cancelled (or an unexpected server error), 2 usage or validation error
//   (every field violation printed, one per line, `field: description`), 3 server unreachable.
//
// Invariants: commands print results on stdout and diagnostics on stderr.
// Thread safety: single-threaded (the CLI's main thread).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "client/call_error.h"
#include "client/connection.h"
#include "fsdyn/v1/runs.pb.h"

namespace fsdyn {
class FieldViolations;
}
namespace fsdyn::results {
struct RunData;
struct Curve;
}  // namespace fsdyn::results

namespace fsdyn::client {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitUnreachable = 3;

struct Globals {
  std::string addr;   // --addr (else FSDYN_ADDR, else 127.0.0.1:7450)
  std::string token;  // --token (else FSDYN_TOKEN)
};

Connection connect(const Globals& g);

// Prints the error on stderr and returns its exit code.
int report(const CallError& error);
// Prints violations ("field: description" lines) on stderr and returns kExitUsage.
int report_violations(const std::vector<FieldViolation>& violations);

// Exit code of a finished run: 0 when SUCCEEDED, 1 otherwise.
int exit_code_of(const fsdyn::v1::Run& run);

// Blocks until the run is terminal (WaitRun, repeated), riding out short server restarts. On success the
// final run is in `run` and the result is OK.
CallError wait_for_run(Connection& conn, const std::string& id, fsdyn::v1::Run& run);

// Follows a run's result stream, drawing the progress bar and latest values of `channels` (all when empty)
// until the last message carries the terminal state; reconnects with after_seq when the stream drops.
// Prints the final run (detail or JSON) and returns the exit code.
int follow_run(Connection& conn, const std::string& id, const std::vector<std::string>& channels, bool json);

void add_submit_command(CLI::App& app, const Globals& g, int& exit_code);
void add_runs_commands(CLI::App& app, const Globals& g, int& exit_code);  // list, get, cancel, delete
void add_watch_command(CLI::App& app, const Globals& g, int& exit_code);
void add_history_command(CLI::App& app, const Globals& g, int& exit_code);
void add_examples_command(CLI::App& app, const Globals& g, int& exit_code);
void add_rig_command(CLI::App& app, const Globals& g, int& exit_code);

// Results commands (issue 9, docs/results.md): plot, compare, export (cmd_plot.cc, cmd_compare.cc,
// cmd_export.cc), and what they share (defined in cmd_plot.cc).
void add_plot_command(CLI::App& app, const Globals& g, int& exit_code);
void add_compare_command(CLI::App& app, const Globals& g, int& exit_code);
void add_export_command(CLI::App& app, const Globals& g, int& exit_code);
// A run's field files (cmd_artifacts.cc): `fsdyn artifacts`, and the calls plot and export share.
void add_artifacts_command(CLI::App& app, const Globals& g, int& exit_code);
CallError fetch_artifact_list(Connection& conn, const std::string& id, fsdyn::v1::ListRunArtifactsResponse* out);
CallError fetch_artifact(Connection& conn, const std::string& id, const std::string& name, std::string* bytes);
// Downloads `names` into `dir` (created); the paths written go to *written.
CallError download_artifacts(Connection& conn, const std::string& id, const std::vector<std::string>& names,
                             const std::string& dir, std::vector<std::string>* written);
// GetRun, then ReadTimeHistory of all its channels without decimation.
CallError fetch_run_data(Connection& conn, const std::string& id, fsdyn::results::RunData* out);
// The results library's violations under the CLI's flag names (run problems under "ID").
std::vector<FieldViolation> to_client(const fsdyn::FieldViolations& v);
// --reference FILE.csv and the curve selection flags.
struct ReferenceArgs {
  std::string file, x, y, where;
};
void add_reference_options(CLI::App* cmd, ReferenceArgs& a);
// Reads and selects the reference curve into *curve; false (and violations) when it cannot.
bool read_reference(const ReferenceArgs& a, std::vector<FieldViolation>& violations, fsdyn::results::Curve* curve);

}  // namespace fsdyn::client
