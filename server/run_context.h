// RunContext is the SolverContext of one run executed by the service: samples go to the store's RunWriter
// (chunked, committed by the writer thread), progress to the run's row at most every 250 ms, and the stop flag
// is raised by a cancel, the run's wall-time limit or a server shutdown.
//
// Threading: used by the run's worker thread; StopSignal may be raised from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "solvers/common/solver_context.h"
#include "storage/store.h"

namespace fsdyn::server {

// Why a run was asked to stop. The first reason raised wins. kStorage: its samples can no longer be stored
// (the database is full or failing): the run stops and ends FAILED (docs/operations.md "Full disk").
enum class StopReason { kNone = 0, kCancel = 1, kWallTime = 2, kShutdown = 3, kStorage = 4 };

class StopSignal {
 public:
  void raise(StopReason r) {
    int expected = 0;
    reason_.compare_exchange_strong(expected, static_cast<int>(r));
  }
  StopReason reason() const { return static_cast<StopReason>(reason_.load(std::memory_order_relaxed)); }

 private:
  std::atomic<int> reason_{0};
};

class RunContext final : public SolverContext {
 public:
  RunContext(storage::Store& store, std::string run_id, std::shared_ptr<StopSignal> stop,
             std::chrono::steady_clock::time_point deadline, std::string artifact_dir);
  ~RunContext() override;

  void declare_channels(std::vector<ChannelInfo> channels) override;
  void record(double t, std::span<const double> values) override;
  void set_summary(SummaryValue value) override;
  bool stop_requested() const override;
  void report_progress(double sim_time, double fraction, int64_t step) override;
  std::string artifact_dir() const override { return artifact_dir_; }
  void log(std::string_view message) override;

  // After the solver returned: flushes samples, so that finish_run sees them all.
  void flush();
  const google::protobuf::RepeatedPtrField<fsdyn::v1::SummaryEntry>& summary() const { return summary_; }
  void add_summary(const std::string& key, double number, const std::string& unit);
  int64_t samples_written() const { return writer_ ? writer_->samples_written() : 0; }
  bool channels_declared() const { return writer_ != nullptr; }
  // Ok, or why this run's results are incomplete: the store refused to start them, the solver misused the
  // context (Internal: channels declared twice, a sample before the channels or of the wrong width), or
  // the first failed write of its samples. Any of these also raises the stop (StopReason::kStorage), so the
  // solver ends at its next step instead of computing what cannot be stored.
  Status status() const;

 private:
  storage::Store& store_;
  std::string run_id_;
  std::shared_ptr<StopSignal> stop_;
  std::chrono::steady_clock::time_point deadline_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_progress_{};
  std::string artifact_dir_;
  // Records the first failure and stops the run.
  void fail(Status status);

  std::unique_ptr<storage::RunWriter> writer_;
  std::size_t channel_count_ = 0;
  Status failure_;  // the first refusal or misuse (see status())
  google::protobuf::RepeatedPtrField<fsdyn::v1::SummaryEntry> summary_;
};

}  // namespace fsdyn::server
