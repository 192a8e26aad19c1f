// When the X server goes away under the window (killed, or the connection dropped), Xlib calls
// its I/O error handler and then ends the process. Ours prints one line naming the display and
// ends the process at once with status 1, without exit handlers: the GL driver and GLFW would
// touch the dead connection from them (a hang or a crash), and LeakSanitizer would report all
// that was never freed. PNGs are written under temporary names and renamed, so none is left
// half-written.
#pragma once

namespace gd {

// Installs the handler (process-wide; safe to call again). Does nothing in a build without Xlib.
void exit_when_display_is_lost();

}  // namespace gd
