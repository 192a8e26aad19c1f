// The lecture scenes' captions against the state they are shown with: at every step (and at the
// end) of every bundled scene, each number or geometric fact a caption states is read from its
// words and compared with --print-state's JSON for that moment (state_json, the same text).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "app/scenes/lecture_scenes.h"
#include "app/scenes/player.h"
#include "app/scenes/script.h"
#include "app/state/state.h"

namespace gd {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

struct Shown {
  std::string where;  // "01-gimbal-lock.txt step 4"
  std::string caption;
  json state;
};

// Each caption a scene rests on: at every step and at its end.
std::vector<Shown> rests(const SceneFile& f) {
  std::vector<Shown> out;
  DemoState s;
  Player p(load_script(f.path, Mode::Euler));
  const std::string name = f.path.substr(f.path.find_last_of('/') + 1);
  const ScreenshotFn none = [](const DemoState&, const std::string&) {};
  int step = 0;
  while (!p.finished(s)) {
    p.run(s, std::numeric_limits<long long>::max(), none);
    if (p.paused_at_step()) {
      out.push_back(
          {name + " step " + std::to_string(++step), s.caption, json::parse(state_json(s))});
      p.skip(s);
    }
  }
  out.push_back({name + " end", s.caption, json::parse(state_json(s))});
  return out;
}

// Half a unit of the last digit written: "2.7" is right for 2.65 .. 2.75.
double written_tolerance(const std::string& number) {
  const size_t dot = number.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(number.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals) + 1e-9;
}

// A tuple's entry as written: "0.707", "-1", "cos 45", "sin 20°".
double entry_value(std::string e) {
  while (!e.empty() && e.front() == ' ') e.erase(0, 1);
  const std::string deg = "\xc2\xb0";
  if (e.size() >= deg.size() && e.compare(e.size() - deg.size(), deg.size(), deg) == 0)
    e.resize(e.size() - deg.size());
  if (e.rfind("cos ", 0) == 0) return std::cos(std::stod(e.substr(4)) * kPi / 180.0);
  if (e.rfind("sin ", 0) == 0) return std::sin(std::stod(e.substr(4)) * kPi / 180.0);
  return std::stod(e);
}

double entry_tolerance(const std::string& e) {
  if (e.find("cos") != std::string::npos || e.find("sin") != std::string::npos) return 1e-4;
  std::string t = e;
  while (!t.empty() && t.front() == ' ') t.erase(0, 1);
  return written_tolerance(t);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

glm::dvec3 column(const json& m, int c) { return {m[0][c], m[1][c], m[2][c]}; }

double line_angle_deg(glm::dvec3 a, glm::dvec3 b) {
  const double c = std::fabs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return std::acos(std::min(1.0, c)) * 180.0 / kPi;
}

double angle_deg(glm::dvec3 a, glm::dvec3 b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / kPi;
}

glm::dvec3 world_axis(char letter) {
  return {letter == 'X' ? 1.0 : 0.0, letter == 'Y' ? 1.0 : 0.0, letter == 'Z' ? 1.0 : 0.0};
}

// One kind of statement: a pattern in a caption's words and what it says about the state.
struct Rule {
  const char* name;
  std::regex pattern;
  // The state is --print-state's object, with the rest before it as "before" (null at the first).
  std::function<void(const std::smatch&, const json&, const std::string& where)> check;
  // false: a guard for a statement no caption makes now (it once did, falsely)
  bool must_match = true;
};

void expect_near_written(double got, const std::string& written, const std::string& where,
                         const char* what) {
  EXPECT_NEAR(got, std::stod(written), written_tolerance(written))
      << where << ": the caption says " << what << " " << written;
}

std::vector<Rule> rules() {
  std::vector<Rule> r;
  // Euler angles: "b = -90", "b = 82.5°", "a = 30, b = 40, c = 50".
  r.push_back({"angle a/b/c", std::regex(R"(\b([abc]) = (-?[0-9]+(?:\.[0-9]+)?))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 expect_near_written(s["angles_deg"][m[1].str()[0] - 'a'], m[2], w,
                                     m[1].str().c_str());
               }});
  r.push_back({"order and angles",
               std::regex(R"(Order ([XYZ]{3}): R = R.\((-?\d+)\) R.\((-?\d+)\) R.\((-?\d+)\))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 EXPECT_EQ(s["order"], m[1].str()) << w;
                 for (int k = 0; k < 3; ++k)
                   expect_near_written(s["angles_deg"][k], m[k + 2], w, "an angle");
               }});
  r.push_back({"gain", std::regex(R"(gain x ([0-9]+(?:\.[0-9]+)?))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_FALSE(s["rate_gain"].is_null()) << w;
                 expect_near_written(s["rate_gain"], m[1], w, "gain x");
               }});
  r.push_back({"det", std::regex(R"(det R = ([0-9]+(?:\.[0-9]+)?))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 expect_near_written(s["det"], m[1], w, "det R =");
               }});
  r.push_back({"orthonormality", std::regex(R"(\|\|R\^T R - I\|\| = ([0-9]+(?:\.[0-9]+)?))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 expect_near_written(s["orthonormality_error"], m[1], w, "||R^T R - I|| =");
               }});
  // "y to z: 104 deg": the angle between the body's y and z axes (R's columns).
  r.push_back({"body axes apart", std::regex(R"(y to z(?::| at) ([0-9]+) deg)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 expect_near_written(angle_deg(column(s["matrix"], 1), column(s["matrix"], 2)),
                                     m[1], w, "y to z");
               }});
  // "[0 1 0; -1 0 0; 0 0 1]": R row by row.
  r.push_back({"matrix", std::regex(R"(R = [^=\[]*= \[([^\]]*)\])"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 const auto rows = split(m[1], ';');
                 ASSERT_EQ(rows.size(), 3u) << w;
                 for (int i = 0; i < 3; ++i) {
                   std::istringstream in(rows[i]);
                   for (int j = 0; j < 3; ++j) {
                     double v = 0;
                     in >> v;
                     EXPECT_NEAR(s["matrix"][i][j], v, 1e-4) << w << " row " << i;
                   }
                 }
               }});
  // "..., z by -90" after a matrix: the axis-angle of R, signed along that axis.
  r.push_back({"axis by", std::regex(R"(\], ([xyz]) by ([+-]?[0-9]+)$)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 const json& aa = s["axis_angle"];
                 const int k = m[1].str()[0] - 'x';
                 EXPECT_NEAR(std::fabs(static_cast<double>(aa["axis"][k])), 1.0, 1e-4) << w;
                 expect_near_written(
                     static_cast<double>(aa["axis"][k]) * aa["angle_deg"].get<double>(), m[2], w,
                     "by");
               }});
  // "a further 60 deg turn about (1, 1, 0), in the world frame": from the rest before to this
  // one, q <- dq q with dq that turn (the sign of dq is free: q and -q).
  r.push_back(
      {"further turn",
       std::regex(R"(further ([0-9]+) deg turn about \(([^)]*)\), in the world frame)"),
       [](const std::smatch& m, const json& s, const std::string& w) {
         ASSERT_FALSE(s["before"].is_null()) << w;
         const auto e = split(m[2], ',');
         ASSERT_EQ(e.size(), 3u) << w;
         const glm::dvec3 axis =
             glm::normalize(glm::dvec3(entry_value(e[0]), entry_value(e[1]), entry_value(e[2])));
         const auto quat = [](const json& q) { return glm::dquat(q["w"], q["x"], q["y"], q["z"]); };
         const glm::dquat dq =
             quat(s["quaternion"]) * glm::conjugate(quat(s["before"]["quaternion"]));
         const double half = std::stod(m[1]) * kPi / 360.0;
         const double sign = dq.w < 0 ? -1.0 : 1.0;
         EXPECT_NEAR(sign * dq.w, std::cos(half), 1e-5) << w;
         for (int k = 0; k < 3; ++k)
           EXPECT_NEAR(sign * dq[k], std::sin(half) * axis[k], 1e-5) << w << " axis " << k;
         EXPECT_EQ(s["frame"], "global") << w;
       }});
  // "q = (cos 20°, 0, sin 20°, 0)", "-q = (-0.940, 0, -0.342, 0)", "... q = 1".
  r.push_back({"quaternion", std::regex(R"((-?)q = \(([^)]*)\))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 const auto e = split(m[2], ',');
                 ASSERT_EQ(e.size(), 4u) << w;
                 const json& q = s["quaternion"];
                 const char* names[4] = {"w", "x", "y", "z"};
                 for (int i = 0; i < 4; ++i)
                   EXPECT_NEAR(q[names[i]], entry_value(e[i]), entry_tolerance(e[i]))
                       << w << ": " << names[i];
               }});
  r.push_back({"q = 1", std::regex(R"(\bq = 1$)"),
               [](const std::smatch&, const json& s, const std::string& w) {
                 EXPECT_NEAR(s["quaternion"]["w"], 1.0, 1e-6) << w;
               }});
  // The vector panel's numbers: "its w is -0.707", "v' = (1, -1, 1)", "(q v) q^-1 = (0, ...)".
  r.push_back({"q v's w", std::regex(R"(its w is (-?[0-9.]+))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_TRUE(s.contains("vector")) << w;
                 expect_near_written(s["vector"]["qv"]["w"], m[1], w, "w is");
               }});
  r.push_back({"v'", std::regex(R"(v' = \(([^)]*)\))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_TRUE(s.contains("vector")) << w;
                 const auto e = split(m[1], ',');
                 ASSERT_EQ(e.size(), 3u) << w;
                 for (int i = 0; i < 3; ++i)
                   EXPECT_NEAR(s["vector"]["rotated"][i], entry_value(e[i]), entry_tolerance(e[i]))
                       << w;
               }});
  r.push_back({"v as a pure quaternion", std::regex(R"(v = \(([^)]*)\) as the pure quaternion)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_TRUE(s.contains("vector")) << w;
                 const auto e = split(m[1], ',');
                 for (int i = 0; i < 3; ++i)
                   EXPECT_NEAR(s["vector"]["v"][i], entry_value(e[i]), 1e-6) << w;
               }});
  // The interpolation's own angle, from its start (not q's angle from 1, which the HUD gives):
  // "a 127.9° turn from the start", "a 232.1° turn (360 - 127.9)".
  r.push_back({"interpolation angle", std::regex(R"(([0-9]+\.[0-9])\xc2\xb0 turn)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_FALSE(s["last_interpolation"].is_null()) << w;
                 expect_near_written(s["last_interpolation"]["angle_deg"], m[1], w, "an angle of");
               }});
  // Complex mode: "z = 1 + 0i", "|z| 1.5 x 1.414 = 2.12", "90 + 45 = 135", "... = 180 degrees".
  r.push_back({"complex z", std::regex(R"(z = (-?[0-9.]+) \+ (-?[0-9.]+)i)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_TRUE(s.contains("complex")) << w;
                 expect_near_written(s["complex"]["re"], m[1], w, "Re z");
                 expect_near_written(s["complex"]["im"], m[2], w, "Im z");
               }});
  r.push_back({"complex length", std::regex(R"(\|z\| [0-9. x]+= ([0-9.]+))"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 ASSERT_TRUE(s.contains("complex")) << w;
                 expect_near_written(s["complex"]["length"], m[1], w, "|z|");
               }});
  r.push_back({"complex angles add", std::regex(R"(\b([0-9]+) \+ ([0-9]+) = ([0-9]+)\b)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 if (!s.contains("complex")) return;
                 EXPECT_EQ(std::stoi(m[1]) + std::stoi(m[2]), std::stoi(m[3])) << w;
                 const double got =
                     std::fmod(s["complex"]["angle_deg"].get<double>() + 360.0, 360.0);
                 EXPECT_NEAR(got, std::fmod(std::stod(m[3]), 360.0), 0.5) << w;
               }});
  // Gimbal lock: the word LOCKED only at lock, "near lock" only near it.
  r.push_back({"LOCKED", std::regex(R"(\bLOCKED\b)"),
               [](const std::smatch&, const json& s, const std::string& w) {
                 EXPECT_TRUE(s["lock"]["locked"]) << w;
               }});
  // A caption that opens with it speaks of the state shown ("The angles ... swing ... near
  // lock" speaks of the plot's history).
  r.push_back({"near lock", std::regex(R"(^Near(er|est)? lock)"),
               [](const std::smatch&, const json& s, const std::string& w) {
                 EXPECT_TRUE(s["lock"]["near"]) << w;
               }});
  // "outer Y and inner Z axles are parallel": both are the world axis at lock (YXZ: Y).
  r.push_back({"parallel axles",
               std::regex(R"(outer ([XYZ]) and inner ([XYZ]) axles are parallel)"),
               [](const std::smatch& m, const json& s, const std::string& w) {
                 EXPECT_EQ(s["order"].get<std::string>().front(), m[1].str()[0]) << w;
                 EXPECT_EQ(s["order"].get<std::string>().back(), m[2].str()[0]) << w;
                 EXPECT_TRUE(s["lock"]["locked"]) << w;
               }});
  // "spins about its nose": the nose (R's z column) lies along the outer gimbal's world axis.
  r.push_back({"about its nose", std::regex(R"(about its nose)"),
               [](const std::smatch&, const json& s, const std::string& w) {
                 const char outer = s["order"].get<std::string>().front();
                 EXPECT_LE(line_angle_deg(column(s["matrix"], 2), world_axis(outer)), 0.5) << w;
               }});
  // The canopy (R's y column) named with the yellow arrow: they must be the same line.
  r.push_back(
      {"canopy and the lost direction", std::regex(R"(canopy \(yellow\)|yellow\)? canopy)"),
       [](const std::smatch&, const json& s, const std::string& w) {
         const json& l = s["lock"]["lost_direction"];
         EXPECT_LE(line_angle_deg(column(s["matrix"], 1), glm::dvec3(l[0], l[1], l[2])), 0.5)
             << w << ": the yellow arrow is not along the canopy";
       },
       false});
  r.push_back(
      {"frame", std::regex(R"(\((local|global) frame\)|in the (world|global|body|local) frame)"),
       [](const std::smatch& m, const json& s, const std::string& w) {
         const std::string said = m[1].matched ? m[1].str() : m[2].str();
         const std::string want = said == "world" ? "global" : said == "body" ? "local" : said;
         EXPECT_EQ(s["frame"], want) << w;
       }});
  return r;
}

TEST(SceneCaptions, WhatEachCaptionStatesIsWhatTheStateHolds) {
  const std::vector<Rule> all = rules();
  std::map<std::string, int> fired;
  int captions = 0;
  for (const SceneFile& f : list_scenes(GIMBAL_SCENES_DIR)) {
    json before = nullptr;
    for (const Shown& at : rests(f)) {
      ++captions;
      json s = at.state;
      s["before"] = before;
      for (const Rule& r : all) {
        for (std::sregex_iterator it(at.caption.begin(), at.caption.end(), r.pattern), end;
             it != end; ++it) {
          ++fired[r.name];
          SCOPED_TRACE(at.where + ": \"" + at.caption + "\"\n" + at.state.dump());
          r.check(*it, s, at.where);
        }
      }
      before = at.state;
    }
  }
  EXPECT_GT(captions, 40);
  // Every rule found its statement somewhere: none of them can pass by matching nothing.
  for (const Rule& r : all)
    if (r.must_match) {
      EXPECT_GT(fired[r.name], 0) << r.name << " matched no caption";
    }
}

// The captions the lecture hangs on, named: scene 1's lock steps (the sign of b as the HUD prints
// it, and the lost direction rather than the canopy once the roll has moved it).
TEST(SceneCaptions, GimbalLockStepsSayWhatTheHudShows) {
  std::vector<Shown> shown;
  for (const SceneFile& f : list_scenes(GIMBAL_SCENES_DIR))
    if (f.title == "Gimbal lock") shown = rests(f);
  ASSERT_GE(shown.size(), 5u);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(shown[i].where + ": " + shown[i].caption);
    EXPECT_TRUE(shown[i].state["lock"]["locked"]);
    EXPECT_NEAR(shown[i].state["angles_deg"][1], -90.0, 1e-6);  // the HUD's b = -90.0
  }
  // Step 4, after yaw 60 and roll 60: the canopy is 60 degrees from the lost direction, so the
  // caption speaks of the yellow line, with b as the HUD prints it.
  const Shown& s4 = shown[3];
  const json& l = s4.state["lock"]["lost_direction"];
  EXPECT_NEAR(line_angle_deg(column(s4.state["matrix"], 1), glm::dvec3(l[0], l[1], l[2])), 60.0,
              0.1);
  EXPECT_EQ(s4.caption.find("canopy"), std::string::npos) << s4.caption;
  EXPECT_NE(s4.caption.find("-90"), std::string::npos) << s4.caption;
}

}  // namespace
}  // namespace gd
