#include "record/threaded_sink.h"

namespace gd {

ThreadedSink::ThreadedSink(std::unique_ptr<FrameSink> inner)
    : FrameSink(inner->spec()), inner_(std::move(inner)), worker_([this] { work(); }) {}

ThreadedSink::~ThreadedSink() {
  abort();
  stop_worker();
}

void ThreadedSink::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || closing_ || !queue_.empty(); });
    if (stopping_ || failure_ || queue_.empty()) return;  // aborted, failed, or drained
    std::vector<std::uint8_t> frame = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    changed_.notify_all();  // room in the queue
    lock.unlock();
    std::exception_ptr failure;
    try {
      inner_->add_frame(frame);  // aborts the inner sink itself when it throws
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (spare_.size() <= kQueued) spare_.push_back(std::move(frame));
    busy_ = false;
    if (failure) failure_ = failure;
    changed_.notify_all();
  }
}

void ThreadedSink::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

void ThreadedSink::encode(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> copy;
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || queue_.size() < kQueued; });
  rethrow_failure();
  if (!spare_.empty()) {
    copy = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  copy.assign(rgba.begin(), rgba.end());  // within a reused buffer's capacity: no allocation
  lock.lock();
  queue_.push_back(std::move(copy));
  changed_.notify_all();
}

void ThreadedSink::close_and_rename() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    closing_ = true;
    changed_.notify_all();
    changed_.wait(lock, [&] { return failure_ || (queue_.empty() && !busy_); });
    rethrow_failure();
  }
  stop_worker();
  inner_->finish();
}

void ThreadedSink::stop_worker() noexcept {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
}

void ThreadedSink::discard() noexcept {
  stop_worker();  // a frame being encoded is finished first, then nothing more
  inner_->abort();
}

}  // namespace gd
