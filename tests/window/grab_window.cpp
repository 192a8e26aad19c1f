// What a window shows on the X server, for the window tests that check an on-screen message:
//
//   grab_window grab WINDOW_ID OUT.png      the window's pixels (XGetImage) as a PNG
//   grab_window changed A.png B.png         where two grabs differ: "N X0 Y0 X1 Y1" (pixels
//                                           that differ and their bounding box; "0" if none)
//   grab_window changed A.png B.png X0 Y0 X1 Y1   the same inside that box (inclusive)
//
// Exit 0 done, 2 cannot (no display, no such window, unreadable PNG, sizes differ).
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "grab_window: %s\n", why.c_str());
  return 2;
}

// The lowest set bit's position and the width of a channel mask, to read any TrueColor layout.
int shift_of(unsigned long mask) {
  int s = 0;
  while (mask != 0 && (mask & 1ul) == 0) {
    mask >>= 1;
    ++s;
  }
  return s;
}

int grab(const char* id_text, const char* out) {
  Display* d = XOpenDisplay(nullptr);
  if (d == nullptr) return fail("cannot open the display");
  const Window w = std::strtoul(id_text, nullptr, 0);
  XWindowAttributes a{};
  if (!XGetWindowAttributes(d, w, &a)) return fail(std::string("no window ") + id_text);
  XImage* img = XGetImage(d, w, 0, 0, static_cast<unsigned>(a.width),
                          static_cast<unsigned>(a.height), AllPlanes, ZPixmap);
  if (img == nullptr) return fail("XGetImage failed (is the window mapped and on screen?)");
  std::vector<unsigned char> rgb(static_cast<size_t>(a.width) * static_cast<size_t>(a.height) * 3);
  const int rs = shift_of(img->red_mask), gs = shift_of(img->green_mask),
            bs = shift_of(img->blue_mask);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      unsigned char* o = &rgb[(static_cast<size_t>(y) * static_cast<size_t>(a.width) + x) * 3];
      o[0] = static_cast<unsigned char>((p & img->red_mask) >> rs);
      o[1] = static_cast<unsigned char>((p & img->green_mask) >> gs);
      o[2] = static_cast<unsigned char>((p & img->blue_mask) >> bs);
    }
  }
  XDestroyImage(img);
  XCloseDisplay(d);
  if (!stbi_write_png(out, a.width, a.height, 3, rgb.data(), a.width * 3))
    return fail(std::string(out) + ": cannot write");
  return 0;
}

// Only pixels inside `box` (x0 y0 x1 y1, inclusive) count; all of them without one.
struct Box {
  int x0 = 0, y0 = 0, x1 = 1 << 30, y1 = 1 << 30;
};

int changed(const char* a_path, const char* b_path, const Box& box) {
  int aw = 0, ah = 0, bw = 0, bh = 0, n = 0;
  unsigned char* a = stbi_load(a_path, &aw, &ah, &n, 3);
  unsigned char* b = stbi_load(b_path, &bw, &bh, &n, 3);
  if (a == nullptr || b == nullptr) return fail("cannot read the PNGs");
  if (aw != bw || ah != bh) return fail("the grabs differ in size");
  long count = 0;
  int x0 = aw, y0 = ah, x1 = -1, y1 = -1;
  for (int y = 0; y < ah; ++y) {
    for (int x = 0; x < aw; ++x) {
      const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(aw) + x) * 3;
      if (x < box.x0 || x > box.x1 || y < box.y0 || y > box.y1) continue;
      if (a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2]) continue;
      ++count;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  }
  stbi_image_free(a);
  stbi_image_free(b);
  if (count == 0) std::printf("0\n");
  else std::printf("%ld %d %d %d %d\n", count, x0, y0, x1, y1);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "grab" && argc == 4) return grab(argv[2], argv[3]);
  if (mode == "changed" && argc == 4) return changed(argv[2], argv[3], Box{});
  if (mode == "changed" && argc == 8) {
    const Box box{std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]), std::atoi(argv[7])};
    return changed(argv[2], argv[3], box);
  }
  std::fprintf(stderr,
               "usage: grab_window grab WINDOW_ID OUT.png | changed A.png B.png [X0 Y0 X1 Y1]\n");
  return 2;
}
