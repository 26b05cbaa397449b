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

namespace {

/// i.i.d. variance of the mean of one channel (many degrees of freedom).
double iid_variance(const PixelState& p, int c) {
  const double n = p.samples;
  if (n < 2) return 0;
  return std::max(0.0, (p.radiance.sum_sq[c] - p.radiance.sum[c] * p.radiance.sum[c] / n) / (n - 1)) / n;
}

/// Luminance versions, the channels taken as fully correlated (an upper bound).
double luminance_iid_variance(const PixelState& p) {
  return sqr(kRec709LuminanceR * std::sqrt(iid_variance(p, 0)) + kRec709LuminanceG * std::sqrt(iid_variance(p, 1)) +
             kRec709LuminanceB * std::sqrt(iid_variance(p, 2)));
}
double luminance_half_variance(const PixelState& p) {
  const double ne = (p.samples + 1) / 2, no = p.samples / 2;
  if (no < 1) return 0;
  const double d = luminance_of(p.even_mean(0), p.even_mean(1), p.even_mean(2)) -
                   luminance_of(p.odd_mean(0), p.odd_mean(1), p.odd_mean(2));
  return d * d / (double(p.samples) * (1 / ne + 1 / no));
}

}  // namespace

std::vector<double> marginal_gain(const std::vector<PixelState>& pixels, int width, int height) {
  const auto index = [&](int x, int y) { return std::size_t(y) * std::size_t(width) + std::size_t(x); };
  // Squared relative error of each pixel: its i.i.d. variance (many degrees of
  // freedom) scaled by the ratio of the half-buffer estimate to it over a 5x5 window
  // (how much better than i.i.d. the stratified samples do there).
  std::vector<double> iid(pixels.size()), half(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    iid[i] = luminance_iid_variance(pixels[i]);
    half[i] = luminance_half_variance(pixels[i]);
  }
  std::vector<double> gain(pixels.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const PixelState& p = pixels[index(x, y)];
      const double sum_iid = window_sum(x, y, 2, width, height, [&](int i, int j) { return iid[index(i, j)]; });
      const double sum_half = window_sum(x, y, 2, width, height, [&](int i, int j) { return half[index(i, j)]; });
      const double ratio = sum_iid > 0 ? sum_half / sum_iid : 1.0;
      const double y_mean = luminance_of(p.mean(0), p.mean(1), p.mean(2));
      const double error_sq = iid[index(x, y)] * ratio / (y_mean * y_mean + kDarkLuminance * kDarkLuminance);
      gain[index(x, y)] = p.samples < 2 ? INFINITY : error_sq / p.samples;
    }
  std::vector<double> dilated(pixels.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double g = 0;
      for (int j = std::max(0, y - 1); j <= std::min(height - 1, y + 1); ++j)
        for (int i = std::max(0, x - 1); i <= std::min(width - 1, x + 1); ++i) g = std::max(g, gain[index(i, j)]);
      dilated[index(x, y)] = g;
    }
  return dilated;
}

void update_convergence(std::vector<PixelState>& pixels, int width, int height, double threshold,
                        std::uint32_t min_spp) {
  const std::vector<double> gain = marginal_gain(pixels, width, height);
  const double lambda = threshold * threshold / std::max(1u, min_spp);
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (!pixels[i].converged && pixels[i].samples >= min_spp && gain[i] < lambda) pixels[i].converged = true;
}

void rest_quiet_half(std::vector<PixelState>& pixels, int width, int height) {
  const std::vector<double> gain = marginal_gain(pixels, width, height);
  std::vector<double> active;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (!pixels[i].converged) active.push_back(gain[i]);
  if (active.empty()) return;
  const auto mid = active.begin() + std::ptrdiff_t(active.size() / 2);
  std::nth_element(active.begin(), mid, active.end());
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i].resting = gain[i] < *mid;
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
