/* LD_PRELOAD shim for the sanitizer run only (.ci/sanitize builds and preloads it): dlclose()
 * leaves the library loaded.
 *
 * Why: Mesa's EGL loader dlopen()s the gallium driver (dri/swrast_dri.so, llvmpipe) and
 * dlclose()s it in eglTerminate. The driver keeps caches in its own static data; once it is
 * unmapped, LeakSanitizer finds those blocks unreferenced and reports them as leaks at exit, with
 * stacks it can no longer name (the code is gone: "<unknown module>", or misattributed to
 * whatever was mapped there later). So they can be neither told apart from ours nor suppressed by
 * library. With the driver kept loaded those blocks are still referenced, as they are in a
 * normal run until exit, and any real leak in a driver keeps a symbolised stack, so that
 * lsan.supp can name the library. Our code never dlclose()s anything itself. */
#include <dlfcn.h>

int dlclose(void *handle) {
  (void)handle;
  return 0;
}
