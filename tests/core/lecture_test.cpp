// Every numbered example of docs/lecture.md, to float rounding.
#include <gtest/gtest.h>

#include <glm/gtx/string_cast.hpp>

#include "core/axis.h"
#include "core/axis_angle.h"
#include "core/matrix_model.h"
#include "core/quaternion_math.h"
#include "core/quaternion_model.h"

namespace gd {
namespace {

// Builds a matrix from rows as the lecture writes it (GLM stores columns).
glm::mat3 rows(float a, float b, float c, float d, float e, float f, float g, float h, float i) {
  return glm::transpose(glm::mat3(a, b, c, d, e, f, g, h, i));
}

void expect_mat_near(const glm::mat3& got, const glm::mat3& want, float tol = 1e-6f) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(got[c][r], want[c][r], tol)
          << "row " << r << " col " << c << "\n got " << glm::to_string(got) << "\nwant "
          << glm::to_string(want);
}

void expect_quat_near(const glm::quat& got, float w, float x, float y, float z, float tol = 1e-6f) {
  EXPECT_NEAR(got.w, w, tol) << format_quat(got, 6);
  EXPECT_NEAR(got.x, x, tol) << format_quat(got, 6);
  EXPECT_NEAR(got.y, y, tol) << format_quat(got, 6);
  EXPECT_NEAR(got.z, z, tol) << format_quat(got, 6);
}

const glm::mat3 kRy = rows(0, 0, -1, 0, 1, 0, 1, 0, 0);       // about y by -90
const glm::mat3 kRx = rows(1, 0, 0, 0, 0, -1, 0, 1, 0);       // about x by +90
const glm::mat3 kRyPrime = rows(0, 0, 1, 0, 1, 0, -1, 0, 0);  // about y by +90

TEST(Lecture, Example31AxisMatrices) {
  expect_mat_near(axis_rotation(Axis::Y, -90), kRy, 0.0f);
  expect_mat_near(axis_rotation(Axis::X, 90), kRx, 0.0f);
  expect_mat_near(axis_rotation(Axis::Y, 90), kRyPrime, 0.0f);
}

TEST(Lecture, Example31GlobalFrame) {
  MatrixModel m;
  m.rotate(Axis::Y, -90, Frame::Global);
  m.rotate(Axis::X, 90, Frame::Global);
  m.rotate(Axis::Y, 90, Frame::Global);
  const glm::mat3 want = rows(0, 1, 0, -1, 0, 0, 0, 0, 1);
  expect_mat_near(m.r(), want);
  expect_mat_near(kRyPrime * kRx * kRy, want);
  expect_mat_near(m.r(), axis_rotation(Axis::Z, -90));  // a rotation about z by -90
}

TEST(Lecture, Example31LocalFrame) {
  MatrixModel m;
  m.rotate(Axis::Y, -90, Frame::Local);
  m.rotate(Axis::X, 90, Frame::Local);
  m.rotate(Axis::Y, 90, Frame::Local);
  const glm::mat3 want = rows(0, -1, 0, 1, 0, 0, 0, 0, 1);
  expect_mat_near(m.r(), want);
  expect_mat_near(kRy * kRx * kRyPrime, want);
  expect_mat_near(m.r(), axis_rotation(Axis::Z, 90));
}

TEST(Lecture, Example31QuaternionAgreesWithMatrix) {
  for (Frame f : {Frame::Global, Frame::Local}) {
    QuaternionModel q;
    MatrixModel m;
    for (auto [axis, deg] : {std::pair{Axis::Y, -90.0}, {Axis::X, 90.0}, {Axis::Y, 90.0}}) {
      q.rotate(axis, deg, f);
      m.rotate(axis, deg, f);
    }
    expect_mat_near(glm::mat3_cast(q.q()), m.r());
    // As axis and angle: 90 degrees about -z (global), about +z (local).
    const double z = f == Frame::Global ? -1.0 : 1.0;
    for (const AxisAngle& aa : {axis_angle(glm::dmat3(m.r())), axis_angle(glm::dquat(q.q()))}) {
      EXPECT_NEAR(aa.axis.x, 0.0, 1e-7);
      EXPECT_NEAR(aa.axis.y, 0.0, 1e-7);
      EXPECT_NEAR(aa.axis.z, z, 1e-7);
      EXPECT_NEAR(aa.degrees, 90.0, 1e-5);  // the float q's rounding, in degrees
    }
    EXPECT_EQ(axis_angle(glm::dmat3(m.r())).degrees, 90.0);  // the matrix is exact
  }
}

TEST(Lecture, Example61Sandwich) {
  const float c = std::cos(glm::radians(45.0f)), s = std::sin(glm::radians(45.0f));
  const glm::quat q(c, s, 0, 0);  // w, x, y, z
  const glm::quat qi(c, -s, 0, 0);
  const glm::quat v(0, 1, 1, 1);
  const glm::quat r = q * v * qi;
  expect_quat_near(r, 0, 1, -1, 1);
  expect_quat_near(hamilton_product(hamilton_product(q, v), qi), 0, 1, -1, 1);
  const glm::vec3 rv = rotate_by_sandwich(q, {1, 1, 1});
  EXPECT_NEAR(rv.x, 1, 1e-6);
  EXPECT_NEAR(rv.y, -1, 1e-6);
  EXPECT_NEAR(rv.z, 1, 1e-6);
  // qi is the inverse of q, and our axis_quat builds the same q (half-angle form).
  expect_quat_near(lecture_inverse(q), qi.w, qi.x, qi.y, qi.z);
  expect_quat_near(axis_quat(Axis::X, 90), c, s, 0, 0);
}

TEST(Lecture, Example61GlmOperator) {
  const float c = std::cos(glm::radians(45.0f)), s = std::sin(glm::radians(45.0f));
  const glm::quat q(c, s, 0, 0);
  const glm::vec4 r = q * glm::vec4(1, 1, 1, 0);
  EXPECT_NEAR(r.x, 1, 1e-6);
  EXPECT_NEAR(r.y, -1, 1e-6);
  EXPECT_NEAR(r.z, 1, 1e-6);
  EXPECT_NEAR(r.w, 0, 1e-6);
}

TEST(Lecture, Example61PrintedOrderIsNamed) {
  // GLM's to_string prints w first in 0.9.9.8; ours names every component.
  const glm::quat r(0, 1, -1, 1);
  EXPECT_EQ(format_quat(r, 0), "w=0 x=1 y=-1 z=1");
  EXPECT_EQ(format_quat(glm::quat(0.70710678f, 0.70710678f, 0, 0)),
            "w=0.707 x=0.707 y=0.000 z=0.000");
}

TEST(Lecture, OneSidedProductIsNotPure) {
  // q v is not a rotated vector: its real part is -sin(t/2) (axis . v).
  const glm::quat q = axis_quat(Axis::X, 90);
  const glm::quat qv = hamilton_product(q, glm::quat(0, 1, 1, 1));
  EXPECT_NEAR(qv.w, -std::sin(glm::radians(45.0f)) * 1.0f, 1e-6);
}

TEST(Lecture, Example62BasisProducts) {
  const glm::quat one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  const auto eq = [](const glm::quat& a, const glm::quat& b) {
    expect_quat_near(a, b.w, b.x, b.y, b.z, 0.0f);
  };
  for (auto mul : {+[](const glm::quat&a, const glm::quat&b) { return a * b; },
                   +[](const glm::quat&a, const glm::quat&b) { return hamilton_product(a, b); }}) {
    eq(mul(i, j), k);
    eq(mul(j, i), -k);
    eq(mul(j, k), i);
    eq(mul(k, j), -i);
    eq(mul(k, i), j);
    eq(mul(i, k), -j);
    eq(mul(i, i), -one);
    eq(mul(j, j), -one);
    eq(mul(k, k), -one);
    eq(mul(mul(i, j), k), -one);  // ijk = -1
    eq(mul(i, mul(j, k)), -one);
    eq(mul(one, i), i);
    eq(mul(i, one), i);
  }
}

TEST(Lecture, InverseTimesQIsIdentity) {
  const glm::quat q(0.3f, -0.5f, 0.2f, 0.9f);  // not unit: the inverse divides by |q|^2
  expect_quat_near(hamilton_product(lecture_inverse(q), q), 1, 0, 0, 0);
  expect_quat_near(hamilton_product(lecture_inverse(q), q), 1, 0, 0, 0);
  const glm::quat g = glm::inverse(q);
  expect_quat_near(lecture_inverse(q), g.w, g.x, g.y, g.z);
}

TEST(Lecture, ComplexNumbersRotateIn2D) {
  // (a+bi)(c+di) = (ac-bd) + (ad+bc)i, and with unit length the angles add: the quaternion
  // restricted to one axis behaves like a complex number of half the angle.
  const glm::quat a = axis_quat(Axis::Z, 30), b = axis_quat(Axis::Z, 50);
  const glm::quat ab = hamilton_product(a, b);
  const glm::quat want = axis_quat(Axis::Z, 80);
  expect_quat_near(ab, want.w, want.x, want.y, want.z);
}

}  // namespace
}  // namespace gd
