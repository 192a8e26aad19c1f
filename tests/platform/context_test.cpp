// Headless contexts, the offscreen framebuffer, readback, PNG output of a rendered frame and GL
// error checking. GL tests run once per backend built in and end with "no GL error pending".
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "test_util.h"

namespace gd {

// Names the parameter in test names and logs ("egl"), instead of "4-byte object <01-00 00-00>".
void PrintTo(Backend backend, std::ostream* os) { *os << backend_name(backend); }

namespace {

using test::pixel_at;
using test::Rgba;

std::vector<Backend> built_in_backends() {
  std::vector<Backend> out;
#if GIMBAL_HAVE_EGL
  out.push_back(Backend::Egl);
#endif
#if GIMBAL_HAVE_OSMESA
  out.push_back(Backend::Osmesa);
#endif
  return out;
}

// --- No GL: these run in processes where glad's pointers are null, so any GL call would crash.

TEST(Backend, NamesRoundTrip) {
  for (Backend b : {Backend::Auto, Backend::Egl, Backend::Osmesa}) {
    EXPECT_EQ(parse_backend(backend_name(b)), b) << backend_name(b);
  }
  EXPECT_STREQ(backend_name(Backend::Egl), "egl");
  EXPECT_STREQ(backend_name(Backend::Osmesa), "osmesa");
  EXPECT_STREQ(backend_name(Backend::Auto), "auto");
  EXPECT_EQ(parse_backend("EGL"), std::nullopt);
  EXPECT_EQ(parse_backend(""), std::nullopt);
  EXPECT_EQ(parse_backend("glfw"), std::nullopt);
}

TEST(Backend, MissingBackendIsAnErrorNotAFallback) {
#if !GIMBAL_HAVE_OSMESA
  try {
    create_headless_context(Backend::Osmesa);
    ADD_FAILURE() << "no ContextError";
  } catch (const ContextError& e) {
    EXPECT_STREQ(e.what(),
                 "osmesa: this build has no OSMesa backend (Mesa >= 25.1 removed it); use "
                 "--backend egl");
  }
#endif
#if !GIMBAL_HAVE_EGL
  try {
    create_headless_context(Backend::Egl);
    ADD_FAILURE() << "no ContextError";
  } catch (const ContextError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("egl: this build has no EGL backend", 0), 0u) << e.what();
  }
#endif
#if GIMBAL_HAVE_EGL && GIMBAL_HAVE_OSMESA
  GTEST_SKIP() << "both backends are built in";
#endif
}

TEST(OffscreenSize, RejectedBeforeAnyGlCall) {
  EXPECT_THROW(Offscreen(0, 0), std::invalid_argument);
  EXPECT_THROW(Offscreen(9000, 10), std::invalid_argument);
  EXPECT_THROW(Offscreen(10, 9000), std::invalid_argument);
  EXPECT_THROW(Offscreen(-1, 5), std::invalid_argument);
  try {
    Offscreen(9000, 10);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "offscreen size 9000x10: each side must be 1..8192");
  }
  EXPECT_NO_THROW(Offscreen::validate_size(1, 8192));
}

// --- GL, once per backend.

class GlTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    try {
      context_ = create_headless_context(GetParam());
    } catch (const ContextError& e) {
      GTEST_SKIP() << e.what();
    }
  }
  void TearDown() override {
    if (context_) {
      EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "GL error pending";
    }
    context_.reset();
  }
  std::unique_ptr<GlContext> context_;
};

std::string backend_param_name(const ::testing::TestParamInfo<Backend>& info) {
  return backend_name(info.param);
}

TEST_P(GlTest, GivesCoreContextOfAtLeast33) {
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << profile;

  const std::string description = context_->description();
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  EXPECT_NE(description.find(renderer), std::string::npos) << description;
  EXPECT_NE(description.find(version), std::string::npos) << description;
  std::printf("[ context  ] %s: %s\n", backend_name(GetParam()), description.c_str());
  EXPECT_NE(context_->proc_address()("glClear"), nullptr);
  EXPECT_EQ(context_->proc_address()("glClear"), context_->proc_address()("glClear"));
}

// The scene of the readback tests: a 64x32 target cleared to kClear with a kRect rectangle at
// x 8..23, y 0..7 in GL coordinates, i.e. touching the BOTTOM edge.
constexpr int kW = 64, kH = 32;
constexpr int kRectX = 8, kRectY = 0, kRectW = 16, kRectH = 8;
constexpr Rgba kClear{51, 102, 153, 255};
constexpr Rgba kRect{255, 128, 0, 255};

bool in_rect(int x, int gl_y) {
  return x >= kRectX && x < kRectX + kRectW && gl_y >= kRectY && gl_y < kRectY + kRectH;
}

void draw_scene(Offscreen& target) {
  target.bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(kClear.r / 255.0f, kClear.g / 255.0f, kClear.b / 255.0f, kClear.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(kRectX, kRectY, kRectW, kRectH);
  glClearColor(kRect.r / 255.0f, kRect.g / 255.0f, kRect.b / 255.0f, kRect.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  gl_check("drawing the test scene");
}

// Every pixel of a bottom-up readback; counts mismatches rather than flooding the log.
void expect_scene_bottom_up(const std::vector<std::uint8_t>& rgba) {
  ASSERT_EQ(rgba.size(), static_cast<std::size_t>(kW * kH * 4));
  int wrong = 0;
  for (int row = 0; row < kH; ++row) {
    for (int x = 0; x < kW; ++x) {
      const Rgba want = in_rect(x, row) ? kRect : kClear;
      const Rgba got = pixel_at(rgba, kW, x, row);
      if (!(got == want) && wrong++ < 5) {
        ADD_FAILURE() << "readback row " << row << " x " << x << ": " << test::to_string(got)
                      << ", want " << test::to_string(want);
      }
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST_P(GlTest, ReadbackRowZeroIsTheBottom) {
  Offscreen target(kW, kH);
  draw_scene(target);
  const std::vector<std::uint8_t> rgba = target.read_rgba();
  expect_scene_bottom_up(rgba);
  EXPECT_EQ(pixel_at(rgba, kW, kRectX, 0), kRect) << "row 0 is the bottom: the rectangle is there";
  EXPECT_EQ(pixel_at(rgba, kW, kRectX, kH - 1), kClear);
}

TEST_P(GlTest, PngIsTopDownWithTheFlipDoneOnce) {
  Offscreen target(kW, kH);
  draw_scene(target);
  test::TempDir dir;
  write_png(dir.file("scene.png"), kW, kH, target.read_rgba());
  EXPECT_EQ(dir.files(), std::vector<std::string>{"scene.png"});

  const test::Image png = test::read_png(dir.file("scene.png"));
  ASSERT_EQ(png.width, kW) << png.error;
  ASSERT_EQ(png.height, kH);
  int wrong = 0;
  for (int row = 0; row < kH; ++row) {  // PNG row 0 is the top of the image
    for (int x = 0; x < kW; ++x) {
      const Rgba want = in_rect(x, kH - 1 - row) ? kRect : kClear;
      if (!(pixel_at(png.rgba, kW, x, row) == want)) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(pixel_at(png.rgba, kW, kRectX, kH - 1), kRect) << "the rectangle is at the bottom";
  EXPECT_EQ(pixel_at(png.rgba, kW, kRectX, 0), kClear);
}

TEST_P(GlTest, OffscreenResizes) {
  Offscreen target(kW, kH);
  target.resize(17, 5);
  EXPECT_EQ(target.width(), 17);
  EXPECT_EQ(target.height(), 5);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<std::uint8_t> rgba = target.read_rgba();
  ASSERT_EQ(rgba.size(), 17u * 5u * 4u);
  EXPECT_EQ(pixel_at(rgba, 17, 16, 4), (Rgba{255, 0, 0, 255}));
  EXPECT_THROW(target.resize(0, 5), std::invalid_argument);
  EXPECT_EQ(target.width(), 17);
  target.resize(kW, kH);
  draw_scene(target);
  expect_scene_bottom_up(target.read_rgba());
}

TEST_P(GlTest, ReadbackLeavesPackStateAlone) {
  Offscreen target(4, 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  const std::vector<std::uint8_t> rgba = target.read_rgba();
  GLint alignment = 0;
  glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  EXPECT_EQ(alignment, 8);
  EXPECT_EQ(rgba.size(), 4u * 3u * 4u);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

TEST_P(GlTest, GlCheckThrowsNamesTheErrorAndClearsIt) {
  EXPECT_NO_THROW(gl_check("nothing"));
  glEnable(0x1234);         // not a capability: GL_INVALID_ENUM
  glBindBuffer(0x5678, 0);  // not a target: a second GL_INVALID_ENUM, reported once
  try {
    gl_check("glEnable(0x1234)");
    ADD_FAILURE() << "gl_check did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("GL error GL_INVALID_ENUM after glEnable(0x1234)", 0), 0u)
        << e.what();
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "gl_check drained the errors";
  EXPECT_NO_THROW(gl_check("after draining"));
}

TEST_P(GlTest, DebugCallbackRecordsADeliberateError) {
  if (!enable_gl_debug_output(false))
    GTEST_SKIP() << "no GL_KHR_debug on " << context_->description();
  gl_debug_reset();
  glEnable(0x1234);
  EXPECT_EQ(gl_debug_error_count(), 1);
  EXPECT_NE(gl_debug_last_message().find("GL_INVALID_ENUM"), std::string::npos)
      << gl_debug_last_message();
  try {
    gl_check("glEnable(0x1234)");
    ADD_FAILURE() << "gl_check did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("GL error GL_INVALID_ENUM after glEnable(0x1234) (debug: ", 0), 0u)
        << what;
    std::printf("[ gl_check ] %s\n", what.c_str());
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // Valid calls record nothing more (notifications are ignored).
  Offscreen target(8, 8);
  draw_scene(target);
  EXPECT_EQ(gl_debug_error_count(), 1);
}

INSTANTIATE_TEST_SUITE_P(Backends, GlTest, ::testing::ValuesIn(built_in_backends()),
                         backend_param_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GlTest);

// --- Backend choice and several contexts in one process.

TEST(Headless, AutoPrefersEgl) {
  std::unique_ptr<GlContext> context;
  try {
    context = create_headless_context(Backend::Auto);
  } catch (const ContextError& e) {
    GTEST_SKIP() << e.what();
  }
  const std::string description = context->description();
#if GIMBAL_HAVE_EGL
  EXPECT_EQ(description.rfind("EGL", 0), 0u) << description;
#else
  EXPECT_EQ(description.rfind("OSMesa", 0), 0u) << description;
#endif
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "GL error pending";
}

// Renders the test scene on the current context and checks it.
[[maybe_unused]] void render_and_check(const char* what) {
  SCOPED_TRACE(what);
  Offscreen target(kW, kH);
  draw_scene(target);
  expect_scene_bottom_up(target.read_rgba());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "GL error pending";
}

TEST(Headless, BothBackendsOneAfterTheOther) {
#if GIMBAL_HAVE_EGL && GIMBAL_HAVE_OSMESA
  try {
    for (Backend b : {Backend::Egl, Backend::Osmesa, Backend::Egl}) {
      auto context = create_headless_context(b);
      render_and_check(backend_name(b));
    }
  } catch (const ContextError& e) {
    GTEST_SKIP() << e.what();
  }
#else
  GTEST_SKIP() << "needs both EGL and OSMesa built in";
#endif
}

// Two live contexts of different backends: make_current() must repoint glad at the right one.
TEST(Headless, BothBackendsAliveSwitchingWithMakeCurrent) {
#if GIMBAL_HAVE_EGL && GIMBAL_HAVE_OSMESA
  std::unique_ptr<GlContext> egl, osmesa;
  try {
    egl = create_headless_context(Backend::Egl);
    osmesa = create_headless_context(Backend::Osmesa);
  } catch (const ContextError& e) {
    GTEST_SKIP() << e.what();
  }
  render_and_check("osmesa, just created");
  egl->make_current();
  render_and_check("egl after make_current");
  osmesa->make_current();
  render_and_check("osmesa after make_current");

  // The clear colour is per-context state: it tells which context GL calls really reach.
  auto clear_red = [] {
    GLfloat c[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
    return c[0];
  };
  glClearColor(0.25f, 0, 0, 1);  // on osmesa's
  egl->make_current();
  glClearColor(0.75f, 0, 0, 1);  // on egl's
  osmesa->make_current();
  EXPECT_EQ(clear_red(), 0.25f) << "osmesa's context, not egl's";
  egl->make_current();
  EXPECT_EQ(clear_red(), 0.75f) << "egl's context, not osmesa's";
  osmesa.reset();  // destroying a context that is not current leaves the current one alone
  EXPECT_EQ(clear_red(), 0.75f);
  render_and_check("egl after destroying osmesa");
#else
  GTEST_SKIP() << "needs both EGL and OSMesa built in";
#endif
}

TEST(Headless, TwoEglContextsShareOneDisplay) {
#if GIMBAL_HAVE_EGL
  std::unique_ptr<GlContext> first, second;
  try {
    first = create_headless_context(Backend::Egl);
    second = create_headless_context(Backend::Egl);
  } catch (const ContextError& e) {
    GTEST_SKIP() << e.what();
  }
  second.reset();  // must not terminate the display under the first context
  first->make_current();
  render_and_check("first EGL context after the second went");
#else
  GTEST_SKIP() << "needs EGL built in";
#endif
}

}  // namespace
}  // namespace gd
