// A sink that encodes on its own thread, so that drawing the next frame and encoding this one
// overlap (the renderer and the encoder each keep a core busy), and so that a window's redraw is
// not held up by the encoder. At most kQueued frames wait (memory stays flat); add_frame blocks
// while the queue is full. An error on the encoding thread (a full disk, say) aborts the inner
// sink and is thrown by the next add_frame or by finish.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "record/frame_sink.h"

namespace gd {

class ThreadedSink : public FrameSink {
 public:
  static constexpr std::size_t kQueued = 2;

  explicit ThreadedSink(std::unique_ptr<FrameSink> inner);
  ~ThreadedSink() override;

 protected:
  void encode(const std::vector<std::uint8_t>& rgba_bottom_up) override;
  void close_and_rename() override;
  void discard() noexcept override;

 private:
  void work();
  void stop_worker() noexcept;
  void rethrow_failure();  // with the lock held

  std::unique_ptr<FrameSink> inner_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<std::uint8_t>> queue_;
  std::vector<std::vector<std::uint8_t>> spare_;  // encoded frames' buffers, reused (no allocation)
  bool busy_ = false;      // the worker is encoding a frame it took from the queue
  bool closing_ = false;   // no more frames: the worker ends when the queue is empty
  bool stopping_ = false;  // abort: the worker ends now
  std::exception_ptr failure_;
  std::thread worker_;
};

}  // namespace gd
