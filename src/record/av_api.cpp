#include "record/av_api.h"

#include <dlfcn.h>

namespace gd {

namespace {

// The sonames of the headers' major versions (libavcodec.so.59 for FFmpeg 5.1).
#define GD_AV_STR2(x) #x
#define GD_AV_STR(x) GD_AV_STR2(x)
constexpr const char* kSonameAvutil = "libavutil.so." GD_AV_STR(LIBAVUTIL_VERSION_MAJOR);
constexpr const char* kSonameAvcodec = "libavcodec.so." GD_AV_STR(LIBAVCODEC_VERSION_MAJOR);
constexpr const char* kSonameAvformat = "libavformat.so." GD_AV_STR(LIBAVFORMAT_VERSION_MAJOR);
constexpr const char* kSonameSwscale = "libswscale.so." GD_AV_STR(LIBSWSCALE_VERSION_MAJOR);

struct Loaded {
  AvApi api;
  std::string why;  // empty: api is complete
};

// Handles are never closed: the process ends with them, as it would with linked libraries.
void* open_library(const char* soname, std::string& why) {
  void* h = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!h && why.empty()) why = ::dlerror();
  return h;
}

Loaded load() {
  Loaded l;
  void* avutil = open_library(kSonameAvutil, l.why);
  void* avcodec = open_library(kSonameAvcodec, l.why);
  void* avformat = open_library(kSonameAvformat, l.why);
  void* swscale = open_library(kSonameSwscale, l.why);
  if (!l.why.empty()) return l;
#define GD_AV_LOAD(lib, fn)                                        \
  l.api.fn = reinterpret_cast<decltype(&::fn)>(::dlsym(lib, #fn)); \
  if (!l.api.fn && l.why.empty()) l.why = "FFmpeg's lib" #lib " has no " #fn;
  GD_AV_FUNCTIONS(GD_AV_LOAD)
#undef GD_AV_LOAD
  return l;
}

}  // namespace

const AvApi* av_api(std::string* why) {
  static const Loaded loaded = load();
  if (!loaded.why.empty()) {
    if (why) *why = loaded.why;
    return nullptr;
  }
  return &loaded.api;
}

}  // namespace gd
