#include "distant_light.h"

#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

DistantLight::DistantLight(const DistantLightDesc& desc) : spectrum_(desc.color) {
  const double l = length(desc.direction);
  frame_ = Frame3f::from_normal(l > 0 && std::isfinite(l) ? Vec3f(desc.direction / l) : Vec3f(0, 0, 1));
  irradiance_ = std::max(desc.irradiance, 0.0f);
  luminance_ = luminance(desc.color) * irradiance_;
  const double half = radians(clamp(double(desc.angular_diameter_deg), 0.0, 179.0)) / 2;
  if (half > 1e-6) {
    cos_max_ = float(std::cos(half));
    radiance_scale_ = float(irradiance_ / (kPi * sqr(std::sin(half))));
  }
}

std::optional<LightSample> DistantLight::sample(const LightSampleContext&, Sample2 u,
                                                const SampledWavelengths& lambda) const {
  LightSample s;
  s.distance = INFINITY;
  if (delta()) {
    s.wi = frame_.n;
    s.pdf = 1;
    s.delta = true;
    s.L = spectrum_.sample(lambda) * irradiance_;
    return s;
  }
  const float cos_t = 1 - u.x * (1 - cos_max_);
  const float sin_t = std::sqrt(std::max(0.0f, 1 - cos_t * cos_t));
  const float phi = 2 * kPiF * u.y;
  s.wi = normalize(frame_.to_world({sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t}));
  s.pdf = 1 / (2 * kPiF * (1 - cos_max_));
  s.L = spectrum_.sample(lambda) * radiance_scale_;
  return s;
}

SampledSpectrum DistantLight::emitted(const Vec3f& wi, const SampledWavelengths& lambda) const {
  if (delta() || dot(wi, frame_.n) < cos_max_) return SampledSpectrum(0.0f);
  return spectrum_.sample(lambda) * radiance_scale_;
}

float DistantLight::pdf(const LightSampleContext&, const Vec3f& wi) const {
  if (delta() || dot(wi, frame_.n) < cos_max_) return 0;
  return 1 / (2 * kPiF * (1 - cos_max_));
}

float DistantLight::importance(const LightSampleContext& ctx) const {
  if (!ctx.reflection_only || length_squared(ctx.n) == 0) return luminance_;
  const float sin_max = std::sqrt(std::max(0.0f, 1 - cos_max_ * cos_max_));
  return luminance_ * max_cosine_towards_sphere(ctx.n, frame_.n, 1, sin_max);
}

}  // namespace helix::render
