#include "outliers.h"

#include <algorithm>
#include <array>
#include <atomic>

#include "tiles.h"

namespace helix::denoise {
namespace {

Planes luminance_of(const Planes& rgb) {
  Planes lum(rgb.width, rgb.height, 1);
  for (std::size_t p = 0; p < lum.plane_size(); ++p)
    lum.data[p] = std::max(0.0f, luminance(rgb.plane(0)[p], rgb.plane(1)[p], rgb.plane(2)[p]));
  return lum;
}

/// The largest luminance a half may have at (x, y) before it counts as an outlier,
/// divided by the factor.
float robust_bound(const Planes& same, const Planes& other, int x, int y) {
  float first = 0.0f, second = 0.0f;  // the two largest neighbour values
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= same.width || ny >= same.height) continue;
      for (const float v : {same.at(0, nx, ny), other.at(0, nx, ny)}) {
        if (v > first) {
          second = first;
          first = v;
        } else if (v > second) {
          second = v;
        }
      }
    }
  }
  return std::max(other.at(0, x, y), second);
}

float neighbour_median(const Planes& v, int c, int x, int y) {
  std::array<float, 8> values{};
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= v.width || ny >= v.height) continue;
      values[static_cast<std::size_t>(n++)] = v.at(c, nx, ny);
    }
  if (n == 0) return v.at(c, x, y);
  std::nth_element(values.begin(), values.begin() + n / 2, values.begin() + n);
  return values[static_cast<std::size_t>(n / 2)];
}

}  // namespace

std::size_t repair_fireflies(Planes (&half)[2], Planes& half_variance, float factor) {
  const Planes lum[2] = {luminance_of(half[0]), luminance_of(half[1])};
  const Planes variance_in = half_variance;
  std::atomic<std::size_t> repaired{0};  // a count only: the images do not depend on the order
  for_each_tile(half[0].width, half[0].height, [&](const Region& tile) {
    std::size_t count = 0;
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        bool outlier = false;
        for (int h = 0; h < 2; ++h) {
          const float value = lum[h].at(0, x, y);
          const float limit = factor * robust_bound(lum[h], lum[1 - h], x, y);
          if (!(value > limit)) continue;
          const float scale = limit / value;
          for (int c = 0; c < 3; ++c) half[h].at(c, x, y) *= scale;
          outlier = true;
          ++count;
        }
        if (outlier)
          for (int c = 0; c < 3; ++c)
            half_variance.at(c, x, y) = std::min(variance_in.at(c, x, y), neighbour_median(variance_in, c, x, y));
      }
    }
    repaired += count;
  });
  return repaired.load();
}

}  // namespace helix::denoise
