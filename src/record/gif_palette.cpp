#include "record/gif_palette.h"

#include <algorithm>
#include <limits>

namespace gd {

namespace {

constexpr int kHistBits = 5;  // median cut works on 32 levels a channel
constexpr int kLookupBits = 6;

struct Bin {
  std::uint8_t level[3];  // 0..31
  std::uint64_t count = 0;
  std::uint64_t sum[3] = {0, 0, 0};
};

struct Box {
  std::size_t begin = 0, end = 0;  // a range of the bins
  std::uint64_t count = 0;
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  int axis = 0;  // the longest side
  int range() const { return hi[axis] - lo[axis]; }
};

Box make_box(const std::vector<Bin>& bins, std::size_t begin, std::size_t end) {
  Box b;
  b.begin = begin;
  b.end = end;
  for (int c = 0; c < 3; ++c) {
    b.lo[c] = std::numeric_limits<int>::max();
    b.hi[c] = -1;
  }
  for (std::size_t i = begin; i < end; ++i) {
    b.count += bins[i].count;
    for (int c = 0; c < 3; ++c) {
      b.lo[c] = std::min<int>(b.lo[c], bins[i].level[c]);
      b.hi[c] = std::max<int>(b.hi[c], bins[i].level[c]);
    }
  }
  for (int c = 1; c < 3; ++c)
    if (b.hi[c] - b.lo[c] > b.hi[b.axis] - b.lo[b.axis]) b.axis = c;
  return b;
}

std::vector<Bin> histogram(const std::uint8_t* rgba, std::size_t pixels) {
  std::vector<Bin> all(std::size_t{1} << (3 * kHistBits));
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* p = rgba + 4 * i;
    const int shift = 8 - kHistBits;
    Bin& b = all[(p[0] >> shift) << (2 * kHistBits) | (p[1] >> shift) << kHistBits | p[2] >> shift];
    ++b.count;
    for (int c = 0; c < 3; ++c) b.sum[c] += p[c];
  }
  std::vector<Bin> used;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (!all[k].count) continue;
    Bin b = all[k];
    b.level[0] = static_cast<std::uint8_t>(k >> (2 * kHistBits));
    b.level[1] = static_cast<std::uint8_t>((k >> kHistBits) & ((1 << kHistBits) - 1));
    b.level[2] = static_cast<std::uint8_t>(k & ((1 << kHistBits) - 1));
    used.push_back(b);
  }
  return used;
}

// Splits the box that holds the most pixels times its longest side, at the median along that
// side. False when no box holds two bins.
bool split_one(std::vector<Bin>& bins, std::vector<Box>& boxes) {
  int best = -1;
  std::uint64_t best_score = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::uint64_t score = boxes[i].count * static_cast<std::uint64_t>(boxes[i].range());
    if (boxes[i].end - boxes[i].begin >= 2 && score > best_score) {
      best = static_cast<int>(i);
      best_score = score;
    }
  }
  if (best < 0) return false;
  const Box b = boxes[static_cast<std::size_t>(best)];
  std::sort(bins.begin() + static_cast<std::ptrdiff_t>(b.begin),
            bins.begin() + static_cast<std::ptrdiff_t>(b.end),
            [&](const Bin& x, const Bin& y) { return x.level[b.axis] < y.level[b.axis]; });
  std::size_t cut = b.begin + 1;
  for (std::uint64_t seen = bins[b.begin].count; cut + 1 < b.end && seen < b.count / 2; ++cut)
    seen += bins[cut].count;
  boxes[static_cast<std::size_t>(best)] = make_box(bins, b.begin, cut);
  boxes.push_back(make_box(bins, cut, b.end));
  return true;
}

std::uint32_t argb_of(int r, int g, int b) {
  return 0xFF000000u | static_cast<std::uint32_t>(r) << 16 | static_cast<std::uint32_t>(g) << 8 |
         static_cast<std::uint32_t>(b);
}

}  // namespace

GifPalette::GifPalette() : bins_(std::size_t{1} << (3 * kLookupBits), -1) {}

GifPalette GifPalette::from_pixels(const std::uint8_t* rgba, std::size_t pixels) {
  GifPalette p;
  std::vector<Bin> bins = histogram(rgba, pixels);
  std::vector<Box> boxes;
  if (!bins.empty()) boxes.push_back(make_box(bins, 0, bins.size()));
  while (boxes.size() < static_cast<std::size_t>(kAdaptive) && split_one(bins, boxes)) {
  }
  // Each box's colour is the mean of its pixels (from exact sums, so a colour that is alone in
  // its box comes out exactly).
  int n = 0;
  for (const Box& b : boxes) {
    std::uint64_t sum[3] = {0, 0, 0};
    for (std::size_t i = b.begin; i < b.end; ++i)
      for (int c = 0; c < 3; ++c) sum[c] += bins[i].sum[c];
    const auto mean = [&](int c) { return static_cast<int>((sum[c] + b.count / 2) / b.count); };
    p.argb_[static_cast<std::size_t>(n++)] = argb_of(mean(0), mean(1), mean(2));
  }
  for (int i = n; i < kAdaptive; ++i) p.argb_[static_cast<std::size_t>(i)] = p.argb_[0];
  const int step = 255 / (kCubeLevels - 1);
  int k = kAdaptive;
  for (int r = 0; r < kCubeLevels; ++r)
    for (int g = 0; g < kCubeLevels; ++g)
      for (int b = 0; b < kCubeLevels; ++b)
        p.argb_[static_cast<std::size_t>(k++)] = argb_of(r * step, g * step, b * step);
  return p;
}

std::uint8_t GifPalette::index(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int shift = 8 - kLookupBits;
  std::int16_t& slot = bins_[static_cast<std::size_t>((r >> shift) << (2 * kLookupBits) |
                                                      (g >> shift) << kLookupBits | (b >> shift))];
  if (slot >= 0) return static_cast<std::uint8_t>(slot);
  // The bin's centre against every entry; green counts most and blue least, roughly as the eye
  // weighs them.
  const int half = 1 << (shift - 1);
  const int cr = ((r >> shift) << shift) + half, cg = ((g >> shift) << shift) + half,
            cb = ((b >> shift) << shift) + half;
  int best = 0;
  long best_d = std::numeric_limits<long>::max();
  for (int i = 0; i < kSize; ++i) {
    const std::uint32_t v = argb_[static_cast<std::size_t>(i)];
    const long dr = static_cast<long>((v >> 16) & 0xFF) - cr;
    const long dg = static_cast<long>((v >> 8) & 0xFF) - cg;
    const long db = static_cast<long>(v & 0xFF) - cb;
    const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  slot = static_cast<std::int16_t>(best);
  return static_cast<std::uint8_t>(best);
}

void GifPalette::map_image(const std::uint8_t* rgba, int width, int height, std::uint8_t* out,
                           int stride) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = rgba + static_cast<std::size_t>(height - 1 - y) * width * 4;
    std::uint8_t* dst = out + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < width; ++x) dst[x] = index(row[4 * x], row[4 * x + 1], row[4 * x + 2]);
  }
}

}  // namespace gd
