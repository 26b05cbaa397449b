#pragma once
// The film's per-pixel sums: everything a pixel's channels are computed from. They are
// additive over samples, so renders of disjoint sample ranges of a pixel merge into the
// render of their union (`helix render --samples A:B`, `helix merge`): the merged sums
// equal the single render's up to the order of the floating-point additions.
#include <algorithm>
#include <cstdint>

namespace helix::render {

/// Sums and sums of squares of a few channels over a pixel's samples (double).
template <int N>
struct Moments {
  double sum[N] = {};
  double sum_sq[N] = {};
  void add(const float (&v)[N]) {
    for (int i = 0; i < N; ++i) {
      sum[i] += v[i];
      sum_sq[i] += double(v[i]) * v[i];
    }
  }
  void merge(const Moments& other) {
    for (int i = 0; i < N; ++i) {
      sum[i] += other.sum[i];
      sum_sq[i] += other.sum_sq[i];
    }
  }
  double mean(int i, double n) const { return n > 0 ? sum[i] / n : 0.0; }
  /// i.i.d. estimate of the variance of the mean over n samples, averaged over channels.
  double variance_of_mean(double n) const {
    if (n < 2) return 0;
    double v = 0;
    for (int i = 0; i < N; ++i) v += std::max(0.0, (sum_sq[i] - sum[i] * sum[i] / n) / (n - 1)) / n;
    return v / N;
  }
};

/// A pixel's accumulators. Samples are split two ways by their (global) index:
///  - by parity, into the two half buffers of the denoiser's cross-filtering;
///  - into the newest power-of-two block of indices [2^k, 2^(k+1)) and the complete block
///    [0, 2^k) before it, whose difference estimates the pixel's error (variance AOV,
///    adaptive sampling). Each of these blocks is a Sobol net over the whole sampling
///    domain; the even and odd samples are not (in every dimension pair the even ones
///    fill one half of the first coordinate), so the two half buffers are negatively
///    correlated and their difference overstated the error 2.5x on the bench rope's
///    wires and 4x on its floor, the blocks' by 1.0-1.3x (8 seeds at 64 spp).
struct PixelSums {
  Moments<3> radiance;
  double even[3] = {0, 0, 0};      // radiance sum of the even-indexed samples
  std::uint32_t even_samples = 0;  // how many samples had an even index
  double block[3] = {0, 0, 0};     // radiance sum of the newest block's samples
  std::uint32_t block_samples = 0;
  std::int32_t block_log2 = -1;    // k of the newest block; -1: none (sample 0 only)
  float alpha = 0;
  Moments<3> albedo, normal;
  Moments<1> depth;
  float catcher_unoccluded = 0, catcher_visible = 0;
  std::uint32_t catcher_count = 0;
  // First-hit depth and ids of the pixel's first sample (sample 0 of a whole render).
  float first_depth = 1e10f;
  std::int32_t element = -1, layer = -1, material = -1;
  std::uint32_t samples = 0;

  double mean(int c) const { return radiance.mean(c, samples); }
  /// Means of the even- and odd-indexed samples.
  double even_mean(int c) const { return even_samples ? even[c] / even_samples : 0.0; }
  double odd_mean(int c) const {
    const std::uint32_t odd = samples - even_samples;
    return odd ? (radiance.sum[c] - even[c]) / odd : 0.0;
  }
  /// Means of the newest block's samples and of the samples before it.
  double block_mean(int c) const { return block_samples ? block[c] / block_samples : 0.0; }
  double before_block_mean(int c) const {
    const std::uint32_t before = samples - block_samples;
    return before ? (radiance.sum[c] - block[c]) / before : 0.0;
  }
  /// Adds the sums of `later`, a range of samples that comes after this pixel's; the
  /// first-sample features stay this pixel's unless it has no samples yet.
  void merge(const PixelSums& later);
};

}  // namespace helix::render
