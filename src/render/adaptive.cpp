#include "adaptive.h"

#include <algorithm>
#include <cmath>

#include "helix/core/color.h"
#include "helix/core/math.h"

namespace helix::render {
namespace {

constexpr double kDarkLuminance = 0.1;

double luminance_of(double r, double g, double b) {
  return kRec709LuminanceR * r + kRec709LuminanceG * g + kRec709LuminanceB * b;
}

/// Sum of f(x, y) over the window of the given radius around (x, y), clipped to the image.
template <class F>
double window_sum(int x, int y, int radius, int width, int height, F f) {
  double s = 0;
  for (int j = std::max(0, y - radius); j <= std::min(height - 1, y + radius); ++j)
    for (int i = std::max(0, x - radius); i <= std::min(width - 1, x + radius); ++i) s += f(i, j);
  return s;
}

}  // namespace

double half_buffer_variance(const PixelState& p, int c) {
  const double ne = (p.samples + 1) / 2, no = p.samples / 2;
  if (no < 1) return 0;
  const double d = p.even_mean(c) - p.odd_mean(c);
  return d * d / (double(p.samples) * (1 / ne + 1 / no));
}

double relative_error(const PixelState& p) {
  if (p.samples < 2) return INFINITY;
  const double ne = (p.samples + 1) / 2, no = p.samples / 2;
  const double d = luminance_of(p.even_mean(0), p.even_mean(1), p.even_mean(2)) -
                   luminance_of(p.odd_mean(0), p.odd_mean(1), p.odd_mean(2));
  const double stderr_sq = d * d / (double(p.samples) * (1 / ne + 1 / no));
  const double y = luminance_of(p.mean(0), p.mean(1), p.mean(2));
  return std::sqrt(stderr_sq / (y * y + kDarkLuminance * kDarkLuminance));
}

void update_convergence(std::vector<PixelState>& pixels, int width, int height, double threshold,
                        std::uint32_t min_spp) {
  const auto at = [&](int x, int y) -> PixelState& { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; };
  std::vector<double> error_sq(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) error_sq[i] = sqr(relative_error(pixels[i]));
  // RMS over 3x3: nine half-buffer differences instead of one.
  std::vector<char> quiet(pixels.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int count = 0;
      const double sum = window_sum(x, y, 1, width, height, [&](int i, int j) {
        ++count;
        return error_sq[std::size_t(j) * std::size_t(width) + std::size_t(i)];
      });
      quiet[std::size_t(y) * std::size_t(width) + std::size_t(x)] = std::sqrt(sum / count) < threshold;
    }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      PixelState& p = at(x, y);
      if (p.converged || p.samples < min_spp) continue;
      const double noisy = window_sum(x, y, 1, width, height, [&](int i, int j) {
        return quiet[std::size_t(j) * std::size_t(width) + std::size_t(i)] ? 0.0 : 1.0;
      });
      if (noisy == 0) p.converged = true;
    }
}

std::vector<float> pixel_variance(const std::vector<PixelState>& pixels, int width, int height, int c) {
  std::vector<double> iid(pixels.size()), half(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const PixelState& p = pixels[i];
    const double n = p.samples;
    iid[i] = n > 1 ? std::max(0.0, (p.radiance.sum_sq[c] - p.radiance.sum[c] * p.radiance.sum[c] / n) / (n - 1)) / n : 0.0;
    half[i] = half_buffer_variance(p, c);
  }
  std::vector<float> out(pixels.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto index = [&](int i, int j) { return std::size_t(j) * std::size_t(width) + std::size_t(i); };
      const double sum_iid = window_sum(x, y, 2, width, height, [&](int i, int j) { return iid[index(i, j)]; });
      const double sum_half = window_sum(x, y, 2, width, height, [&](int i, int j) { return half[index(i, j)]; });
      const double ratio = sum_iid > 0 && std::isfinite(sum_iid) ? sum_half / sum_iid : 1.0;
      const double v = iid[index(x, y)] * (std::isfinite(ratio) ? ratio : 1.0);
      out[index(x, y)] = float(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1e30));
    }
  return out;
}

}  // namespace helix::render
