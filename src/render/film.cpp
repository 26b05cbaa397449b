#include "film.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

FilterSampler::FilterSampler(RenderSettings::Filter filter, float radius)
    : filter_(filter), radius_(std::clamp(std::isfinite(radius) ? radius : 1.5f, 0.05f, 16.0f)) {
  // Piecewise-constant profile over kBins, its CDF, and a guide table (the cutpoint
  // method of Chen & Asau 1974): guide[j] = the bin holding u = j / kGuide, so that a
  // sample starts its search there and walks at most a bin or two.
  constexpr int kBins = 256, kGuide = 256;
  cdf_.assign(kBins + 1, 0.0f);
  double sum = 0;
  std::vector<double> cdf(kBins + 1, 0.0);
  for (int i = 0; i < kBins; ++i) {
    sum += std::max(0.0f, profile(radius_ * (2 * (float(i) + 0.5f) / kBins - 1)));
    cdf[std::size_t(i) + 1] = sum;
  }
  for (int i = 0; i <= kBins; ++i) cdf_[std::size_t(i)] = float(sum > 0 ? cdf[std::size_t(i)] / sum : double(i) / kBins);
  cdf_[kBins] = 1;
  guide_.resize(kGuide + 1);
  std::size_t bin = 0;
  for (int j = 0; j <= kGuide; ++j) {
    const float u = float(j) / kGuide;
    while (bin + 1 < std::size_t(kBins) && cdf_[bin + 1] <= u) ++bin;
    guide_[std::size_t(j)] = std::uint16_t(bin);
  }
}

float FilterSampler::profile(float x) const {
  const float r = radius_;
  if (std::abs(x) > r) return 0;
  switch (filter_) {
    case RenderSettings::Filter::Box:
      return 1;
    case RenderSettings::Filter::Gaussian: {
      // sigma = r / 3, shifted to reach 0 at the radius.
      const float sigma = r / 3;
      const auto g = [&](float v) { return std::exp(-v * v / (2 * sigma * sigma)); };
      return std::max(0.0f, g(x) - g(r));
    }
    case RenderSettings::Filter::BlackmanHarris: {
      // 4-term Blackman-Harris window (Harris 1978) over [-r, r].
      const double t = (double(x) + r) / (2.0 * r);
      return float(std::max(0.0, 0.35875 - 0.48829 * std::cos(kTwoPi * t) + 0.14128 * std::cos(2 * kTwoPi * t) -
                                     0.01168 * std::cos(3 * kTwoPi * t)));
    }
  }
  return 0;
}

Sample2 FilterSampler::sample(Sample2 u) const {
  const std::size_t bins = cdf_.size() - 1;
  const auto invert = [&](float v) {
    std::size_t i = guide_[std::min(guide_.size() - 1, std::size_t(v * float(guide_.size() - 1)))];
    while (i + 1 < bins && cdf_[i + 1] <= v) ++i;
    const float width = cdf_[i + 1] - cdf_[i];
    const float t = width > 0 ? std::clamp((v - cdf_[i]) / width, 0.0f, 1.0f) : 0.5f;
    return std::min((float(i) + t) / float(bins), std::nextafter(1.0f, 0.0f));
  };
  return {(2 * invert(u.x) - 1) * radius_, (2 * invert(u.y) - 1) * radius_};
}

namespace {

/// k with 2^k <= index < 2^(k+1); -1 for index 0.
std::int32_t block_log2_of(std::uint32_t index) { return index == 0 ? -1 : 31 - __builtin_clz(index); }

/// Starts a newer block, or adds to the newest; a sample of an older block (indices
/// arrive in increasing order, so none does) would count only before the block.
void add_to_block(PixelSums& p, const float (&c)[3], std::uint32_t index) {
  const std::int32_t k = block_log2_of(index);
  if (k < 0 || k < p.block_log2) return;
  if (k > p.block_log2) {
    p.block_log2 = k;
    p.block_samples = 0;
    for (double& b : p.block) b = 0;
  }
  for (int i = 0; i < 3; ++i) p.block[i] += c[i];
  ++p.block_samples;
}

}  // namespace

void add_sample(PixelSums& p, const RadianceSample& s, std::uint32_t index) {
  const float c[3] = {s.radiance.r, s.radiance.g, s.radiance.b};
  p.radiance.add(c);
  if (index % 2 == 0) {
    for (int i = 0; i < 3; ++i) p.even[i] += c[i];
    ++p.even_samples;
  }
  add_to_block(p, c, index);
  p.alpha += s.alpha;
  p.albedo.add({s.albedo.r, s.albedo.g, s.albedo.b});
  p.normal.add({s.normal.x, s.normal.y, s.normal.z});
  p.depth.add({s.depth});
  if (s.on_catcher) {
    ++p.catcher_count;
    p.catcher_unoccluded += s.catcher_unoccluded;
    p.catcher_visible += s.catcher_visible;
  }
  if (p.samples == 0) {  // sample 0 of a whole render, the first of a sample range
    p.first_depth = s.depth;
    p.element = s.element;
    p.layer = s.layer;
    p.material = s.material;
  }
  ++p.samples;
}

void PixelSums::merge(const PixelSums& later) {
  if (samples == 0) {
    first_depth = later.first_depth;
    element = later.element;
    layer = later.layer;
    material = later.material;
  }
  radiance.merge(later.radiance);
  for (int i = 0; i < 3; ++i) even[i] += later.even[i];
  even_samples += later.even_samples;
  // The later range's newest block is the merged one's; if it is this pixel's newest
  // too, both hold samples of it.
  if (later.block_log2 > block_log2) {
    std::copy(later.block, later.block + 3, block);
    block_samples = later.block_samples;
    block_log2 = later.block_log2;
  } else if (later.block_log2 == block_log2 && later.block_log2 >= 0) {
    for (int i = 0; i < 3; ++i) block[i] += later.block[i];
    block_samples += later.block_samples;
  }
  alpha += later.alpha;
  albedo.merge(later.albedo);
  normal.merge(later.normal);
  depth.merge(later.depth);
  catcher_unoccluded += later.catcher_unoccluded;
  catcher_visible += later.catcher_visible;
  catcher_count += later.catcher_count;
  samples += later.samples;
}

}  // namespace helix::render
