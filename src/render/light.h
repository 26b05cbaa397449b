#pragma once
// The light interface (as pbrt-v4's base/light.h): every light can be sampled from a
// shading point (next-event estimation), evaluated for a ray that reaches it, and asked
// for the density with which it would have sampled that ray, so that the integrator
// combines both strategies with one MIS weight whatever the light. Area lights are not
// in the BVH: a ray reaches them through intersect(); infinite lights (environment,
// distant cones) are reached by rays that escape the scene.
#include <optional>

#include "helix/core/vector.h"
#include "helix/render/spectrum.h"
#include "sampling.h"

namespace helix::render {

/// The shading point a light is sampled from.
struct LightSampleContext {
  Vec3f p;                      // world position
  Vec3f n{0, 0, 0};             // shading normal turned to the side of wo; zero = unknown
  bool reflection_only = true;  // the BSDF has no transmission: light below n is useless
};

struct LightSample {
  SampledSpectrum L;   // incident radiance (irradiance for a delta light)
  Vec3f wi;            // unit direction towards the light
  float distance = 0;  // to the sampled point (INFINITY for infinite lights)
  float pdf = 0;       // solid-angle density (1 for a delta light), light choice excluded
  bool delta = false;
};

class Light {
 public:
  virtual ~Light() = default;

  virtual std::optional<LightSample> sample(const LightSampleContext& ctx, Sample2 u,
                                            const SampledWavelengths& lambda) const = 0;
  /// Solid-angle density of sample() from ctx producing direction wi (a ray that does
  /// reach this light); 0 for delta lights.
  virtual float pdf(const LightSampleContext& ctx, const Vec3f& wi) const = 0;
  /// Radiance arriving along a ray towards wi that reaches the light.
  virtual SampledSpectrum emitted(const Vec3f& wi, const SampledWavelengths& lambda) const = 0;
  /// Area lights: distance to the light along the ray, if it is hit before t_max.
  virtual std::optional<float> intersect(const Vec3f& /*origin*/, const Vec3f& /*direction*/,
                                         float /*t_max*/) const {
    return std::nullopt;
  }
  /// Estimate of the unoccluded irradiance the light gives at ctx (luminance), used to
  /// choose lights in proportion to what they contribute. 0 only where the light
  /// provably contributes nothing (behind a one-sided emitter, below the surface).
  virtual float importance(const LightSampleContext& ctx) const = 0;

  virtual bool infinite() const = 0;
  virtual bool delta() const { return false; }
  virtual bool visible_to_camera() const = 0;
};

/// Largest cosine between the normal n and any direction from the shading point into a
/// sphere of the given radius at distance d in direction w (unit): the receiver's
/// part of the light-tree importance of Conty Estevez & Kulla 2018 (eq. 3), with a
/// sphere bound instead of a box.
float max_cosine_towards_sphere(const Vec3f& n, const Vec3f& w, float d, float radius);

}  // namespace helix::render
