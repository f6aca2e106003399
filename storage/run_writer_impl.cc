#include "storage/run_writer_impl.h"

#include <limits>

namespace fsdyn::storage::detail {

void cut_locked(WriterBuffer& b, WriteQueue& queue, bool backpressure) {
  if (b.t.empty()) return;
  b.cut_any = true;
  auto batch = std::make_shared<ChunkBatch>();
  batch->run_id = b.run_id;
  batch->generation = b.generation;
  batch->t = std::move(b.t);
  batch->v = std::move(b.v);
  b.t.clear();
  b.t.reserve(static_cast<size_t>(b.chunk_samples));
  b.v.assign(static_cast<size_t>(b.channels), {});
  for (auto& col : b.v) col.reserve(static_cast<size_t>(b.chunk_samples));
  WriteOp op;
  op.bytes = batch->bytes();
  op.apply = [batch](WriterState& w) { return op_insert_chunks(w, *batch); };
  std::weak_ptr<WriterBuffer> weak = b.weak_from_this();
  op.done = [weak](const Status& st) {
    if (st.ok()) return;
    if (auto buffer = weak.lock()) {
      std::lock_guard lock(buffer->failure_mu);
      if (buffer->failure.ok()) buffer->failure = st;
    }
  };
  queue.submit(std::move(op), backpressure);  // refused only after close: the samples are then dropped
}

RunWriterImpl::RunWriterImpl(std::shared_ptr<WriteQueue> queue, std::shared_ptr<WriterBuffer> buffer)
    : queue_(std::move(queue)), buffer_(std::move(buffer)) {
  std::lock_guard lock(buffer_->mu);
  buffer_->t.reserve(static_cast<size_t>(buffer_->chunk_samples));
  buffer_->v.assign(static_cast<size_t>(buffer_->channels), {});
  for (auto& col : buffer_->v) col.reserve(static_cast<size_t>(buffer_->chunk_samples));
}

RunWriterImpl::~RunWriterImpl() { flush(true); }

void RunWriterImpl::append_row(double t, const double* values, int count) {
  WriterBuffer& b = *buffer_;
  std::lock_guard lock(b.mu);
  if (b.t.empty()) b.first_row_time = std::chrono::steady_clock::now();
  b.t.push_back(t);
  const int given = count < b.channels ? (count < 0 ? 0 : count) : b.channels;
  for (int c = 0; c < given; ++c) b.v[static_cast<size_t>(c)].push_back(values[c]);
  for (int c = given; c < b.channels; ++c) {
    b.v[static_cast<size_t>(c)].push_back(std::numeric_limits<double>::quiet_NaN());
  }
  samples_ += b.channels;
  if (static_cast<int>(b.t.size()) >= (b.cut_any ? b.chunk_samples : b.first_chunk_samples)) {
    cut_locked(b, *queue_, true);
  }
}

Status RunWriterImpl::status() const {
  std::lock_guard lock(buffer_->failure_mu);
  return buffer_->failure;
}

void RunWriterImpl::flush(bool wait) {
  {
    std::lock_guard lock(buffer_->mu);
    cut_locked(*buffer_, *queue_, true);
  }
  if (wait) queue_->call([](WriterState&) { return Status::Ok(); });  // a barrier: returns after COMMIT
}

}  // namespace fsdyn::storage::detail
