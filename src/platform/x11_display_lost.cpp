#include "platform/x11_display_lost.h"

#if GIMBAL_HAVE_X11
#include <X11/Xlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#endif

namespace gd {

#if GIMBAL_HAVE_X11
namespace {

int on_io_error(Display* display) {
  const char* name = display != nullptr ? DisplayString(display) : nullptr;
  char line[256];
  const int n = std::snprintf(line, sizeof line,
                              "gimbal-demo: lost the display %s (the X server closed the "
                              "connection)\n",
                              name != nullptr && name[0] != '\0' ? name : "(unnamed)");
  // snprintf returns the length it wanted; a longer name is cut.
  const size_t len = n > 0 ? std::min(static_cast<size_t>(n), sizeof line - 1) : 0;
  if (len > 0 && ::write(2, line, len) < 0) {
    // Nothing more to do: the process ends either way.
  }
  ::_exit(1);
}

}  // namespace

void exit_when_display_is_lost() { XSetIOErrorHandler(on_io_error); }
#else
void exit_when_display_is_lost() {}
#endif

}  // namespace gd
