#include "area_light.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {
namespace {

Vec3f safe_unit(const Vec3d& v, const Vec3f& fallback) {
  const double l = length(v);
  return l > 0 && std::isfinite(l) ? Vec3f(v / l) : fallback;
}

// The light's frame: n towards the target, t along the part of `up` orthogonal to n.
Frame3f light_frame(const AreaLightDesc& desc) {
  const Vec3f n = safe_unit(desc.target - desc.position, Vec3f(0, 0, -1));
  Vec3d up = desc.up - Vec3d(n) * dot(desc.up, Vec3d(n));
  if (!(length_squared(up) > 1e-12)) up = Vec3d(Frame3f::from_normal(n).t);
  const Vec3f t = Vec3f(normalize(up));
  return Frame3f(cross(t, n), t, n);
}

}  // namespace

// ---------------------------------------------------------------- shared

AreaLight::AreaLight(const AreaLightDesc& desc, const Rgb& radiance_rgb)
    : center_(desc.position),
      frame_(light_frame(desc)),
      two_sided_(desc.two_sided),
      visible_(desc.visible_to_camera),
      luminance_(luminance(radiance_rgb)),
      spectrum_(radiance_rgb) {
  const float spread = float(clamp(double(desc.spread_deg), 0.5, 90.0));
  cos_spread_ = spread >= 90 ? 0.0f : std::cos(float(radians(spread)));
}

float AreaLight::direction_weight(float cos_emit) const {
  if (cos_emit < 0 && !two_sided_) return 0;
  return std::abs(cos_emit) >= cos_spread_ ? 1.0f : 0.0f;
}

SampledSpectrum AreaLight::emitted(const Vec3f& wi, const SampledWavelengths& lambda) const {
  const float w = direction_weight(-dot(frame_.n, wi));
  return w > 0 ? spectrum_.sample(lambda) * w : SampledSpectrum(0.0f);
}

float AreaLight::importance(const LightSampleContext& ctx) const {
  // Radiance x solid angle x the best receiver cosine (Conty Estevez & Kulla 2018's
  // importance with the emitter's cone collapsed to its normal).
  const Vec3f to_light = center_ - ctx.p;
  const float d2 = length_squared(to_light), d = std::sqrt(d2);
  if (!(d > 0)) return luminance_;
  const Vec3f w = to_light / d;
  const float cos_emit = -dot(frame_.n, w);  // > 0 exactly when ctx.p is on the emitting side
  if (!two_sided_ && cos_emit <= 0) return 0;
  float receiver = 1;
  if (ctx.reflection_only && length_squared(ctx.n) > 0) receiver = max_cosine_towards_sphere(ctx.n, w, d, bounding_radius_);
  // Solid angle ~ A cos / d^2, with the cosine bounded over the light's extent (seen
  // edge-on close up, its far parts still face the receiver), at most a hemisphere.
  const float cos_bound = std::min(1.0f, std::abs(cos_emit) + std::min(1.0f, bounding_radius_ / d));
  const float solid_angle = std::min(2 * kPiF, area_ * cos_bound / std::max(d2, sqr(bounding_radius_)));
  return luminance_ * solid_angle * receiver;
}

std::optional<float> AreaLight::intersect_plane(const Vec3f& origin, const Vec3f& direction, float t_max, float* x,
                                                float* y) const {
  const float denom = dot(direction, frame_.n);
  if (std::abs(denom) < 1e-12f) return std::nullopt;
  const float t = dot(center_ - origin, frame_.n) / denom;
  if (!(t > 0 && t < t_max)) return std::nullopt;
  const Vec3f local = origin + direction * t - center_;
  *x = dot(local, frame_.s);
  *y = dot(local, frame_.t);
  return t;
}

std::optional<LightSample> AreaLight::sample_at(const Vec3f& p, const Vec3f& q, float pdf_if_known,
                                                const SampledWavelengths& lambda) const {
  const Vec3f d = q - p;
  const float dist2 = length_squared(d);
  if (!(dist2 > 0)) return std::nullopt;
  const float dist = std::sqrt(dist2);
  LightSample s;
  s.wi = d / dist;
  const float cos_emit = -dot(frame_.n, s.wi);
  const float w = direction_weight(cos_emit);
  if (w == 0 || std::abs(cos_emit) < 1e-7f) return std::nullopt;
  s.distance = dist;
  s.pdf = pdf_if_known > 0 ? pdf_if_known : dist2 / (area_ * std::abs(cos_emit));
  s.L = spectrum_.sample(lambda) * w;
  return s;
}

// ---------------------------------------------------------------- rectangle

RectLight::RectLight(const AreaLightDesc& desc, const Rgb& radiance_rgb) : AreaLight(desc, radiance_rgb) {
  half_w_ = float(std::max(desc.width, 1e-6) / 2);
  half_h_ = float(std::max(desc.height, 1e-6) / 2);
  area_ = 4 * half_w_ * half_h_;
  bounding_radius_ = std::sqrt(half_w_ * half_w_ + half_h_ * half_h_);
}

SphericalRectangle RectLight::spherical_rectangle(const Vec3f& p) const {
  const Vec3f corner = center_ - frame_.s * half_w_ - frame_.t * half_h_;
  return SphericalRectangle(p, corner, frame_.s, frame_.t, 2 * half_w_, 2 * half_h_);
}

bool RectLight::by_solid_angle(const SphericalRectangle& r) const {
  return r.solid_angle() > SphericalRectangle::kMinSolidAngle;
}

std::optional<LightSample> RectLight::sample(const LightSampleContext& ctx, Sample2 u,
                                             const SampledWavelengths& lambda) const {
  const SphericalRectangle r = spherical_rectangle(ctx.p);
  if (by_solid_angle(r)) return sample_at(ctx.p, r.sample(u), 1 / r.solid_angle(), lambda);
  const Vec3f q = center_ + frame_.s * ((2 * u.x - 1) * half_w_) + frame_.t * ((2 * u.y - 1) * half_h_);
  return sample_at(ctx.p, q, 0, lambda);
}

float RectLight::pdf(const LightSampleContext& ctx, const Vec3f& wi) const {
  float x = 0, y = 0;
  const auto t = intersect_plane(ctx.p, wi, INFINITY, &x, &y);
  if (!t || std::abs(x) > half_w_ || std::abs(y) > half_h_) return 0;
  const float cos_emit = dot(frame_.n, wi);
  if (direction_weight(-cos_emit) == 0 || std::abs(cos_emit) < 1e-7f) return 0;
  const SphericalRectangle r = spherical_rectangle(ctx.p);
  if (by_solid_angle(r)) return 1 / r.solid_angle();
  return *t * *t / (area_ * std::abs(cos_emit));
}

std::optional<float> RectLight::intersect(const Vec3f& origin, const Vec3f& direction, float t_max) const {
  float x = 0, y = 0;
  const auto t = intersect_plane(origin, direction, t_max, &x, &y);
  if (!t || std::abs(x) > half_w_ || std::abs(y) > half_h_) return std::nullopt;
  return t;
}

// ---------------------------------------------------------------- disk

DiskLight::DiskLight(const AreaLightDesc& desc, const Rgb& radiance_rgb) : AreaLight(desc, radiance_rgb) {
  radius_ = float(std::max(desc.width, 1e-6) / 2);
  area_ = kPiF * radius_ * radius_;
  bounding_radius_ = radius_;
}

std::optional<LightSample> DiskLight::sample(const LightSampleContext& ctx, Sample2 u,
                                             const SampledWavelengths& lambda) const {
  const Sample2 d = sample_concentric_disk(u);
  const Vec3f q = center_ + frame_.s * (d.x * radius_) + frame_.t * (d.y * radius_);
  return sample_at(ctx.p, q, 0, lambda);
}

float DiskLight::pdf(const LightSampleContext& ctx, const Vec3f& wi) const {
  const auto t = intersect(ctx.p, wi, INFINITY);
  const float cos_emit = dot(frame_.n, wi);
  if (!t || direction_weight(-cos_emit) == 0 || std::abs(cos_emit) < 1e-7f) return 0;
  return *t * *t / (area_ * std::abs(cos_emit));
}

std::optional<float> DiskLight::intersect(const Vec3f& origin, const Vec3f& direction, float t_max) const {
  float x = 0, y = 0;
  const auto t = intersect_plane(origin, direction, t_max, &x, &y);
  if (!t || x * x + y * y > radius_ * radius_) return std::nullopt;
  return t;
}

}  // namespace helix::render
