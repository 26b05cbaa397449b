#include "film.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

FilterSampler::FilterSampler(RenderSettings::Filter filter, float radius)
    : filter_(filter), radius_(std::clamp(std::isfinite(radius) ? radius : 1.5f, 0.05f, 16.0f)) {
  constexpr int kBins = 256;
  std::vector<float> f(kBins);
  for (int i = 0; i < kBins; ++i) f[std::size_t(i)] = profile(radius_ * (2 * (float(i) + 0.5f) / kBins - 1));
  table_ = Distribution1D(std::move(f));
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
  float pdf;
  const float x = table_.sample(u.x, &pdf, nullptr);
  const float y = table_.sample(u.y, &pdf, nullptr);
  return {(2 * x - 1) * radius_, (2 * y - 1) * radius_};
}

void PixelState::add(const RadianceSample& s, std::uint32_t index) {
  const float c[3] = {s.radiance.r, s.radiance.g, s.radiance.b};
  radiance.add(c);
  if (index % 2 == 0)
    for (int i = 0; i < 3; ++i) even[i] += c[i];
  alpha += s.alpha;
  albedo.add({s.albedo.r, s.albedo.g, s.albedo.b});
  normal.add({s.normal.x, s.normal.y, s.normal.z});
  depth.add({s.depth});
  if (s.on_catcher) {
    ++catcher_count;
    catcher_unoccluded += s.catcher_unoccluded;
    catcher_visible += s.catcher_visible;
  }
  if (index == 0) {
    first_depth = s.depth;
    element = s.element;
    layer = s.layer;
    material = s.material;
  }
  ++samples;
}

double PixelState::even_mean(int c) const {
  const std::uint32_t n = (samples + 1) / 2;
  return n ? even[c] / n : 0.0;
}

double PixelState::odd_mean(int c) const {
  const std::uint32_t n = samples / 2;
  return n ? (radiance.sum[c] - even[c]) / n : 0.0;
}

}  // namespace helix::render
