#include "environment_light.h"

#include <cmath>

#include "helix/core/frame.h"
#include "helix/core/math.h"

namespace helix::render {

EnvironmentLight::EnvironmentLight(const EnvironmentDesc& desc)
    : scale_(desc.color * desc.intensity),
      rotation_rad_(float(radians(desc.rotation_deg))),
      visible_(desc.visible_to_camera),
      uniform_spectrum_(desc.color * desc.intensity) {
  if (!desc.map_path.empty()) map_ = EnvironmentMap::load(desc.map_path, scale_);
  average_luminance_ = map_.empty() ? luminance(scale_) : map_.average_luminance();
}

EnvironmentLight::EnvironmentLight(std::vector<Rgb> texels, int width, int height, const EnvironmentDesc& desc)
    : scale_(desc.color * desc.intensity),
      rotation_rad_(float(radians(desc.rotation_deg))),
      visible_(desc.visible_to_camera),
      uniform_spectrum_(desc.color * desc.intensity) {
  map_ = EnvironmentMap::from_texels(std::move(texels), width, height, scale_);
  average_luminance_ = map_.average_luminance();
}

Vec3f EnvironmentLight::direction_from_uv(float u, float v) const {
  const float theta = kPiF * v, phi = 2 * kPiF * u + rotation_rad_;
  const float st = std::sin(theta);
  return {st * std::cos(phi), st * std::sin(phi), std::cos(theta)};
}

void EnvironmentLight::uv_from_direction(const Vec3f& d, float* u, float* v) const {
  // atan2 rather than acos: accurate near the poles, where sin(theta) enters the pdf.
  const float theta = std::atan2(std::sqrt(d.x * d.x + d.y * d.y), d.z);
  float phi = std::fmod(std::atan2(d.y, d.x) - rotation_rad_, 2 * kPiF);
  if (phi < 0) phi += 2 * kPiF;
  *u = std::min(phi / (2 * kPiF), std::nextafter(1.0f, 0.0f));
  *v = std::min(theta / kPiF, std::nextafter(1.0f, 0.0f));
}

Rgb EnvironmentLight::emitted_rgb(const Vec3f& direction) const {
  if (map_.empty()) return scale_;
  float u, v;
  uv_from_direction(direction, &u, &v);
  return map_.rgb(u, v);
}

SampledSpectrum EnvironmentLight::emitted(const Vec3f& direction, const SampledWavelengths& lambda) const {
  if (map_.empty()) return uniform_spectrum_.sample(lambda);
  float u, v;
  uv_from_direction(direction, &u, &v);
  return map_.radiance(u, v, lambda);
}

bool EnvironmentLight::cosine_sampled(const LightSampleContext& ctx) {
  return ctx.reflection_only && length_squared(ctx.n) > 0;
}

float EnvironmentLight::importance(const LightSampleContext&) const { return kPiF * average_luminance_; }

std::optional<LightSample> EnvironmentLight::sample(const LightSampleContext& ctx, Sample2 u,
                                                    const SampledWavelengths& lambda) const {
  LightSample s;
  s.distance = INFINITY;
  if (map_.empty()) {
    if (cosine_sampled(ctx)) {
      const Vec3f local = sample_cosine_hemisphere(u);
      if (!(local.z > 0)) return std::nullopt;
      s.wi = normalize(Frame3f::from_normal(ctx.n).to_world(local));
      s.pdf = local.z * kInvPiF;
    } else {
      s.wi = sample_uniform_sphere(u);
      s.pdf = kUniformSpherePdf;
    }
    s.L = uniform_spectrum_.sample(lambda);
    return s;
  }
  const EnvironmentMap::UvSample uv = map_.sample(u.x, u.y);
  s.pdf = EnvironmentMap::solid_angle_pdf(uv.pdf, uv.v);
  if (!(s.pdf > 0)) return std::nullopt;
  s.wi = direction_from_uv(uv.u, uv.v);
  s.L = map_.radiance(uv.u, uv.v, lambda);
  return s;
}

float EnvironmentLight::pdf(const LightSampleContext& ctx, const Vec3f& direction) const {
  if (map_.empty()) return cosine_sampled(ctx) ? std::max(0.0f, dot(ctx.n, direction)) * kInvPiF : kUniformSpherePdf;
  float u, v;
  uv_from_direction(direction, &u, &v);
  return EnvironmentMap::solid_angle_pdf(map_.pdf(u, v), v);
}

}  // namespace helix::render
