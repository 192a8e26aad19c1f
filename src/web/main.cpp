// gimbal-demo in a web page: a WebGL 2 context on the page's canvas, the bundled data from the
// files embedded in the build (/gimbal), and the functions web/page.js calls. The browser's
// animation frames drive WebApp; nothing blocks.
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <glad/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "web/web_app.h"

namespace {

// Where the build embeds assets/ (src/web/CMakeLists.txt); app/session/data_paths.h reads it.
constexpr const char* kDataDir = "/gimbal";
constexpr const char* kCanvas = "#canvas";

std::unique_ptr<gd::WebApp> app;
EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
std::string returned;  // the last string handed to the page (valid until the next call)

const char* hand(std::string s) {
  returned = std::move(s);
  return returned.c_str();
}

void canvas_size(int& w, int& h) {
  if (emscripten_get_canvas_element_size(kCanvas, &w, &h) != EMSCRIPTEN_RESULT_SUCCESS) w = h = 0;
}

// The page's side of what a frame asked for (a PNG, a recording): page.js.
void do_page_actions() {
  for (const gd::WebApp::PageAction& a : app->take_page_actions()) {
    using Kind = gd::WebApp::PageAction::Kind;
    const int kind = a.kind == Kind::SavePng ? 0 : a.kind == Kind::RecordStart ? 1 : 2;
    EM_ASM({ Module.gimbalPageAction($0, UTF8ToString($1)); }, kind, a.name.c_str());
  }
}

void frame() {
  if (!app || emscripten_is_webgl_context_lost(context)) return;
  int w = 0, h = 0;
  canvas_size(w, h);
  if (app->frame(emscripten_get_now() / 1000.0, w, h)) {
    do_page_actions();
    EM_ASM({ Module.gimbalPresented(UTF8ToString($0)); }, app->address().c_str());
  }
}

EM_BOOL on_context_lost(int, const void*, void*) { return EM_TRUE; }

EM_BOOL on_context_restored(int, const void*, void*) {
  try {
    emscripten_webgl_make_context_current(context);
    app->context_restored();
  } catch (const std::exception& e) {
    EM_ASM({ Module.gimbalFailed(UTF8ToString($0)); }, e.what());
  }
  return EM_TRUE;
}

// WebGL 2 cannot map a buffer, and Emscripten emulates it only with -sFULL_ES3 (which also
// emulates client-side arrays, on every draw). render/gpu_mesh.cpp maps a buffer only to write
// all of it once, so that is emulated here: the bytes go to memory, and to the buffer at unmap.
struct MappedBuffer {
  GLenum target = 0;
  GLintptr offset = 0;
  std::vector<unsigned char> bytes;
};
MappedBuffer mapped;

void* GLAD_API_PTR map_buffer_range(GLenum target, GLintptr offset, GLsizeiptr length,
                                    GLbitfield access) {
  if (!(access & GL_MAP_WRITE_BIT) || (access & GL_MAP_READ_BIT) || mapped.target) return nullptr;
  mapped.target = target;
  mapped.offset = offset;
  mapped.bytes.assign(static_cast<size_t>(length), 0);
  return mapped.bytes.data();
}

GLboolean GLAD_API_PTR unmap_buffer(GLenum target) {
  if (target != mapped.target) return GL_FALSE;
  glBufferSubData(target, mapped.offset, static_cast<GLsizeiptr>(mapped.bytes.size()),
                  mapped.bytes.data());
  mapped = MappedBuffer();
  return GL_TRUE;
}

GLADapiproc gl_function(const char* name) {
  if (std::strcmp(name, "glMapBufferRange") == 0)
    return reinterpret_cast<GLADapiproc>(map_buffer_range);
  if (std::strcmp(name, "glUnmapBuffer") == 0) return reinterpret_cast<GLADapiproc>(unmap_buffer);
  return reinterpret_cast<GLADapiproc>(emscripten_webgl_get_proc_address(name));
}

gd::Mods mods(int bits) {
  gd::Mods m;
  m.shift = (bits & 1) != 0;
  m.ctrl = (bits & 2) != 0;
  m.alt = (bits & 4) != 0;
  return m;
}

}  // namespace

extern "C" {

// The page API (web/page.js wraps these as window.gimbal).
EMSCRIPTEN_KEEPALIVE const char* gimbal_run(const char* line) { return hand(app->run(line)); }
EMSCRIPTEN_KEEPALIVE const char* gimbal_script(const char* text, const char* name) {
  return hand(app->run_script(text, name));
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_play(const char* text, const char* name) {
  return hand(app->play(text, name));
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_open(int scene, int step) {
  return hand(app->open(scene, step));
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_load_model(const char* path) {
  return hand(app->load_model(path));
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_state() { return hand(app->state_json()); }
EMSCRIPTEN_KEEPALIVE const char* gimbal_layout() {
  int w = 0, h = 0;
  canvas_size(w, h);
  return hand(app->layout_json(w, h));
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_scene_titles() {
  std::string t;
  for (const std::string& title : app->scene_titles()) t += title + "\n";
  return hand(t);
}
EMSCRIPTEN_KEEPALIVE const char* gimbal_message() { return hand(app->message()); }
EMSCRIPTEN_KEEPALIVE double gimbal_frames() { return static_cast<double>(app->frames()); }
// Page events: event 0 press, 1 repeat, 2 release; mods 1 Shift, 2 Ctrl, 4 Alt.
EMSCRIPTEN_KEEPALIVE void gimbal_key(const char* code, int modbits, int event) {
  const gd::KeyEvent e = event == 0   ? gd::KeyEvent::Press
                         : event == 1 ? gd::KeyEvent::Repeat
                                      : gd::KeyEvent::Release;
  app->key(code, mods(modbits), e);
}
// The mouse or one finger: event 0 press, 1 move, 2 release; button 0 left (a finger), 2 right
// (MouseEvent.button); (x, y) canvas pixels from its top left.
EMSCRIPTEN_KEEPALIVE void gimbal_pointer(int event, int button, int shift, double x, double y) {
  const auto e = event == 0   ? gd::WebApp::PointerEvent::Press
                 : event == 1 ? gd::WebApp::PointerEvent::Move
                              : gd::WebApp::PointerEvent::Release;
  const auto b = button == 0   ? gd::PointerMap::Button::Left
                 : button == 2 ? gd::PointerMap::Button::Right
                               : gd::PointerMap::Button::Other;
  app->pointer(e, b, shift != 0, {x, y});
}
// An orbit by (dx, dy) pixels: two fingers' midpoint.
EMSCRIPTEN_KEEPALIVE void gimbal_drag(double dx, double dy) { app->drag(dx, dy); }
EMSCRIPTEN_KEEPALIVE void gimbal_wheel(double notches) { app->wheel(notches); }
EMSCRIPTEN_KEEPALIVE void gimbal_redraw() { app->redraw(); }
EMSCRIPTEN_KEEPALIVE void gimbal_hold(int on) { app->hold(on != 0); }

}  // extern "C"

int main() {
  setenv("GIMBAL_ASSET_DIR", kDataDir, 1);
  EmscriptenWebGLContextAttributes attrs;
  emscripten_webgl_init_context_attributes(&attrs);
  attrs.majorVersion = 2;
  attrs.minorVersion = 0;
  attrs.alpha = EM_FALSE;
  attrs.antialias = EM_FALSE;  // no MSAA, as the headless goldens
  // The canvas keeps its pixels after a frame: P saves them, and tests read them.
  attrs.preserveDrawingBuffer = EM_TRUE;
  context = emscripten_webgl_create_context(kCanvas, &attrs);
  if (context <= 0) {
    EM_ASM({ Module.gimbalFailed("this browser gives no WebGL 2 context (WebGL 2 is needed)"); });
    return 1;
  }
  emscripten_webgl_make_context_current(context);
  if (!gladLoadGL(gl_function)) {
    EM_ASM({ Module.gimbalFailed("cannot load the WebGL 2 functions"); });
    return 1;
  }
  emscripten_set_webglcontextlost_callback(kCanvas, nullptr, EM_FALSE, on_context_lost);
  emscripten_set_webglcontextrestored_callback(kCanvas, nullptr, EM_FALSE, on_context_restored);
  try {
    app = std::make_unique<gd::WebApp>(std::string(kDataDir) + "/aircraft.glb",
                                       std::string(kDataDir) + "/scenes");
  } catch (const std::exception& e) {
    EM_ASM({ Module.gimbalFailed(UTF8ToString($0)); }, e.what());
    return 1;
  }
  emscripten_set_main_loop(frame, 0, false);
  return 0;
}
