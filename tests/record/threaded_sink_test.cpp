// The encoding thread (record/threaded_sink.h): frames arrive in order, an error on the thread
// comes back to the caller and aborts the inner sink, abort stops it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "record/threaded_sink.h"

namespace gd {
namespace {

struct Log {
  std::vector<int> frames;
  std::atomic<bool> finished{false}, aborted{false};
};

class SlowSink : public FrameSink {
 public:
  SlowSink(Log& log, int fail_at = -1)
      : FrameSink(SinkSpec{"slow.mp4", 2, 1, 30, false}), log_(log), fail_at_(fail_at) {}
  ~SlowSink() override { abort(); }

 protected:
  void encode(const std::vector<std::uint8_t>& rgba) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (rgba[0] == fail_at_) throw RecordError("slow.mp4: cannot write (No space left on device)");
    log_.frames.push_back(rgba[0]);
  }
  void close_and_rename() override { log_.finished = true; }
  void discard() noexcept override { log_.aborted = true; }

 private:
  Log& log_;
  int fail_at_;
};

std::vector<std::uint8_t> frame(int id) { return std::vector<std::uint8_t>(8, std::uint8_t(id)); }

TEST(ThreadedSink, FramesArriveInOrder) {
  Log log;
  ThreadedSink sink(std::make_unique<SlowSink>(log));
  for (int k = 0; k < 20; ++k) sink.add_frame(frame(k));
  sink.finish();
  ASSERT_EQ(log.frames.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(log.frames[static_cast<size_t>(k)], k);
  EXPECT_TRUE(log.finished);
  EXPECT_FALSE(log.aborted);
}

TEST(ThreadedSink, AnErrorOnTheThreadComesBackAndAborts) {
  Log log;
  ThreadedSink sink(std::make_unique<SlowSink>(log, 5));
  std::string what;
  try {
    for (int k = 0; k < 50; ++k) sink.add_frame(frame(k));
    sink.finish();
  } catch (const RecordError& e) {
    what = e.what();
  }
  EXPECT_EQ(what, "slow.mp4: cannot write (No space left on device)");
  EXPECT_TRUE(log.aborted);
  EXPECT_FALSE(log.finished);
  EXPECT_TRUE(sink.done());
  EXPECT_EQ(log.frames.size(), 5u);
}

TEST(ThreadedSink, AnErrorOnTheLastFramesComesBackFromFinish) {
  Log log;
  ThreadedSink sink(std::make_unique<SlowSink>(log, 2));
  sink.add_frame(frame(0));
  sink.add_frame(frame(1));
  sink.add_frame(frame(2));  // queued; fails on the thread after this returns
  EXPECT_THROW(sink.finish(), RecordError);
  EXPECT_TRUE(log.aborted);
}

TEST(ThreadedSink, AbortStopsIt) {
  Log log;
  {
    ThreadedSink sink(std::make_unique<SlowSink>(log));
    for (int k = 0; k < 10; ++k) sink.add_frame(frame(k));
    sink.abort();
    EXPECT_TRUE(log.aborted);
  }
  EXPECT_FALSE(log.finished);
  EXPECT_LE(log.frames.size(), 10u);
}

}  // namespace
}  // namespace gd
