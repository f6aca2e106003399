#include "server/slurm_status.h"

#include <sstream>

namespace fsdyn::server {
namespace {

constexpr int kCodeCancelled = 1, kCodeAborted = 10, kCodeResourceExhausted = 8, kCodeDeadlineExceeded = 4,
              kCodeUnavailable = 14;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(line);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!line.empty() && line.back() == sep) parts.emplace_back();
  return parts;
}

std::string first_word(const std::string& s) {
  const std::size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return {};
  const std::size_t e = s.find(' ', b);
  return s.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\n')) s.pop_back();
  const std::size_t b = s.find_first_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b);
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

storage::RunError error_of(int code, std::string reason, std::string message, const std::string& slurm_state) {
  storage::RunError e;
  e.code = code;
  e.reason = std::move(reason);
  e.message = std::move(message);
  if (!slurm_state.empty()) e.metadata["slurm_state"] = slurm_state;
  return e;
}

}  // namespace

SlurmPhase slurm_phase(const std::string& raw) {
  const std::string s = first_word(raw);
  if (s == "PENDING" || s == "CONFIGURING" || s == "REQUEUE_HOLD" || s == "RESV_DEL_HOLD") return SlurmPhase::kPending;
  if (s == "COMPLETED") return SlurmPhase::kCompleted;
  if (s == "FAILED" || s == "OUT_OF_MEMORY" || s == "TIMEOUT" || s == "NODE_FAIL" || s == "BOOT_FAIL" ||
      s == "DEADLINE" || s == "SPECIAL_EXIT")
    return SlurmPhase::kFailed;
  if (s == "CANCELLED" || s == "REVOKED") return SlurmPhase::kCancelled;
  if (s == "PREEMPTED" || s == "REQUEUED" || s == "REQUEUE_FED") return SlurmPhase::kRequeued;
  // RUNNING, COMPLETING, SUSPENDED, STOPPED, SIGNALING, STAGE_OUT, RESIZING and anything newer.
  return SlurmPhase::kRunning;
}

std::vector<SlurmTask> parse_squeue(const std::string& out) {
  std::vector<SlurmTask> tasks;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty()) continue;
    const auto f = split(line, '|');
    if (f.size() < 3) continue;
    SlurmTask t;
    t.job = trim(f[0]);
    t.task = trim(f[1]) == "N/A" ? std::string() : trim(f[1]);
    t.state = first_word(f[2]);
    if (f.size() > 3) t.reason = trim(f[3]);
    if (!t.job.empty() && !t.state.empty()) tasks.push_back(std::move(t));
  }
  return tasks;
}

std::vector<SlurmTask> parse_sacct(const std::string& out) {
  std::vector<SlurmTask> tasks;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty()) continue;
    const auto f = split(line, '|');
    if (f.size() < 2) continue;
    const std::string id = trim(f[0]);
    if (id.empty() || id.find('.') != std::string::npos) continue;  // job steps: 1234.batch, 1234.0
    SlurmTask t;
    const std::size_t us = id.find('_');
    t.job = id.substr(0, us);
    if (us != std::string::npos) t.task = id.substr(us + 1);
    t.state = first_word(f[1]);
    if (f.size() > 2) t.reason = "exit " + trim(f[2]);
    if (!t.state.empty()) tasks.push_back(std::move(t));
  }
  return tasks;
}

std::vector<std::string> squeue_command(const std::string& squeue, const std::vector<std::string>& jobs) {
  return {squeue, "--noheader", "--array", "--states=all", "--format=%F|%K|%T|%r", "--jobs=" + join(jobs, ",")};
}

std::vector<std::string> sacct_command(const std::string& sacct, const std::vector<std::string>& jobs) {
  return {sacct, "--noheader", "--parsable2", "--allocations", "--format=JobID,State,ExitCode",
          "--jobs=" + join(jobs, ",")};
}

SlurmConfig parse_scontrol_config(const std::string& out) {
  SlurmConfig c;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (key == "MaxArraySize") {
      try {
        c.max_array_size = std::stoll(value);
      } catch (...) {
      }
    } else if (key == "AccountingStorageType") {
      c.accounting = !value.empty() && value != "accounting_storage/none" && value != "(null)";
    }
  }
  return c;
}

JobVerdict summarize_job(const std::vector<SlurmTask>& tasks) {
  JobVerdict v;
  v.tasks = static_cast<int64_t>(tasks.size());
  if (tasks.empty()) return v;
  // Worst first: requeued, failed, cancelled, completed.
  const SlurmTask* requeued = nullptr;
  const SlurmTask* failed = nullptr;
  const SlurmTask* cancelled = nullptr;
  int64_t failed_count = 0;
  for (const auto& t : tasks) {
    switch (slurm_phase(t.state)) {
      case SlurmPhase::kPending: ++v.pending; break;
      case SlurmPhase::kRunning: ++v.running; break;
      case SlurmPhase::kRequeued: if (!requeued) requeued = &t; break;
      case SlurmPhase::kFailed:
        if (!failed) failed = &t;
        ++failed_count;
        break;
      case SlurmPhase::kCancelled: if (!cancelled) cancelled = &t; break;
      case SlurmPhase::kCompleted:
      case SlurmPhase::kGone: break;
    }
  }
  auto describe = [&](const SlurmTask& t) {
    std::string d = t.task.empty() ? "job " + t.job : "task " + t.task + " of job " + t.job;
    d += " " + t.state;
    if (!t.reason.empty() && t.reason != "None") d += " (" + t.reason + ")";
    return d;
  };
  if (v.running > 0 || v.pending > 0) {
    v.phase = v.running > 0 ? SlurmPhase::kRunning : SlurmPhase::kPending;
    v.state = v.running > 0 ? "RUNNING" : "PENDING";
    return v;
  }
  const SlurmTask* worst = requeued ? requeued : failed ? failed : cancelled;
  if (!worst) {
    v.phase = SlurmPhase::kCompleted;
    v.state = "COMPLETED";
    v.detail = describe(tasks.front());
    return v;
  }
  v.phase = slurm_phase(worst->state);
  v.state = worst->state;
  v.detail = describe(*worst);
  if (worst == failed && failed_count > 1) v.detail += " and " + std::to_string(failed_count - 1) + " more";
  return v;
}

BatchAction decide_batch_action(const storage::RunRecord& run, const JobVerdict& v) {
  BatchAction a;
  if (storage::is_terminal(run.state)) return a;  // the worker ended it (its marker), or the server did
  const std::string job = "batch job " + run.batch_job;
  switch (v.phase) {
    case SlurmPhase::kPending:
    case SlurmPhase::kRunning:
      return a;
    case SlurmPhase::kCompleted:
      a.kind = BatchAction::Kind::kEnd;
      a.error = error_of(kCodeAborted, "NO_COMPLETION_MARKER",
                         job + " ended COMPLETED but its worker recorded no outcome (" + v.detail + ")", v.state);
      return a;
    case SlurmPhase::kFailed: {
      a.kind = BatchAction::Kind::kEnd;
      const int code = v.state == "OUT_OF_MEMORY" ? kCodeResourceExhausted
                       : v.state == "TIMEOUT" || v.state == "DEADLINE" ? kCodeDeadlineExceeded
                       : v.state == "NODE_FAIL" || v.state == "BOOT_FAIL" ? kCodeUnavailable
                                                                           : kCodeAborted;
      a.error = error_of(code, "SLURM_" + v.state, job + " ended " + v.state + " before its worker recorded an outcome (" +
                                                       v.detail + ")", v.state);
      return a;
    }
    case SlurmPhase::kCancelled:
      a.kind = BatchAction::Kind::kEnd;
      if (run.state == storage::RunState::kCancelling) {
        a.state = storage::RunState::kCancelled;
        a.error = error_of(kCodeCancelled, "CANCELLED", "cancelled by request (" + job + " cancelled)", v.state);
      } else {
        a.error = error_of(kCodeAborted, "SLURM_CANCELLED",
                           job + " was cancelled in Slurm (scancel, or its worker was killed) before its worker "
                                 "recorded an outcome (" + v.detail + ")",
                           v.state);
      }
      return a;
    case SlurmPhase::kRequeued:
      if (run.state == storage::RunState::kCancelling) {
        a.kind = BatchAction::Kind::kEnd;
        a.state = storage::RunState::kCancelled;
        a.error = error_of(kCodeCancelled, "CANCELLED", "cancelled by request (" + job + " was " + v.state + ")", v.state);
        return a;
      }
      a.kind = BatchAction::Kind::kRequeue;
      a.note = "requeued as a new attempt: " + job + " was " + v.state + " (" + v.detail + ")";
      return a;
    case SlurmPhase::kGone:
      a.kind = BatchAction::Kind::kEnd;
      if (run.state == storage::RunState::kCancelling) {
        a.state = storage::RunState::kCancelled;
        a.error = error_of(kCodeCancelled, "CANCELLED", "cancelled by request (" + job + " left the queue)", "");
      } else {
        a.error = error_of(kCodeAborted, "BATCH_JOB_LOST", job + " left the queue without a completion marker", "");
      }
      return a;
  }
  return a;
}

}  // namespace fsdyn::server
