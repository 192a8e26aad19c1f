#include <gtest/gtest.h>

#include "app/session/cli.h"
#include "app/state/state.h"

namespace gd {
namespace {

std::string error_of(std::vector<std::string> args) {
  const CliResult r = parse_cli(args);
  return r.options ? "(ok)" : r.error;
}

TEST(Cli, Defaults) {
  const CliResult r = parse_cli({});
  ASSERT_TRUE(r.options);
  EXPECT_EQ(r.options->width, 1280);
  EXPECT_EQ(r.options->height, 720);
  EXPECT_EQ(r.options->backend, "auto");
  EXPECT_FALSE(r.options->headless);
}

TEST(Cli, Headless) {
  const CliResult r =
      parse_cli({"--headless", "--backend", "osmesa", "--size", "64x48", "--out", "a.png"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->width, 64);
  EXPECT_EQ(r.options->height, 48);
  EXPECT_EQ(r.options->backend, "osmesa");
}

TEST(Cli, Errors) {
  EXPECT_EQ(error_of({"--frobnicate"}), "unknown option '--frobnicate' (see --help)");
  EXPECT_EQ(error_of({"--size", "0x0", "--headless", "--out", "a.png"}),
            "--size '0x0': each side must be from 1 to 8192 pixels");
  EXPECT_EQ(error_of({"--size", "8193x10"}),
            "--size '8193x10': each side must be from 1 to 8192 pixels");
  EXPECT_EQ(error_of({"--size", "100000000x1"}),
            "--size '100000000x1': expected WIDTHxHEIGHT, e.g. 1280x720");
  EXPECT_EQ(error_of({"--size", "-5x3"}), "--size '-5x3': expected WIDTHxHEIGHT, e.g. 1280x720");
  EXPECT_EQ(error_of({"--size"}), "--size needs a value like 1280x720");
  EXPECT_EQ(error_of({"--backend", "vulkan"}), "--backend 'vulkan': expected auto, egl or osmesa");
  EXPECT_EQ(error_of({"--print-state"}), "--print-state needs --script FILE (or --scene N)");
  EXPECT_EQ(error_of({"--headless"}), "--headless needs --out FILE.png or --record FILE");
  EXPECT_EQ(error_of({"--headless", "--out", "a.jpg"}),
            "--out 'a.jpg': the file name must end in .png");
  EXPECT_EQ(error_of({"--out", "a.png"}), "--out is for --headless");
  EXPECT_EQ(error_of({"--model"}), "--model needs a file name");
}

TEST(Cli, Scene) {
  const CliResult r = parse_cli({"--headless", "--scene", "2", "--out", "a.png"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->scene, 2);
  EXPECT_TRUE(r.options->script.empty());
  EXPECT_EQ(parse_cli({}).options->scene, 0);
  EXPECT_EQ(error_of({"--scene", "3", "--print-state"}), "(ok)");
  EXPECT_EQ(error_of({"--scene"}), "--scene needs a lecture scene number");
  for (const char* bad : {"0", "1000", "-1", "2x", "", "0x1"}) {
    const std::string want =
        *bad ? std::string("--scene '") + bad + "': expected a lecture scene number from 1 to 999"
             : "--scene needs a lecture scene number";
    EXPECT_EQ(error_of({"--scene", bad}), want) << bad;
  }
  EXPECT_EQ(error_of({"--scene", "1", "--script", "x.txt"}),
            "--scene and --script do not go together");
}

TEST(Cli, Batch) {
  const CliResult r = parse_cli({"--headless", "--batch", "scenes/", "--out-dir", "out",
                                 "--print-state", "--print-layout", "--time-limit", "2.5"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->batch, "scenes/");
  EXPECT_EQ(r.options->out_dir, "out");
  EXPECT_TRUE(r.options->print_state);
  EXPECT_TRUE(r.options->print_layout);
  EXPECT_DOUBLE_EQ(r.options->time_limit, 2.5);
  EXPECT_EQ(error_of({"--batch", "l.txt"}), "--batch is for --headless");
  EXPECT_EQ(error_of({"--headless", "--batch"}),
            "--batch needs a folder of scripts, a list file or -");
  EXPECT_EQ(error_of({"--headless", "--batch", "l.txt", "--out", "a.png"}),
            "--batch takes its scripts and images from the list: no --script, --scene, --out or "
            "--record");
  EXPECT_EQ(error_of({"--headless", "--batch", "l.txt", "--scene", "1"}),
            "--batch takes its scripts and images from the list: no --script, --scene, --out or "
            "--record");
  EXPECT_EQ(error_of({"--headless", "--out", "a.png", "--out-dir", "d"}),
            "--out-dir is for --batch");
  EXPECT_EQ(error_of({"--headless", "--out", "a.png", "--time-limit", "3"}),
            "--time-limit is for --batch");
  EXPECT_EQ(error_of({"--headless", "--batch", "-", "--time-limit", "0"}),
            "--time-limit '0': expected seconds above 0, up to 3600");
}

TEST(Cli, HelpListsEveryOption) {
  const std::string h = help_text();
  for (const char* opt :
       {"--headless", "--out", "--backend", "--size", "--model", "--script", "--scene",
        "--print-state", "--version", "--help", "--batch", "--out-dir", "--time-limit"})
    EXPECT_NE(h.find(opt), std::string::npos) << opt;
}

TEST(StateJson, HasTheDocumentedFields) {
  DemoState s;
  const std::string j = state_json(s);
  for (const char* field :
       {"\"mode\": \"euler\"", "\"frame\": \"global\"", "\"order\": \"YXZ\"",
        "\"angles_deg\": [0, 0, 0]", "\"matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
        "\"quaternion\": {\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}",
        "\"lock\": {\"measure\": 0, \"locked\": false", "\"orthonormality_error\": 0", "\"det\": 1",
        "\"renormalisations\": 0"})
    EXPECT_NE(j.find(field), std::string::npos) << field << "\n" << j;
}

}  // namespace
}  // namespace gd
