// --record, --fps and --step-hold on the command line (app/session/cli.h), the request they make,
// and the progress line's text.
#include <gtest/gtest.h>

#include "app/session/cli.h"
#include "record/progress.h"
#include "record/record_scene.h"

namespace gd {
namespace {

std::string error_of(const std::vector<std::string>& args) {
  const CliResult r = parse_cli(args);
  return r.options ? "" : r.error;
}

TEST(RecordCli, OptionsMakeTheRequest) {
  const CliResult r = parse_cli({"--headless", "--record", "a.mp4", "--fps", "24", "--step-hold",
                                 "0.5", "--size", "640x360"});
  ASSERT_TRUE(r.options) << r.error;
  const RecordRequest q = record_request(*r.options);
  EXPECT_EQ(q.sink.path, "a.mp4");
  EXPECT_EQ(q.sink.width, 640);
  EXPECT_EQ(q.sink.height, 360);
  EXPECT_EQ(q.sink.fps, 24);
  EXPECT_FALSE(q.sink.pad_odd);
  EXPECT_EQ(q.timing.fps, 24);
  EXPECT_DOUBLE_EQ(q.timing.step_hold_seconds, 0.5);
  EXPECT_DOUBLE_EQ(q.timing.final_hold_seconds, 2.0);
}

TEST(RecordCli, Defaults) {
  const CliResult r = parse_cli({"--headless", "--record", "frames/"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->fps, 30);
  EXPECT_DOUBLE_EQ(r.options->step_hold, 1.5);
  EXPECT_EQ(r.options->width, 1280);
}

TEST(RecordCli, Errors) {
  EXPECT_EQ(error_of({"--headless", "--record"}),
            "--record needs a file name: OUT.mp4, OUT.webm, OUT.gif or DIR/");
  EXPECT_EQ(error_of({"--record", "a.mp4"}), "--record is for --headless");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--fps", "0"}),
            "--fps '0': expected a whole number of frames a second from 1 to 240");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--fps", "241"}),
            "--fps '241': expected a whole number of frames a second from 1 to 240");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--fps", "29.97"}),
            "--fps '29.97': expected a whole number of frames a second from 1 to 240");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--fps"}), "--fps needs a value");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--step-hold", "-1"}),
            "--step-hold '-1': expected seconds from 0 to 60");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--step-hold", "inf"}),
            "--step-hold 'inf': expected seconds from 0 to 60");
  EXPECT_EQ(error_of({"--headless", "--out", "a.png", "--fps", "30"}), "--fps is for --record");
  EXPECT_EQ(error_of({"--headless", "--out", "a.png", "--step-hold", "1"}),
            "--step-hold is for --record");
  EXPECT_EQ(error_of({"--headless", "--out", "a.png", "--record", "a.mp4"}),
            "--out and --record do not go together (the recording ends on the --out image)");
  EXPECT_EQ(error_of({"--headless", "--record", "a.mp4", "--step-hold", "0"}), "");
}

TEST(RecordCli, HelpListsTheOptions) {
  for (const char* opt : {"--record", "--fps", "--step-hold"})
    EXPECT_NE(help_text().find(opt), std::string::npos) << opt;
}

TEST(Progress, Line) {
  EXPECT_EQ(Progress::line("a.mp4", 120, 1035, 30), "a.mp4: frame 120/1035  4.0/34.5 s   12%");
}

}  // namespace
}  // namespace gd
