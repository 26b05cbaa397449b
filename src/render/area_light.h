#pragma once
// Planar area lights: rectangles (sampled uniformly in solid angle as spherical
// rectangles) and disks (sampled uniformly by area). Both emit a constant RGB radiance
// uplifted to an illuminant spectrum, from one side or both, optionally limited to a
// cone about the normal (a honeycomb grid: `spread`, a hard cutoff).
#include "helix/core/frame.h"
#include "helix/render/color.h"
#include "helix/render/description.h"
#include "light.h"

namespace helix::render {

/// What rectangles and disks share: placement, emission and the importance estimate.
class AreaLight : public Light {
 public:
  AreaLight(const AreaLightDesc& desc, const Rgb& radiance_rgb);

  SampledSpectrum emitted(const Vec3f& wi, const SampledWavelengths& lambda) const override;
  float importance(const LightSampleContext& ctx) const override;
  bool infinite() const override { return false; }
  bool visible_to_camera() const override { return visible_; }
  float area() const { return area_; }

 protected:
  /// Emission weight (0 or 1) towards a receiver seen under cos_emit (cosine between
  /// the light's normal and the direction from the light to the receiver).
  float direction_weight(float cos_emit) const;
  /// Intersection of the ray with the light's plane, in the light's (s, t) coordinates.
  std::optional<float> intersect_plane(const Vec3f& origin, const Vec3f& direction, float t_max, float* x,
                                       float* y) const;
  /// A sample at point q of the light, drawn with solid-angle density pdf.
  std::optional<LightSample> sample_at(const Vec3f& p, const Vec3f& q, float pdf_if_known,
                                       const SampledWavelengths& lambda) const;
  float bounding_radius() const { return bounding_radius_; }

  Vec3f center_;
  Frame3f frame_;  // n = emitting side
  float area_ = 1;
  float bounding_radius_ = 1;

 private:
  bool two_sided_ = false;
  float cos_spread_ = 0;
  bool visible_ = false;
  float luminance_ = 0;
  RgbIlluminantSpectrum spectrum_;
};

class RectLight final : public AreaLight {
 public:
  RectLight(const AreaLightDesc& desc, const Rgb& radiance_rgb);
  std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                    const SampledWavelengths& lambda) const override;
  float pdf(const LightSampleContext& ctx, const Vec3f& wi) const override;
  std::optional<float> intersect(const Vec3f& origin, const Vec3f& direction, float t_max) const override;

 private:
  /// Seen from far away a rectangle is sampled by area: its solid angle is too small to
  /// be computed accurately, and area sampling is then uniform in solid angle anyway.
  bool by_solid_angle(const SphericalRectangle& r) const;
  SphericalRectangle spherical_rectangle(const Vec3f& p) const;
  float half_w_ = 50, half_h_ = 50;
};

class DiskLight final : public AreaLight {
 public:
  DiskLight(const AreaLightDesc& desc, const Rgb& radiance_rgb);
  std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                    const SampledWavelengths& lambda) const override;
  float pdf(const LightSampleContext& ctx, const Vec3f& wi) const override;
  std::optional<float> intersect(const Vec3f& origin, const Vec3f& direction, float t_max) const override;

 private:
  float radius_ = 50;
};

}  // namespace helix::render
