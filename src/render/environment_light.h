#pragma once
// The environment: a uniform radiance, or a lat-long HDR map (EnvironmentMap: filtered
// lookups, sigmoid-uplifted texels, importance sampling by luminance), rotated about
// world up. A uniform environment seen from a reflecting surface is sampled by the
// cosine about the surface normal (what a diffuse BSDF would do: the other half of the
// sphere is useless to it).
#include <optional>
#include <vector>

#include "environment_map.h"
#include "helix/render/color.h"
#include "helix/render/description.h"
#include "light.h"

namespace helix::render {

class EnvironmentLight final : public Light {
 public:
  /// Throws InputError if the map cannot be read.
  explicit EnvironmentLight(const EnvironmentDesc& desc);
  /// Directly from linear RGB texels (tests), lat-long, row 0 = up (+z).
  EnvironmentLight(std::vector<Rgb> texels, int width, int height, const EnvironmentDesc& desc);

  std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                    const SampledWavelengths& lambda) const override;
  float pdf(const LightSampleContext& ctx, const Vec3f& wi) const override;
  SampledSpectrum emitted(const Vec3f& wi, const SampledWavelengths& lambda) const override;
  /// pi x the mean luminance: the irradiance of a surface open to a uniform sky.
  float importance(const LightSampleContext& ctx) const override;
  bool infinite() const override { return true; }
  bool visible_to_camera() const override { return visible_; }

  Rgb emitted_rgb(const Vec3f& direction) const;
  bool uniform() const { return map_.empty(); }

  /// Lat-long mapping (exposed for tests): direction <-> (u, v) in [0,1)^2.
  Vec3f direction_from_uv(float u, float v) const;
  void uv_from_direction(const Vec3f& d, float* u, float* v) const;

 private:
  /// A uniform environment seen from a reflecting surface: cosine sampling about n.
  static bool cosine_sampled(const LightSampleContext& ctx);
  EnvironmentMap map_;  // empty: uniform
  Rgb scale_{1, 1, 1};  // tint * intensity
  float rotation_rad_ = 0;
  bool visible_ = true;
  float average_luminance_ = 1;
  RgbIlluminantSpectrum uniform_spectrum_;
};

}  // namespace helix::render
