#pragma once
// Smooth or rough (GGX) dielectric interface with reflection and transmission, tinted
// transmission. Model, references and sampling: src/render/bsdfs/dielectric.cpp.
#include <optional>

#include "helix/core/vector.h"
#include "helix/render/bsdf_sample.h"
#include "helix/render/microfacet.h"
#include "helix/render/spectrum.h"

namespace helix::render {

class DielectricBsdf {
 public:
  /// eta = IOR inside / outside (wo.z < 0 = seen from inside); every transmission is
  /// multiplied by tint.
  DielectricBsdf(const TrowbridgeReitz& distribution, float eta, const SampledSpectrum& tint,
                 TransportMode mode = TransportMode::Radiance)
      : distrib_(distribution), eta_(eta), tint_(tint), mode_(mode) {}
  SampledSpectrum eval(Vec3f wo, Vec3f wi) const;
  std::optional<BsdfSample> sample(Vec3f wo, float uc, float u0, float u1) const;
  float pdf(Vec3f wo, Vec3f wi) const;
  BsdfFlags flags() const;

 private:
  bool specular() const { return eta_ == 1 || distrib_.effectively_smooth(); }
  std::optional<BsdfSample> sample_specular(Vec3f wo, float uc) const;
  std::optional<BsdfSample> sample_rough(Vec3f wo, float uc, float u0, float u1) const;
  TrowbridgeReitz distrib_;
  float eta_ = 1.5f;
  SampledSpectrum tint_{1.0f};
  TransportMode mode_ = TransportMode::Radiance;
};

}  // namespace helix::render
