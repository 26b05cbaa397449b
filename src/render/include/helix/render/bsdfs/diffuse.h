#pragma once
// Lambertian reflection of a spectral albedo, two-sided. Model and sampling:
// src/render/bsdfs/diffuse.cpp.
#include <optional>

#include "helix/core/vector.h"
#include "helix/render/bsdf_sample.h"
#include "helix/render/spectrum.h"

namespace helix::render {

class DiffuseBsdf {
 public:
  explicit DiffuseBsdf(const SampledSpectrum& albedo) : albedo_(albedo) {}
  SampledSpectrum eval(Vec3f wo, Vec3f wi) const;
  std::optional<BsdfSample> sample(Vec3f wo, float uc, float u0, float u1) const;
  float pdf(Vec3f wo, Vec3f wi) const;
  BsdfFlags flags() const { return albedo_.is_black() ? kBsdfNone : kBsdfReflection | kBsdfDiffuse; }

 private:
  SampledSpectrum albedo_;
};

}  // namespace helix::render
