#pragma once
// The environment: a uniform radiance or a lat-long HDR map (row 0 = up, +z),
// importance-sampled by its luminance. A uniform environment seen from a reflecting
// surface is sampled by the cosine about the surface normal (what a diffuse BSDF
// would do), the rest of the sphere being useless to it.
#include <vector>

#include "distribution.h"
#include "helix/render/color.h"
#include "helix/render/description.h"
#include "light.h"

namespace helix::render {

/// RGB -> illuminant spectrum for many colours at render time (environment texels):
/// a linear combination of three uplifted basis illuminants, so the map is exact in
/// RGB (to_rgb is linear) and costs three sigmoid evaluations per lookup.
class LinearRgbUplift {
 public:
  LinearRgbUplift();
  SampledSpectrum operator()(const Rgb& rgb, const SampledWavelengths& lambda) const;

 private:
  RgbIlluminantSpectrum basis_[3];
  float inverse_[3][3];
};

class EnvironmentLight final : public Light {
 public:
  /// Throws InputError if the map cannot be read.
  EnvironmentLight(const EnvironmentDesc& desc, const LinearRgbUplift* uplift);
  /// Directly from linear RGB texels (tests), lat-long, row 0 = up (+z).
  EnvironmentLight(std::vector<Rgb> texels, int width, int height, const EnvironmentDesc& desc,
                   const LinearRgbUplift* uplift);

  std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                    const SampledWavelengths& lambda) const override;
  float pdf(const LightSampleContext& ctx, const Vec3f& wi) const override;
  SampledSpectrum emitted(const Vec3f& wi, const SampledWavelengths& lambda) const override;
  float importance(const LightSampleContext& ctx) const override;
  bool infinite() const override { return true; }
  bool visible_to_camera() const override { return visible_; }

  Rgb emitted_rgb(const Vec3f& direction) const;
  bool uniform() const { return texels_.empty(); }
  float average_luminance() const { return average_luminance_; }

  /// Lat-long mapping (exposed for tests): direction <-> (u, v) in [0,1)^2.
  Vec3f direction_from_uv(float u, float v) const;
  void uv_from_direction(const Vec3f& d, float* u, float* v) const;

 private:
  void build_distribution();
  /// A uniform environment seen from a reflecting surface: cosine sampling about n.
  static bool cosine_sampled(const LightSampleContext& ctx);
  std::vector<Rgb> texels_;
  int width_ = 0, height_ = 0;
  Rgb scale_{1, 1, 1};  // tint * intensity
  float rotation_rad_ = 0;
  bool visible_ = true;
  float average_luminance_ = 1;
  RgbIlluminantSpectrum uniform_spectrum_;
  const LinearRgbUplift* uplift_ = nullptr;
  Distribution2D distribution_;
};

}  // namespace helix::render
