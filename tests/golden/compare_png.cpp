// compare_png ACTUAL GOLDEN DIFF [--tolerance N] [--max-share F] [--max-mean F]
//             [--region LEFT,TOP,RIGHT,BOTTOM]   (compare only that part, pixels from the top left)
//
// Golden-image comparison with three numbers (tests/golden/README.md): a per-channel tolerance
// per pixel, the share of pixels allowed beyond it, and a bound on the mean absolute error over
// all channels. On a mismatch writes DIFF (the golden in grey, differing pixels in magenta, scaled
// by how far off they are) and prints the figures. Exit 0 match, 1 mismatch, 2 cannot compare.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace {

struct Img {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGBA8
};

bool load(const char* path, Img& img) {
  int n = 0;
  unsigned char* p = stbi_load(path, &img.w, &img.h, &n, 4);
  if (!p) {
    std::fprintf(stderr, "compare_png: %s: cannot read PNG (%s)\n", path, stbi_failure_reason());
    return false;
  }
  img.px.assign(p, p + static_cast<size_t>(img.w) * static_cast<size_t>(img.h) * 4);
  stbi_image_free(p);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: compare_png ACTUAL GOLDEN DIFF [--tolerance N] [--max-share F] "
                 "[--max-mean F]\n");
    return 2;
  }
  int tolerance = 0;
  double max_share = 0.0, max_mean = 0.0;
  int region[4] = {0, 0, 1 << 30, 1 << 30};
  for (int i = 4; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--tolerance") tolerance = std::atoi(argv[i + 1]);
    else if (k == "--max-share") max_share = std::atof(argv[i + 1]);
    else if (k == "--max-mean") max_mean = std::atof(argv[i + 1]);
    else if (k == "--region") {
      if (std::sscanf(argv[i + 1], "%d,%d,%d,%d", &region[0], &region[1], &region[2], &region[3]) !=
          4) {
        std::fprintf(stderr, "compare_png: --region wants LEFT,TOP,RIGHT,BOTTOM\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "compare_png: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  Img a, g;
  if (!load(argv[1], a) || !load(argv[2], g)) return 2;
  if (a.w != g.w || a.h != g.h) {
    std::fprintf(stderr, "compare_png: size differs: actual %dx%d, golden %dx%d\n", a.w, a.h, g.w,
                 g.h);
    return 1;
  }
  // Outside the region both images count as equal.
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x)
      if (x < region[0] || x >= region[2] || y < region[1] || y >= region[3])
        for (int c = 0; c < 4; ++c) {
          const size_t i = (static_cast<size_t>(y) * a.w + x) * 4 + c;
          a.px[i] = g.px[i];
        }
  const size_t pixels = static_cast<size_t>(a.w) * static_cast<size_t>(a.h);
  size_t beyond = 0;
  double sum = 0.0;
  int worst = 0;
  std::vector<unsigned char> diff(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    int d = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = std::abs(int(a.px[p * 4 + c]) - int(g.px[p * 4 + c]));
      d = std::max(d, e);
      sum += e;
    }
    worst = std::max(worst, d);
    const bool off = d > tolerance;
    beyond += off;
    const unsigned char grey =
        static_cast<unsigned char>((g.px[p * 4] + g.px[p * 4 + 1] + g.px[p * 4 + 2]) / 3 / 3);
    const unsigned char hot = static_cast<unsigned char>(std::min(255, 96 + d * 4));
    diff[p * 4 + 0] = off ? hot : grey;
    diff[p * 4 + 1] = off ? 0 : grey;
    diff[p * 4 + 2] = off ? hot : grey;
    diff[p * 4 + 3] = 255;
  }
  const double share = static_cast<double>(beyond) / static_cast<double>(pixels);
  const double mean = sum / static_cast<double>(pixels * 4);
  const bool ok = share <= max_share && mean <= max_mean;
  std::printf(
      "compare_png: %s: %zu of %zu pixels beyond %d (share %.6f, allowed %.6f), mean abs "
      "error %.5f (allowed %.5f), worst channel difference %d: %s\n",
      argv[1], beyond, pixels, tolerance, share, max_share, mean, max_mean, worst,
      ok ? "match" : "MISMATCH");
  if (!ok) {
    if (!stbi_write_png(argv[3], a.w, a.h, 4, diff.data(), a.w * 4)) {
      std::fprintf(stderr, "compare_png: %s: cannot write diff image\n", argv[3]);
      return 2;
    }
    std::printf("compare_png: actual %s\ncompare_png: golden %s\ncompare_png: diff   %s\n", argv[1],
                argv[2], argv[3]);
    return 1;
  }
  return 0;
}
