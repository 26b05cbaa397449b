#include "light_sampler.h"

#include <algorithm>
#include <cmath>

namespace helix::render {

void LightSet::add(std::unique_ptr<Light> light) {
  const auto index = static_cast<std::uint32_t>(lights_.size());
  (light->infinite() ? infinite_ : finite_).push_back(index);
  lights_.push_back(std::move(light));
}

std::optional<LightDistribution::Choice> LightDistribution::sample(float u) const {
  if (!(total_ > 0)) return std::nullopt;
  const float target = u * total_;
  float sum = 0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const float w = weight(i);
    if (!(w > 0)) continue;
    last = i;
    sum += w;
    if (target < sum) return Choice{std::uint32_t(i), w / total_};
  }
  return Choice{std::uint32_t(last), weight(last) / total_};  // u * total rounded up to total
}

float LightDistribution::pmf(std::uint32_t light) const {
  if (!(total_ > 0) || light >= count_) return 0;
  return weight(light) / total_;
}

LightSampler::LightSampler(const LightSet& lights, const Vec3f& centre) : lights_(&lights) {
  if (lights.size() <= kMaxAdaptiveLights) return;
  const LightSampleContext at_centre{centre, {0, 0, 0}, false};
  for (std::size_t i = 0; i < lights.size(); ++i) fixed_.push_back(std::max(0.0f, lights[i].importance(at_centre)));
}

LightDistribution LightSampler::distribution(const LightSampleContext& ctx) const {
  LightDistribution d;
  d.count_ = lights_->size();
  if (!fixed_.empty()) {
    d.fixed_ = &fixed_;
    for (float w : fixed_) d.total_ += w;
    return d;
  }
  for (std::size_t i = 0; i < d.count_; ++i) {
    const float w = (*lights_)[i].importance(ctx);
    d.weight_[i] = std::isfinite(w) && w > 0 ? w : 0.0f;
    d.total_ += d.weight_[i];
  }
  return d;
}

}  // namespace helix::render
