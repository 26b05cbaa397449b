#pragma once
// The denoiser's working buffers: planar float channels (one plane per channel, rows top
// to bottom), rectangular regions of them, and the per-pixel id key of the guard.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

// The hot loops are compiled twice, for AVX2 and for the x86-64 baseline, and the loader
// picks the one the CPU runs. Both give the same bits: neither uses FMA (ISO C++ mode
// does not contract a * b + c) and the loops keep their order of additions.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HELIX_DENOISE_HOT [[gnu::target_clones("avx2", "default")]]
#else
#define HELIX_DENOISE_HOT
#endif

namespace helix::denoise {

struct Region {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  std::size_t area() const { return static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()); }
  Region grown(int r) const { return {x0 - r, y0 - r, x1 + r, y1 + r}; }
  Region clipped(int w, int h) const { return {std::max(x0, 0), std::max(y0, 0), std::min(x1, w), std::min(y1, h)}; }
};

struct Planes {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;

  Planes() = default;
  Planes(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), data(static_cast<std::size_t>(w) * h * c, fill) {}

  std::size_t plane_size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  float* plane(int c) { return data.data() + static_cast<std::size_t>(c) * plane_size(); }
  const float* plane(int c) const { return data.data() + static_cast<std::size_t>(c) * plane_size(); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  float& at(int c, int x, int y) { return plane(c)[index(x, y)]; }
  float at(int c, int x, int y) const { return plane(c)[index(x, y)]; }
};

/// A copy of `region` of every channel of `source`, coordinates clamped to the image
/// (edge pixels repeat), planar with the region's width as stride, into `local` (whose
/// storage is reused).
inline void extract_into(const Planes& source, const Region& region, Planes& local) {
  local.width = region.width();
  local.height = region.height();
  local.channels = source.channels;
  local.data.resize(local.plane_size() * static_cast<std::size_t>(source.channels));
  for (int c = 0; c < source.channels; ++c) {
    const float* src = source.plane(c);
    float* dst = local.plane(c);
    for (int y = 0; y < region.height(); ++y) {
      const int sy = std::clamp(region.y0 + y, 0, source.height - 1);
      for (int x = 0; x < region.width(); ++x) {
        const int sx = std::clamp(region.x0 + x, 0, source.width - 1);
        dst[static_cast<std::size_t>(y) * region.width() + x] = src[static_cast<std::size_t>(sy) * source.width + sx];
      }
    }
  }
}

inline Planes extract(const Planes& source, const Region& region) {
  Planes local;
  extract_into(source, region, local);
  return local;
}

/// One key per pixel: id.element and id.material packed; weights between pixels with
/// different keys are zero.
using IdKeys = std::vector<std::uint64_t>;

/// Rec.709 luminance.
inline float luminance(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }

}  // namespace helix::denoise
