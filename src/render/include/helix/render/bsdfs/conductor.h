#pragma once
// Rough or smooth metal: GGX with the exact spectral conductor Fresnel and Kulla-Conty
// multiple-scattering compensation, two-sided. Model, references and sampling:
// src/render/bsdfs/conductor.cpp.
#include <optional>

#include "helix/core/vector.h"
#include "helix/render/bsdf_sample.h"
#include "helix/render/microfacet.h"
#include "helix/render/spectrum.h"

namespace helix::render {

class ConductorBsdf {
 public:
  /// eta + i k: complex IOR at the path's wavelengths; f_avg: hemispherical average of
  /// the Fresnel reflectance (before reflectance_scale). compensation: the directional
  /// albedo of the distribution with F = 1, or null for single scattering only.
  /// perfect_mirror: F = reflectance_scale at every angle (eta, k, f_avg ignored).
  ConductorBsdf(const TrowbridgeReitz& distribution, const SampledSpectrum& eta, const SampledSpectrum& k,
                const SampledSpectrum& f_avg, const MicrofacetAlbedoTable* compensation, float reflectance_scale,
                bool perfect_mirror);
  SampledSpectrum eval(Vec3f wo, Vec3f wi) const;
  std::optional<BsdfSample> sample(Vec3f wo, float uc, float u0, float u1) const;
  float pdf(Vec3f wo, Vec3f wi) const;
  BsdfFlags flags() const;
  SampledSpectrum fresnel(float cos_theta) const;

 private:
  float multiple_scattering_weight(Vec3f wo) const;  // probability of the compensation lobe
  TrowbridgeReitz distrib_;
  SampledSpectrum eta_, k_, f_ms_;
  const MicrofacetAlbedoTable* compensation_ = nullptr;
  float scale_ = 1;
  bool perfect_mirror_ = false;
};

}  // namespace helix::render
