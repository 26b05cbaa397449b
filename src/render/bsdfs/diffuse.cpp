// Lambertian (ideal diffuse) reflection.
//
//   f(wo, wi) = rho / pi   for wo, wi on the same side,
//
// rho = the material's base_color uplifted to a reflectance spectrum (Jakob & Hanika
// 2019, "A Low-Dimensional Function Space for Efficient Spectral Upsampling"), sampled at
// the path's wavelengths. Albedo = rho exactly: a white diffuse surface passes the white
// furnace.
//
// Sampling: cosine-weighted hemisphere (Malley's method on Shirley & Chiu's concentric
// disk), pdf = cos(wi) / pi, so the sample weight f cos / pdf = rho. Two-sided: a wo
// below the surface samples the lower hemisphere.
#include "helix/render/bsdfs/diffuse.h"

#include "helix/render/microfacet.h"  // mirror_to_upper
#include "sampling.h"

namespace helix::render {

SampledSpectrum DiffuseBsdf::eval(Vec3f wo, Vec3f wi) const {
  mirror_to_upper(wo, wi);
  if (wo.z <= 0 || wi.z <= 0) return {};
  return albedo_ * kInvPiF;
}

std::optional<BsdfSample> DiffuseBsdf::sample(Vec3f wo, float, float u0, float u1) const {
  if (wo.z == 0 || albedo_.is_black()) return std::nullopt;
  Vec3f wi = sample_cosine_hemisphere({u0, u1});
  if (wi.z <= 0) return std::nullopt;
  const float pdf = wi.z * kInvPiF;
  if (wo.z < 0) wi.z = -wi.z;
  return BsdfSample{albedo_ * kInvPiF, wi, pdf, kBsdfReflection | kBsdfDiffuse, 1};
}

float DiffuseBsdf::pdf(Vec3f wo, Vec3f wi) const {
  mirror_to_upper(wo, wi);
  if (wo.z <= 0 || wi.z <= 0) return 0;
  return wi.z * kInvPiF;
}

}  // namespace helix::render
