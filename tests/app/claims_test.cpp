// Every state-dependent sentence the screen shows (app/screen/claims.h) against the numbers it
// talks about, over random orientations, axes and vectors: the words are computed from the
// numbers, so here the numbers are recomputed another way and the words compared with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "app/scenes/script.h"
#include "app/screen/claims.h"
#include "app/screen/hud.h"
#include "core/axis.h"
#include "core/axis_angle.h"
#include "core/euler.h"
#include "core/quaternion_math.h"
#include "core/rate_map.h"

namespace gd {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

glm::dvec3 random_unit(std::mt19937& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    const glm::dvec3 v(n(g), n(g), n(g));
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

glm::dquat about(const glm::dvec3& axis, double radians) {
  const glm::dvec3 s = std::sin(radians / 2) * axis;
  return glm::dquat(std::cos(radians / 2), s.x, s.y, s.z);
}

// The q v note, checked against the real part of q v written out from the lecture's product
// (section 6: w = -(qx vx + qy vy + qz vz) for the pure quaternion (0, v)).
void expect_qv_note(const glm::dquat& q, const glm::dvec3& v, const std::string& what) {
  const SandwichSteps st = sandwich_steps(q, v);
  const double w = -(q.x * v.x + q.y * v.y + q.z * v.z);
  const std::string note = qv_note(st.qv);
  if (std::fabs(std::fabs(w) - kPureTolerance) < 1e-12) return;  // on the band's edge: either
  if (std::fabs(w) <= kPureTolerance) {
    EXPECT_TRUE(starts_with(note, "w = 0: q v is a pure quaternion")) << what << ": " << note;
    // The reason it gives: v is perpendicular to q's axis, or q has no vector part (q = +-1).
    const glm::dvec3 qv3(q.x, q.y, q.z);
    const double sin_half = glm::length(qv3);
    const bool plus_minus_one = sin_half <= std::sqrt(kPureTolerance);
    const bool perpendicular =
        sin_half > 0 && std::fabs(glm::dot(qv3 / sin_half, v)) <= kPureTolerance / sin_half;
    EXPECT_TRUE(plus_minus_one || perpendicular) << what;
  } else {
    EXPECT_EQ(note, "w != 0: not a vector") << what << ": w = " << w;
  }
}

TEST(Claims, QvNoteOverRandomRotationsAndVectors) {
  std::mt19937 g(19);
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi), len(0.1, 4.0);
  int pure = 0, not_pure = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 axis = random_unit(g);
    const glm::dquat q = about(axis, angle(g));
    const glm::dvec3 any = random_unit(g) * len(g);
    // A random vector, one perpendicular to the axis, and one just off perpendicular.
    const glm::dvec3 perp = glm::cross(axis, any);
    const glm::dvec3 off = perp + 1e-3 * axis;
    for (const glm::dvec3& v : {any, perp, off}) {
      expect_qv_note(q, v, "case " + std::to_string(i));
      (std::fabs(sandwich_steps(q, v).qv.w) <= kPureTolerance ? pure : not_pure)++;
    }
    // v perpendicular to the axis: pure for every angle; just off it: not, once sin(t/2) is
    // large enough to lift w = -sin(t/2) (axis . v) above the band.
    if (glm::length(perp) > 1e-3) {
      EXPECT_TRUE(qv_is_pure(sandwich_steps(q, perp).qv)) << i;
      if (std::fabs(q.w) < 0.99) {
        EXPECT_FALSE(qv_is_pure(sandwich_steps(q, off).qv)) << i;
      }
    }
  }
  // q = 1 and q = -1: q v = +-v, pure for every v.
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 v = random_unit(g) * len(g);
    for (double s : {1.0, -1.0}) {
      expect_qv_note(glm::dquat(s, 0, 0, 0), v, "q = +-1");
      EXPECT_TRUE(qv_is_pure(sandwich_steps(glm::dquat(s, 0, 0, 0), v).qv));
    }
  }
  EXPECT_GT(pure, 10000);  // the sweep reached both wordings, many times each
  EXPECT_GT(not_pure, 20000);
}

std::string panel_text(const HudBlock& b) {
  std::string all;
  for (const auto& l : b.lines) all += l.text + "\n";
  return all;
}

// The note as the panel draws it, through the script verbs a lecturer types (the issue's own
// case: `set axis 1 -1 0 90` then `vector 1 1 1` gives q v with w = 0).
TEST(Claims, QvNoteInThePanelFollowsTheState) {
  struct Case {
    const char* script;
    bool pure;
  };
  for (const Case& c : {Case{"vector 1 1 1\n", true},  // q = 1
                        Case{"set axis 1 -1 0 90\nvector 1 1 1\n", true},
                        Case{"set axis 1 0 0 90\nvector 1 1 1\n", false},
                        Case{"set axis 0 0 1 180\nvector 1 1 0\n", true},
                        Case{"set axis 0 0 1 180\nvector 1 1 0.01\n", false}}) {
    DemoState s;
    s.mode = Mode::Quaternion;
    run_script(parse_script(c.script, "claims", Mode::Quaternion), s, nullptr);
    ASSERT_TRUE(s.vector) << c.script;
    const std::string text = panel_text(hud_vector(s, 20.0f));
    EXPECT_EQ(text.find("w = 0: q v is a pure") != std::string::npos, c.pure) << c.script << text;
    EXPECT_EQ(text.find("not a vector") != std::string::npos, !c.pure) << c.script << text;
    for (const auto& l : hud_vector(s, 20.0f).lines)
      EXPECT_LE(l.text.size(), kHudColumns) << l.text;
  }
}

// World axes of the three gimbals, in double: gimbal k turns about its axis carried by the
// gimbals outside it, R_outer ... R_(k-1) e_k (DESIGN.md, "Rings").
glm::dvec3 gimbal_axis(const EulerOrder& o, const EulerAngles& a, int k) {
  glm::dmat3 carried(1.0);
  for (int j = 0; j < k; ++j) carried = carried * axis_rotation<double>(o.axes[j], a[j]);
  return carried * axis_vector<double>(o.axes[k]);
}

double line_angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  const double c = std::fabs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return std::acos(std::min(1.0, c)) * 180.0 / kPi;
}

// The lock sentence: "LOCKED ... parallel" exactly when the outer and inner axles are within
// kLockedDegrees of parallel, "near lock ... almost parallel" within kNearLockDegrees, nothing
// further; the direction it names is perpendicular to every gimbal axis at lock (no gimbal
// rate reaches it) and is the one LockInfo gives the arrow.
TEST(Claims, LockWordingOverRandomAnglesInEveryOrder) {
  std::mt19937 g(1919);
  std::uniform_real_distribution<double> any(-180.0, 180.0), close(-20.0, 20.0);
  int counts[3] = {0, 0, 0};
  for (const EulerOrder& o : all_orders()) {
    for (int i = 0; i < 3000; ++i) {
      const double lock_angle = o.is_proper() ? (i % 2 ? 180.0 : 0.0) : (i % 2 ? 90.0 : -90.0);
      // A third anywhere, the rest within 20 degrees of a lock angle (some exactly at it).
      const double b = i % 3 == 0 ? any(g) : i % 10 == 1 ? lock_angle : lock_angle + close(g);
      const EulerAngles a{any(g), b, any(g)};
      const double apart = line_angle_deg(gimbal_axis(o, a, 0), gimbal_axis(o, a, 2));
      // On a band's edge either wording is right; float rounding decides.
      if (std::fabs(apart - kLockedDegrees) < 1e-6 || std::fabs(apart - kNearLockDegrees) < 1e-6)
        continue;
      const auto claim = lock_claim(o, a, false);
      const std::string pair =
          std::string("outer ") + axis_letter(o.axes[0]) + " and inner " + axis_letter(o.axes[2]);
      const std::string where = o.name() + " b " + std::to_string(b);
      if (apart <= kLockedDegrees) {
        ++counts[0];
        ASSERT_TRUE(claim) << where;
        EXPECT_TRUE(starts_with(*claim, "LOCKED: " + pair + " are parallel")) << *claim;
        const LockInfo lock = lock_info(o, a);
        for (int k = 0; k < 3; ++k)
          EXPECT_GE(line_angle_deg(glm::dvec3(lock.lost), gimbal_axis(o, a, k)),
                    90.0 - kLockedDegrees - 1e-3)
              << where << " gimbal " << k;
        EXPECT_NE(claim->find(direction_text(lock.lost)), std::string::npos) << *claim;
        EXPECT_EQ(*lock_claim(o, a, true), "LOCKED: " + pair + " are parallel");
      } else if (apart <= kNearLockDegrees) {
        ++counts[1];
        ASSERT_TRUE(claim) << where;
        EXPECT_TRUE(starts_with(*claim, "near lock: " + pair + " almost parallel")) << *claim;
      } else {
        ++counts[2];
        EXPECT_FALSE(claim) << where << ": " << *claim;
      }
    }
  }
  for (int c : counts) EXPECT_GT(c, 1000);
}

// "gain: none at lock" only where the gimbal rates reach a plane at most: the map from gimbal
// rates to angular velocity (columns: the three world axes) is singular there.
TEST(Claims, NoGainOnlyWhereTheRatesCannotReachEveryTurn) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> any(-180.0, 180.0), tiny(-1e-5, 1e-5);
  int none = 0, some = 0;
  for (const EulerOrder& o : all_orders()) {
    for (int i = 0; i < 2000; ++i) {
      const double lock_angle = o.is_proper() ? 0.0 : 90.0;
      const double b = i % 2 ? any(g) : lock_angle + (i % 4 ? tiny(g) : 0.0);
      const EulerAngles a{any(g), b, any(g)};
      const double det = std::fabs(glm::determinant(
          glm::dmat3(gimbal_axis(o, a, 0), gimbal_axis(o, a, 1), gimbal_axis(o, a, 2))));
      if (const auto claim = no_gain_claim(o, a, false)) {
        ++none;
        EXPECT_TRUE(starts_with(*claim, "gain: none at lock")) << *claim;
        EXPECT_LE(det, 1e-6) << o.name() << " b " << b;
      } else {
        ++some;
        EXPECT_GT(det, 1e-8) << o.name() << " b " << b;
      }
    }
  }
  EXPECT_GT(none, 500);
  EXPECT_GT(some, 5000);
}

// The complex product's "arg a + b = c": as written, the sum is true, or the sentence gives the
// sum and the angle it wraps to (one full turn apart), over random products.
TEST(Claims, ComplexAnglesAddAsWritten) {
  std::mt19937 g(8);
  std::uniform_real_distribution<double> arg(-179.9, 180.0);
  int wrapped = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = arg(g), b = arg(g);
    double c = std::remainder(a + b, 360.0);
    if (c <= -180.0) c += 360.0;
    const std::string text = angles_add_claim(a, b, c);
    double x = 0, y = 0, z = 0, zz = 0;
    if (std::sscanf(text.c_str(), "arg %lf + %lf = %lf, i.e. %lf", &x, &y, &z, &zz) == 4) {
      ++wrapped;
      EXPECT_NEAR(x + y, z, 0.11) << text;                  // the sum, as written
      EXPECT_NEAR(std::fabs(z - zz), 360.0, 0.11) << text;  // a full turn from the angle
      EXPECT_NEAR(zz, c, 0.05) << text;
    } else {
      ASSERT_EQ(std::sscanf(text.c_str(), "arg %lf + %lf = %lf", &x, &y, &z), 3) << text;
      EXPECT_NEAR(x + y, z, 0.11) << text;
      EXPECT_NEAR(z, c, 0.05) << text;
    }
  }
  EXPECT_GT(wrapped, 1000);
  EXPECT_EQ(angles_add_claim(90.0, 45.0, 135.0), "arg 90.0 + 45.0 = 135.0");
  EXPECT_EQ(angles_add_claim(135.0, 90.0, -135.0), "arg 135.0 + 90.0 = 225.0, i.e. -135.0");
}

// The axis-angle line names an axis only for a rotation; the identity (and anything the HUD
// would print as 0.0 degrees) has none. Over random axes and angles from 0 to 1 degree and up
// to 180; and in the HUD of quaternion mode at rest and after a turn.
TEST(Claims, AxisAngleNamesAnAxisOnlyForARotation) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> small(0.0, 1.0), any(0.0, 180.0);
  int none = 0, some = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 axis = random_unit(g);
    const double deg = i % 2 ? small(g) : any(g);
    const std::string c = axis_angle_claim(axis, deg);
    char printed[32];
    std::snprintf(printed, sizeof printed, "%.1f\xc2\xb0", deg);
    EXPECT_NE(c.find(printed), std::string::npos) << c;
    if (deg < kNoRotationDegrees) {
      EXPECT_TRUE(starts_with(c, "no rotation: no axis")) << c;
      ++none;
    } else {
      glm::dvec3 read(0.0);
      ASSERT_EQ(std::sscanf(c.c_str(), "axis (%lf, %lf, %lf)", &read.x, &read.y, &read.z), 3) << c;
      EXPECT_LE(glm::length(read - axis), 0.01) << c << " for " << deg;  // two decimals each
      ++some;
    }
  }
  EXPECT_GT(none, 10);
  EXPECT_GT(some, 1000);
  const auto hud_text = [](const char* script) {
    DemoState s;
    run_script(parse_script(script, "s", Mode::Euler), s, nullptr);
    std::string t;
    for (const HudLine& l : hud_main(s, Mode::Quaternion, 20.0f, false).lines) t += l.text + "\n";
    return t;
  };
  EXPECT_NE(hud_text("mode quaternion\n").find("no rotation: no axis (0.0\xc2\xb0)\n"),
            std::string::npos);
  EXPECT_NE(hud_text("mode quaternion\nrotate y 40\n").find("axis (0.00, 1.00, 0.00) 40.0"),
            std::string::npos);
}

// A half turn whose w prints as 0.000 (scene 1's step 5: w = -3e-8): the axis is q's own x, y, z
// as printed beside it, not their negative, whichever side of 0 w lies; over random axes.
TEST(Claims, AHalfTurnsAxisHasTheSignOfTheQuaternionPrinted) {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> tiny(-3.9e-4, 3.9e-4);
  for (int i = 0; i < 500; ++i) {
    const glm::dvec3 v = random_unit(g);
    const double w = i == 0 ? -3e-8 : tiny(g);
    const glm::dquat q = glm::normalize(glm::dquat(w, v.x, v.y, v.z));
    const AxisAngle aa = axis_angle(as_printed(q));
    EXPECT_GT(glm::dot(aa.axis, v), 0.999) << w;
    EXPECT_NEAR(aa.degrees, 180.0, 0.05) << w;  // prints as 180.0
    // The same rotation as q, to the printed precision (0.000 and 180.0).
    EXPECT_NEAR(std::fabs(glm::dot(as_printed(q), q)), 1.0, 1e-6);
    EXPECT_LT(std::fabs(as_printed(q).w), 5e-4);
  }
  // Exactly a half turn, and away from one: q's own x, y, z; q as it is.
  EXPECT_GT(glm::dot(axis_angle(as_printed(glm::dquat(0.0, -0.6, 0.8, 0.0))).axis,
                     glm::dvec3(-0.6, 0.8, 0.0)),
            0.999);
  const glm::dquat q = glm::normalize(glm::dquat(-0.2, 0.3, 0.5, 0.7));
  EXPECT_EQ(as_printed(q), q);
}

}  // namespace
}  // namespace gd
