// MemoryContext is a SolverContext that keeps everything in memory: for tests, benchmarks and programs that
// use a solver library directly. Not thread-safe beyond the SolverContext contract (request_stop() may be
// called from any thread).
#pragma once

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/common/solver_context.h"

namespace fsdyn {

class MemoryContext final : public SolverContext {
 public:
  void declare_channels(std::vector<ChannelInfo> channels) override { channels_ = std::move(channels); }

  void record(double t, std::span<const double> values) override {
    if (values.size() != channels_.size())
      throw std::logic_error("MemoryContext::record: value count does not match declared channels");
    times_.push_back(t);
    rows_.insert(rows_.end(), values.begin(), values.end());
  }

  void set_summary(SummaryValue value) override {
    for (auto& s : summary_)
      if (s.key == value.key) { s = std::move(value); return; }
    summary_.push_back(std::move(value));
  }

  bool stop_requested() const override { return stop_.load(std::memory_order_relaxed); }
  void request_stop() { stop_.store(true, std::memory_order_relaxed); }

  void report_progress(double sim_time, double fraction, int64_t step) override {
    last_sim_time_ = sim_time;
    last_fraction_ = fraction;
    last_step_ = step;
  }

  std::string artifact_dir() const override { return artifact_dir_; }
  void set_artifact_dir(std::string dir) { artifact_dir_ = std::move(dir); }
  void log(std::string_view message) override { log_.emplace_back(message); }

  // Read-back helpers.
  const std::vector<ChannelInfo>& channels() const { return channels_; }
  std::size_t sample_count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  int channel_index(const std::string& name) const {
    for (std::size_t i = 0; i < channels_.size(); ++i)
      if (channels_[i].name == name) return static_cast<int>(i);
    throw std::out_of_range("MemoryContext: no channel named " + name);
  }
  // Value of channel `name` at sample i.
  double value(const std::string& name, std::size_t i) const {
    return rows_.at(i * channels_.size() + channel_index(name));
  }
  std::vector<double> series(const std::string& name) const {
    std::vector<double> out(times_.size());
    const int c = channel_index(name);
    for (std::size_t i = 0; i < times_.size(); ++i) out[i] = rows_[i * channels_.size() + c];
    return out;
  }
  const std::vector<SummaryValue>& summary() const { return summary_; }
  const SummaryValue& summary(const std::string& key) const {
    for (auto& s : summary_)
      if (s.key == key) return s;
    throw std::out_of_range("MemoryContext: no summary entry " + key);
  }
  const std::vector<std::string>& log_lines() const { return log_; }
  double last_fraction() const { return last_fraction_; }

 private:
  std::vector<ChannelInfo> channels_;
  std::vector<double> times_;
  std::vector<double> rows_;
  std::vector<SummaryValue> summary_;
  std::vector<std::string> log_;
  std::atomic<bool> stop_{false};
  std::string artifact_dir_;
  double last_sim_time_ = 0, last_fraction_ = 0;
  int64_t last_step_ = 0;
};

}  // namespace fsdyn
