#pragma once
// Film: reconstruction by filter importance sampling (each camera sample is placed
// by drawing its offset from the filter and weighs 1; Ernst et al., "Filter Importance
// Sampling", IEEE RT 2006), per-pixel accumulators with even/odd half sums for the
// adaptive-sampling error estimate, and the AOV channels.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "distribution.h"
#include "helix/core/color.h"
#include "helix/core/vector.h"
#include "helix/render/description.h"
#include "sampler.h"

namespace helix::render {

/// Separable filter sampled per axis from a tabulated 1D profile, its CDF searched from
/// a guide table (constant time instead of a binary search per sample).
class FilterSampler {
 public:
  FilterSampler(RenderSettings::Filter filter, float radius);
  /// Offset from the pixel centre, in pixels.
  Sample2 sample(Sample2 u) const;
  float radius() const { return radius_; }
  /// The 1D filter profile (unnormalised) at x (tests).
  float profile(float x) const;

 private:
  RenderSettings::Filter filter_;
  float radius_;
  std::vector<float> cdf_;            // over the bins of [-radius, radius]
  std::vector<std::uint16_t> guide_;  // first bin of the search for u = j / (size - 1)
};

/// What one camera sample brings back to its pixel: radiance and first-hit features.
struct RadianceSample {
  Rgb radiance;
  float alpha = 0;
  bool on_catcher = false;       // hit the shadow catcher
  float catcher_unoccluded = 0;  // light arriving ignoring the cable
  float catcher_visible = 0;     // light actually arriving
  Rgb albedo;
  Vec3f normal;
  float depth = 1e10f;
  std::int32_t element = -1, layer = -1, material = -1;
};

/// Mean and spread of a few channels over a pixel's samples (double sums).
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
  double mean(int i, double n) const { return n > 0 ? sum[i] / n : 0.0; }
  /// i.i.d. estimate of the variance of the mean over n samples, averaged over channels.
  double variance_of_mean(double n) const {
    if (n < 2) return 0;
    double v = 0;
    for (int i = 0; i < N; ++i) v += std::max(0.0, (sum_sq[i] - sum[i] * sum[i] / n) / (n - 1)) / n;
    return v / N;
  }
};

/// A pixel's accumulators. Samples are split by the parity of their index into two
/// half buffers (each a well-stratified half of the pixel's Sobol points), whose
/// difference estimates the error of the pixel (adaptive sampling, variance AOV, the
/// denoiser's cross-filtering).
struct PixelState {
  Moments<3> radiance;
  double even[3] = {0, 0, 0};  // radiance sum of the even-indexed samples
  float alpha = 0;
  Moments<3> albedo, normal;
  Moments<1> depth;
  float catcher_unoccluded = 0, catcher_visible = 0;
  std::uint32_t catcher_count = 0;
  float first_depth = 1e10f;
  std::int32_t element = -1, layer = -1, material = -1;
  std::uint32_t samples = 0;
  bool converged = false;  // takes no more samples
  bool resting = false;    // takes none in the current round (time-limited adaptivity)

  void add(const RadianceSample& s, std::uint32_t index);
  double mean(int c) const { return radiance.mean(c, samples); }
  /// Means of the even- and odd-indexed samples.
  double even_mean(int c) const;
  double odd_mean(int c) const;
};

}  // namespace helix::render
