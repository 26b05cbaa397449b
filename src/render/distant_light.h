#pragma once
// A distant light: a delta direction, or a small cone of constant radiance (the sun,
// angular diameter 0.53 degrees) sampled uniformly in solid angle.
#include "helix/core/frame.h"
#include "helix/render/color.h"
#include "helix/render/description.h"
#include "light.h"

namespace helix::render {

class DistantLight final : public Light {
 public:
  explicit DistantLight(const DistantLightDesc& desc);
  std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                    const SampledWavelengths& lambda) const override;
  float pdf(const LightSampleContext& ctx, const Vec3f& wi) const override;
  /// Radiance seen along a ray escaping towards wi (0 for a delta light).
  SampledSpectrum emitted(const Vec3f& wi, const SampledWavelengths& lambda) const override;
  float importance(const LightSampleContext& ctx) const override;
  bool infinite() const override { return true; }
  bool delta() const override { return cos_max_ >= 1; }
  bool visible_to_camera() const override { return false; }

 private:
  Frame3f frame_;
  float cos_max_ = 1;
  float irradiance_ = 0;
  float radiance_scale_ = 0;  // radiance of the disk = irradiance / (pi sin^2)
  float luminance_ = 0;       // of the irradiance
  RgbIlluminantSpectrum spectrum_;
};

}  // namespace helix::render
