// The window recorder's timing (record/timed_recorder.h): irregular window frames in, a constant
// frame rate out. A fake sink records which window frame each output frame is.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "record/timed_recorder.h"

namespace gd {
namespace {

constexpr int kW = 4, kH = 2;

class FakeSink : public FrameSink {
 public:
  FakeSink(int fps, std::vector<int>& got, bool& finished, bool& aborted)
      : FrameSink(SinkSpec{"fake.mp4", kW, kH, fps, true}),
        got_(got),
        finished_(finished),
        aborted_(aborted) {}
  ~FakeSink() override { abort(); }

 protected:
  void encode(const std::vector<std::uint8_t>& rgba) override { got_.push_back(rgba[0]); }
  void close_and_rename() override { finished_ = true; }
  void discard() noexcept override { aborted_ = true; }

 private:
  std::vector<int>& got_;
  bool& finished_;
  bool& aborted_;
};

std::vector<std::uint8_t> frame(int id) {
  return std::vector<std::uint8_t>(kW * kH * 4, static_cast<std::uint8_t>(id));
}

struct Rig {
  std::vector<int> got;
  bool finished = false, aborted = false;
  TimedRecorder rec;
  explicit Rig(int fps) : rec(std::make_unique<FakeSink>(fps, got, finished, aborted)) {}
};

TEST(TimedRecorder, RepeatsAFrameUntilTheNextAndDropsOnesReplacedInBetween) {
  Rig r(10);  // output frames at 0, 0.1, 0.2, ... after the first window frame
  r.rec.add(kW, kH, frame(1), 5.00);
  r.rec.add(kW, kH, frame(2), 5.25);  // shown from 0.25: output 0.0, 0.1, 0.2 are frame 1
  r.rec.add(kW, kH, frame(3), 5.27);  // replaced before 0.3: dropped
  r.rec.add(kW, kH, frame(4), 5.29);
  r.rec.stop(5.50);  // output 0.3 and 0.4 are frame 4; 0.5 is not before the end
  EXPECT_EQ(r.got, (std::vector<int>{1, 1, 1, 4, 4}));
  EXPECT_TRUE(r.finished);
  EXPECT_DOUBLE_EQ(r.rec.seconds(), 0.5);
}

TEST(TimedRecorder, AFrameStampedOnAnOutputTimeIsShownThere) {
  Rig r(10);
  r.rec.add(kW, kH, frame(1), 0.0);
  r.rec.add(kW, kH, frame(2), 0.2);
  r.rec.stop(0.3);
  EXPECT_EQ(r.got, (std::vector<int>{1, 1, 2}));
}

TEST(TimedRecorder, AdvanceWritesTheRepeatsOfAnIdleWindow) {
  Rig r(10);
  r.rec.add(kW, kH, frame(7), 1.0);
  r.rec.advance(1.35);
  EXPECT_EQ(r.got.size(), 4u);  // 0.0 .. 0.3
  r.rec.advance(1.35);
  EXPECT_EQ(r.got.size(), 4u);
  r.rec.stop(1.38);
  EXPECT_EQ(r.got.size(), 4u);
}

TEST(TimedRecorder, AClockThatStepsBackStandsStill) {
  Rig r(10);
  r.rec.add(kW, kH, frame(1), 2.0);
  r.rec.add(kW, kH, frame(2), 2.3);
  r.rec.add(kW, kH, frame(3), 2.1);
  r.rec.stop(2.35);
  EXPECT_EQ(r.got, (std::vector<int>{1, 1, 1, 3}));
}

TEST(TimedRecorder, StoppedAtOnceKeepsOneFrame) {
  Rig r(30);
  r.rec.add(kW, kH, frame(9), 0.0);
  r.rec.stop(0.0);
  EXPECT_EQ(r.got, (std::vector<int>{9}));
  EXPECT_TRUE(r.finished);
}

TEST(TimedRecorder, AResizedWindowEndsTheRecordingWithNoFile) {
  Rig r(30);
  r.rec.add(kW, kH, frame(1), 0.0);
  try {
    r.rec.add(kW + 2, kH, std::vector<std::uint8_t>((kW + 2) * kH * 4), 0.1);
    FAIL() << "no error";
  } catch (const RecordError& e) {
    EXPECT_STREQ(e.what(),
                 "fake.mp4: the window changed size while recording (4x2 to 6x2); the recording "
                 "was removed");
  }
  EXPECT_TRUE(r.aborted);
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.rec.active());
}

TEST(TimedRecorder, StoppedWithNothingDrawnIsAnError) {
  Rig r(30);
  EXPECT_THROW(r.rec.stop(1.0), RecordError);
  EXPECT_TRUE(r.aborted);
}

TEST(TimedRecorder, DestroyedWithoutStopRemovesTheRecording) {
  std::vector<int> got;
  bool finished = false, aborted = false;
  {
    TimedRecorder rec(std::make_unique<FakeSink>(30, got, finished, aborted));
    rec.add(kW, kH, frame(1), 0.0);
  }
  EXPECT_TRUE(aborted);
  EXPECT_FALSE(finished);
}

}  // namespace
}  // namespace gd
