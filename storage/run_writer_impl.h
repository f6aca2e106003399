// The store's RunWriter: buffers rows of one run per channel and hands full chunks (chunk_samples rows) to
// the writer thread as ChunkBatch operations (store.h RunWriter; docs/storage.md "Writing results").
//
// A WriterBuffer is shared between the RunWriter (the run's worker thread) and the store, which cuts partial
// chunks older than flush_interval from its writer thread's tick, and flushes the buffer in finish_run and
// close(). Every cut happens and is submitted under the buffer's mutex, so chunks reach the queue in time
// order and get increasing seq numbers.
// Invariants: t and every v[c] have the same length < chunk_samples between calls.
// Thread safety: RunWriterImpl is used by one thread; WriterBuffer is guarded by its mutex.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "storage/store.h"
#include "storage/write_ops.h"
#include "storage/write_queue.h"

namespace fsdyn::storage::detail {

struct WriterBuffer : std::enable_shared_from_this<WriterBuffer> {
  WriterBuffer(std::string id, uint64_t gen, int n_channels, int chunk, int first_chunk)
      : run_id(std::move(id)),
        generation(gen),
        channels(n_channels),
        chunk_samples(chunk),
        first_chunk_samples(first_chunk > 0 && first_chunk < chunk ? first_chunk : chunk) {}

  const std::string run_id;
  const uint64_t generation;
  const int channels;
  const int chunk_samples;
  const int first_chunk_samples;  // rows of the first chunk (StoreOptions::first_chunk_samples)

  std::mutex mu;  // guards the fields below
  std::vector<double> t;
  std::vector<std::vector<double>> v;
  std::chrono::steady_clock::time_point first_row_time;  // when the oldest buffered row was appended
  bool cut_any = false;                                  // a chunk has been cut (the first one is shorter)

  // The first failed chunk write (set on the writer thread by the op's done callback). Its own mutex: the
  // writer thread must never wait for mu, which a producer holds while it waits for queue space.
  mutable std::mutex failure_mu;
  Status failure;
};

// Submits the buffered rows, if any, as one ChunkBatch. Requires: b.mu held by the caller.
// backpressure: wait for queue space (never on the writer thread itself).
void cut_locked(WriterBuffer& b, WriteQueue& queue, bool backpressure);

class RunWriterImpl : public RunWriter {
 public:
  RunWriterImpl(std::shared_ptr<WriteQueue> queue, std::shared_ptr<WriterBuffer> buffer);
  ~RunWriterImpl() override;  // flush(true): nothing appended is lost by dropping the writer

  void append_row(double t, const double* values, int count) override;
  void flush(bool wait) override;
  int64_t samples_written() const override { return samples_; }
  Status status() const override;

 private:
  std::shared_ptr<WriteQueue> queue_;
  std::shared_ptr<WriterBuffer> buffer_;
  int64_t samples_ = 0;
};

}  // namespace fsdyn::storage::detail
