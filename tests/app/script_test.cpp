#include <gtest/gtest.h>

#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "app/scenes/script.h"

namespace gd {
namespace {

DemoState run(const std::string& text) {
  DemoState s;
  run_script(parse_script(text, "t.txt", Mode::Euler), s, nullptr);
  return s;
}

std::string error_of(const std::string& text) {
  try {
    parse_script(text, "scene.txt", Mode::Euler);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Script, Example31ThroughTheCommandLayer) {
  const DemoState g = run("mode matrix\nframe global\nrotate y -90\nrotate x 90\nrotate y 90\n");
  const glm::mat3 r = g.orientation();
  EXPECT_NEAR(r[1][0], 1.0f, 1e-6);   // row 0 = (0 1 0)
  EXPECT_NEAR(r[0][1], -1.0f, 1e-6);  // row 1 = (-1 0 0)
  EXPECT_NEAR(r[2][2], 1.0f, 1e-6);
  const DemoState l = run("mode matrix\nframe local\nrotate y -90\nrotate x 90\nrotate y 90\n");
  EXPECT_NEAR(l.orientation()[1][0], -1.0f, 1e-6);  // row 0 = (0 -1 0)
  EXPECT_NEAR(l.orientation()[0][1], 1.0f, 1e-6);
}

TEST(Script, CommentsBlankLinesAndEveryCommand) {
  const DemoState s =
      run("# a comment\n\n  order ZYX   # trailing comment\n euler 10 20 30\nturn middle 5\n"
          "turn outer -400\nframe local\nmode quaternion\nrotate x 1\nrepeat 10 rotate z 0.5\n"
          "renormalise off\northonormalise on\nexaggerate 12\nview side\nview 10 20 4\nhud off\n"
          "caption Hello   world  \nmode matrix\n");
  EXPECT_EQ(s.order.name(), "ZYX");
  EXPECT_EQ(s.frame, Frame::Local);
  EXPECT_EQ(s.mode, Mode::Matrix);
  EXPECT_FALSE(s.quat.renormalise_enabled());
  EXPECT_TRUE(s.matrix.orthonormalise_enabled());
  EXPECT_EQ(s.matrix.exaggerate_bits(), 12);
  EXPECT_FALSE(s.hud);
  EXPECT_EQ(s.caption, "Hello   world");
  EXPECT_DOUBLE_EQ(s.camera.yaw_deg, 10.0);
  EXPECT_DOUBLE_EQ(s.camera.distance, 4.0);
}

TEST(Script, TurnWrapsAndAdds) {
  const DemoState s = run("euler 10 20 30\nturn middle 5\nturn outer -200\n");
  EXPECT_DOUBLE_EQ(s.angles[0], 170.0);
  EXPECT_DOUBLE_EQ(s.angles[1], 25.0);
  EXPECT_DOUBLE_EQ(s.angles[2], 30.0);
}

TEST(Script, ModeSwitchKeepsOrientation) {
  const DemoState e = run("euler 30 40 50\n");
  const DemoState q = run("euler 30 40 50\nmode quaternion\n");
  const DemoState m = run("euler 30 40 50\nmode matrix\nmode euler\n");
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(q.orientation()[c][r], e.orientation()[c][r], 1e-6);
      EXPECT_NEAR(m.orientation()[c][r], e.orientation()[c][r], 1e-5);
    }
  EXPECT_NEAR(m.angles[0], 30.0, 1e-3);
  EXPECT_NEAR(m.angles[1], 40.0, 1e-3);
  EXPECT_NEAR(m.angles[2], 50.0, 1e-3);
}

TEST(Script, ResetKeepsSwitches) {
  const DemoState s = run("mode quaternion\nframe local\nrotate x 30\nreset\n");
  EXPECT_EQ(s.frame, Frame::Local);
  EXPECT_EQ(s.mode, Mode::Quaternion);
  EXPECT_NEAR(s.quat.q().w, 1.0f, 0.0f);
}

// Messages that help: a typing slip gets the nearest verbs that work in the mode at hand; a verb
// refused in this mode is told only of verbs that work in it (from the rows); the README's and the
// lecture's words are accepted: frame world|body, 90 with a degree sign.
TEST(Script, MessagesSuggestWhatWorksHere) {
  EXPECT_EQ(error_of("mode quaternion\nrotat y 10\n"),
            "scene.txt:2: unknown command 'rotat' (did you mean 'rotate'?)");
  EXPECT_EQ(error_of("mode matrix\nroatte y 10\n"),
            "scene.txt:2: unknown command 'roatte' (did you mean 'rotate'?)");
  EXPECT_EQ(error_of("eulr 0 90 0\n"),
            "scene.txt:1: unknown command 'eulr' (did you mean 'euler'?)");
  // 'cturn' is one edit from 'cturm' but works only in complex mode: not offered in euler mode.
  EXPECT_EQ(error_of("mode complex\ncturm 90\n"),
            "scene.txt:2: unknown command 'cturm' (did you mean 'cturn'?)");
  EXPECT_EQ(error_of("cturm 90\n"), "scene.txt:1: unknown command 'cturm' (did you mean 'turn'?)");
  // Far from every verb: the whole table.
  EXPECT_NE(error_of("frobnicate\n").find("unknown command 'frobnicate' (known: "),
            std::string::npos);
  // Refused in complex mode: 'turn' and 'euler' do not work there either, so only the mode.
  EXPECT_EQ(error_of("mode complex\nrotate x 10\n"),
            "scene.txt:2: 'rotate' accumulates in quaternion and matrix modes; the mode here is "
            "complex (use 'mode quaternion' first)");
  EXPECT_EQ(error_of("mode complex\nturn outer 10\n"),
            "scene.txt:2: 'turn' sets the gimbal stack, which exists in euler mode; the mode here "
            "is complex (use 'mode euler' first)");
  // Every refusal's hint names only verbs that work in the mode it was refused in.
  for (const Verb* v : verb_table())
    for (Mode m : {Mode::Euler, Mode::Quaternion, Mode::Matrix, Mode::Split, Mode::Complex}) {
      Command c;
      c.verb = v;
      const std::string p = mode_problem(c, m);
      if (p.empty()) continue;
      const std::string hint = p.substr(p.rfind(" (use ") + 6);
      for (size_t at = hint.find('\''); at != std::string::npos; at = hint.find('\'', at)) {
        const size_t end = hint.find('\'', at + 1);
        const std::string named = hint.substr(at + 1, end - at - 1);
        const Verb* alt = find_verb(named.substr(0, named.find(' ')));
        ASSERT_TRUE(alt) << p;
        EXPECT_TRUE(alt->modes & mode_bit(m)) << p;
        at = end + 1;
      }
    }
  // frame world|body, and angles with a degree sign.
  EXPECT_EQ(run("mode quaternion\nframe body\n").frame, Frame::Local);
  EXPECT_EQ(run("mode quaternion\nframe local\nframe world\n").frame, Frame::Global);
  EXPECT_EQ(run("euler 0 90\xc2\xb0 0\n").angles, EulerAngles(0.0, 90.0, 0.0));
  EXPECT_EQ(run("turn outer -30\xc2\xb0\n").angles, EulerAngles(-30.0, 0.0, 0.0));
  EXPECT_NE(error_of("euler 0 \xc2\xb0 0\n").find("bad angle '\xc2\xb0'"), std::string::npos);
  EXPECT_NE(error_of("euler 0 90\xc2\xb0\xc2\xb0 0\n").find("bad angle"), std::string::npos);
}

TEST(Script, ErrorsNameFileLineAndProblem) {
  // The known list is the verb table, in its order.
  std::string known;
  for (const Verb* v : verb_table()) known += std::string(known.empty() ? "" : " ") + v->name;
  EXPECT_EQ(error_of("mode euler\ntwirl x 3\n"),
            "scene.txt:2: unknown command 'twirl' (known: " + known + ")");
  EXPECT_NE(known.find("mode order frame euler turn rotate"), std::string::npos);
  EXPECT_NE(known.find("wait step screenshot"), std::string::npos);
  EXPECT_EQ(error_of("euler 1 2 abc\n"),
            "scene.txt:1: bad angle 'abc': expected degrees, a number up to 1e6");
  EXPECT_EQ(error_of("euler 1 2\n"),
            "scene.txt:1: 'euler' takes 3 arguments (euler OUTER MIDDLE INNER in degrees), got 2");
  EXPECT_EQ(error_of("\n\nrotate x 10\n"),
            "scene.txt:3: 'rotate' accumulates in quaternion and matrix modes; the mode here is "
            "euler (use 'turn' or 'euler', or 'mode quaternion' first)");
  EXPECT_EQ(error_of("mode matrix\nturn outer 3\n"),
            "scene.txt:2: 'turn' sets the gimbal stack, which exists in euler mode; the mode here "
            "is matrix (use 'mode euler' first)");
  EXPECT_NE(error_of("order XYW\n").find("scene.txt:1: bad order 'XYW'"), std::string::npos);
  EXPECT_NE(error_of("mode quaternions\n").find("scene.txt:1: bad mode"), std::string::npos);
  EXPECT_NE(error_of("frame sideways\n")
                .find("scene.txt:1: bad frame 'sideways': expected global or local, world or "
                      "body (or toggle)"),
            std::string::npos);
  EXPECT_NE(error_of("turn side 3\n").find("bad gimbal 'side'"), std::string::npos);
  EXPECT_NE(error_of("mode matrix\nrotate w 3\n").find("scene.txt:2: bad axis 'w'"),
            std::string::npos);
  EXPECT_NE(error_of("mode matrix\nrotate X 3\n").find("bad axis 'X'"), std::string::npos);
  EXPECT_NE(error_of("mode matrix\nrepeat 0 rotate x 3\n").find("bad repeat count '0'"),
            std::string::npos);
  EXPECT_NE(error_of("mode matrix\nrepeat 1000000000 rotate x 3\n").find("bad repeat count"),
            std::string::npos);
  EXPECT_NE(error_of("mode matrix\nrepeat 3 turn outer 3\n").find("repeats only 'rotate'"),
            std::string::npos);
  EXPECT_NE(error_of("renormalise maybe\n").find("bad switch 'maybe'"), std::string::npos);
  EXPECT_NE(error_of("euler nan 0 0\n").find("bad angle 'nan'"), std::string::npos);
  EXPECT_NE(error_of("euler inf 0 0\n").find("bad angle 'inf'"), std::string::npos);
  EXPECT_NE(error_of("euler 0x10 0 0\n").find("bad angle '0x10'"), std::string::npos);
  EXPECT_NE(error_of("euler 1e9 0 0\n").find("bad angle '1e9'"), std::string::npos);
  EXPECT_NE(error_of("reset now\n").find("'reset' takes 0 arguments"), std::string::npos);
  EXPECT_NE(error_of("screenshot a.jpg\n").find("must end in .png"), std::string::npos);
  EXPECT_NE(error_of("view sideways\n").find("bad view 'sideways'"), std::string::npos);
  EXPECT_NE(error_of("view 0 95 3\n").find("bad view pitch '95'"), std::string::npos);
  EXPECT_NE(error_of("exaggerate 2\n").find("bad mantissa bits '2'"), std::string::npos);
  EXPECT_NE(error_of("euler 1 2 3\n\x01\0x\n").find("scene.txt:"), std::string::npos);
}

TEST(Script, ABadLineLaterMeansNothingRuns) {
  // parse_script checks the whole file first; run_script never sees a partial script.
  DemoState s;
  EXPECT_THROW(parse_script("euler 10 20 30\nbogus\n", "s", Mode::Euler), ScriptError);
  EXPECT_EQ(s.angles, EulerAngles(0.0));
}

TEST(Script, ScreenshotNeedsARenderer) {
  const Script sc = parse_script("euler 1 2 3\nscreenshot a.png\n", "s.txt", Mode::Euler);
  EXPECT_EQ(sc.screenshots(), 1);
  DemoState s;
  EXPECT_THROW(run_script(sc, s, nullptr), ScriptError);
  std::vector<std::string> shots;
  DemoState t;
  run_script(sc, t, [&](const DemoState& st, const std::string& p) {
    EXPECT_DOUBLE_EQ(st.angles[2], 3.0);
    shots.push_back(p);
  });
  EXPECT_EQ(shots, std::vector<std::string>{"a.png"});
}

TEST(Script, LoadErrorsNameTheFile) {
  try {
    load_script("/nonexistent/dir/s.txt", Mode::Euler);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/dir/s.txt: cannot open script file (No such file or directory)");
  }
  try {
    load_script("/tmp", Mode::Euler);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "/tmp: cannot read script file: it is a folder");
  }
}

// Devices and pipes have no size; they are read with the same caps as a file.
TEST(Script, DevZeroStopsAtTheFirstNulByte) {
  try {
    load_script("/dev/zero", Mode::Euler);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero:1: not a text file (NUL byte)");
  }
}

TEST(Script, APipeIsRead) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const std::string text = "euler 30 90 0\nturn inner 5\n";
  ASSERT_EQ(write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fds[1]);
  const std::string path = "/dev/fd/" + std::to_string(fds[0]);
  const Script sc = load_script(path, Mode::Euler);
  close(fds[0]);
  EXPECT_EQ(sc.name, path);
  EXPECT_EQ(sc.lines.size(), 2u);
}

TEST(Script, AnEndlessPipeStopsAtTheSizeCap) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  // A writer that never ends: `yes reset | gimbal-demo --script -`.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(fds[0]);
    const std::string line(4096, '#');
    while (write(fds[1], line.data(), line.size()) > 0) {
    }
    _exit(0);
  }
  close(fds[1]);
  try {
    load_script("/dev/fd/" + std::to_string(fds[0]), Mode::Euler);
    ADD_FAILURE() << "an endless pipe was accepted";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(": script file is larger than 4 MiB"), std::string::npos)
        << e.what();
  }
  close(fds[0]);  // the writer gets SIGPIPE / EPIPE and ends
  int status = 0;
  waitpid(child, &status, 0);
}

}  // namespace
}  // namespace gd
