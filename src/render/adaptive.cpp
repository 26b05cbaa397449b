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

/// Variance of the mean from the difference d of the means of the pixel's newest block
/// of samples and of those before it.
double variance_from_split(double d, const PixelSums& p) {
  const double nb = p.block_samples, na = double(p.samples) - nb;
  return na < 1 || nb < 1 ? 0.0 : d * d / (double(p.samples) * (1 / na + 1 / nb));
}

/// i.i.d. variance of the mean of one channel (many degrees of freedom).
double iid_variance(const PixelSums& p, int c) {
  const double n = p.samples;
  if (n < 2) return 0;
  return std::max(0.0, (p.radiance.sum_sq[c] - p.radiance.sum[c] * p.radiance.sum[c] / n) / (n - 1)) / n;
}

/// Luminance versions, the channels taken as fully correlated (an upper bound).
double luminance_iid_variance(const PixelSums& p) {
  return sqr(kRec709LuminanceR * std::sqrt(iid_variance(p, 0)) + kRec709LuminanceG * std::sqrt(iid_variance(p, 1)) +
             kRec709LuminanceB * std::sqrt(iid_variance(p, 2)));
}
double luminance_split_variance(const PixelSums& p) {
  return variance_from_split(luminance_of(p.block_mean(0), p.block_mean(1), p.block_mean(2)) -
                                 luminance_of(p.before_block_mean(0), p.before_block_mean(1), p.before_block_mean(2)),
                             p);
}

/// The i.i.d. variances scaled by the ratio of the split estimates to them over a 5x5
/// window: many degrees of freedom, and the stratified samples' efficiency there.
std::vector<double> scaled_by_local_ratio(const std::vector<double>& iid, const std::vector<double>& split, int width,
                                          int height) {
  const auto index = [&](int x, int y) { return std::size_t(y) * std::size_t(width) + std::size_t(x); };
  std::vector<double> out(iid.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double sum_iid = window_sum(x, y, 2, width, height, [&](int i, int j) { return iid[index(i, j)]; });
      const double sum_split = window_sum(x, y, 2, width, height, [&](int i, int j) { return split[index(i, j)]; });
      const double ratio = sum_iid > 0 && std::isfinite(sum_iid) ? sum_split / sum_iid : 1.0;
      const double v = iid[index(x, y)] * (std::isfinite(ratio) ? ratio : 1.0);
      out[index(x, y)] = std::isfinite(v) ? v : 0.0;
    }
  return out;
}

}  // namespace

double split_variance(const PixelSums& p, int c) {
  return variance_from_split(p.block_mean(c) - p.before_block_mean(c), p);
}

std::vector<double> marginal_gain(const std::vector<PixelSums>& pixels, int width, int height) {
  const auto index = [&](int x, int y) { return std::size_t(y) * std::size_t(width) + std::size_t(x); };
  std::vector<double> iid(pixels.size()), split(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    iid[i] = luminance_iid_variance(pixels[i]);
    split[i] = luminance_split_variance(pixels[i]);
  }
  const std::vector<double> variance = scaled_by_local_ratio(iid, split, width, height);
  std::vector<double> gain(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const PixelSums& p = pixels[i];
    const double y_mean = luminance_of(p.mean(0), p.mean(1), p.mean(2));
    const double error_sq = variance[i] / (y_mean * y_mean + kDarkLuminance * kDarkLuminance);
    gain[i] = p.samples < 2 ? INFINITY : error_sq / p.samples;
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

void update_convergence(const std::vector<PixelSums>& pixels, std::vector<PixelProgress>& progress, int width,
                        int height, double threshold, std::uint32_t min_spp) {
  const std::vector<double> gain = marginal_gain(pixels, width, height);
  const double lambda = threshold * threshold / std::max(1u, min_spp);
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (!progress[i].converged && pixels[i].samples >= min_spp && gain[i] < lambda) progress[i].converged = true;
}

void rest_quiet_half(const std::vector<PixelSums>& pixels, std::vector<PixelProgress>& progress, int width,
                     int height) {
  const std::vector<double> gain = marginal_gain(pixels, width, height);
  std::vector<double> active;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (!progress[i].converged) active.push_back(gain[i]);
  if (active.empty()) return;
  const auto mid = active.begin() + std::ptrdiff_t(active.size() / 2);
  std::nth_element(active.begin(), mid, active.end());
  for (std::size_t i = 0; i < pixels.size(); ++i) progress[i].resting = gain[i] < *mid;
}

std::vector<float> pixel_variance(const std::vector<PixelSums>& pixels, int width, int height, int c) {
  std::vector<double> iid(pixels.size()), split(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    iid[i] = iid_variance(pixels[i], c);
    split[i] = split_variance(pixels[i], c);
  }
  const std::vector<double> variance = scaled_by_local_ratio(iid, split, width, height);
  std::vector<float> out(variance.size());
  for (std::size_t i = 0; i < variance.size(); ++i) out[i] = float(std::clamp(variance[i], 0.0, 1e30));
  return out;
}

}  // namespace helix::render
