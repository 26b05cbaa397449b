// Conductor (metal): rough GGX reflection with the exact spectral Fresnel of a metal and
// multiple-scattering energy compensation; a perfect mirror below alpha 1e-3.
//
// Single scattering (Walter et al. 2007, "Microfacet Models for Refraction through Rough
// Surfaces", eq. 20), wm = the half vector of wo and wi:
//   f_single(wo, wi) = F(|wo . wm|) D(wm) G(wo, wi) / (4 cos(wo) cos(wi)),
// D = anisotropic Trowbridge-Reitz (GGX) with alpha_x along the wire and alpha_y across,
// G = height-correlated Smith masking-shadowing (Heitz 2014, "Understanding the
// Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 99), F = the unpolarised
// Fresnel reflectance of the complex IOR eta + i k at each of the path's wavelengths
// (Born & Wolf, section 14.2; microfacet.cpp), times reflectance_scale.
//
// Multiple scattering (Kulla & Conty 2017, "Revisiting Physically Based Shading at
// Imageworks", SIGGRAPH course notes): single scattering loses the light that bounces
// between microfacets (over 5 % at alpha 0.5 beyond 60 degrees). It is returned by
//   f = f_single + F_ms (1 - E(wo)) (1 - E(wi)) / (pi (1 - E_avg)),
//   F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)),
// E(w) = the directional albedo of f_single with F = 1 (the material's
// MicrofacetAlbedoTable), E_avg its cosine-weighted average, F_avg = 2 int F(mu) mu dmu
// per wavelength (tabulated per material at 5 nm from its n, k; material.cpp). With
// F = 1 the albedo is exactly 1 up to table accuracy (measured within 0.4 % for alpha
// 0.05-1). The added lobe is symmetric in wo, wi, so f stays reciprocal.
//
// Sampling: with probability 1 - E(wo) the cosine lobe, otherwise a visible normal
// (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4)) reflected:
//   pdf(wi) = E(wo) D_visible(wo, wm) / (4 |wo . wm|) + (1 - E(wo)) cos(wi) / pi.
// Smooth (alpha < 1e-3 on both axes): a delta reflection of weight F / |cos wi|.
// Two-sided: a wo below the surface is mirrored above.
#include "helix/render/bsdfs/conductor.h"

#include <algorithm>
#include <cmath>

#include "sampling.h"

namespace helix::render {

ConductorBsdf::ConductorBsdf(const TrowbridgeReitz& distribution, const SampledSpectrum& eta,
                             const SampledSpectrum& k, const SampledSpectrum& f_avg,
                             const MicrofacetAlbedoTable* compensation, float reflectance_scale, bool perfect_mirror)
    : distrib_(distribution), eta_(eta), k_(k), compensation_(compensation), scale_(reflectance_scale),
      perfect_mirror_(perfect_mirror) {
  if (distrib_.effectively_smooth() || compensation_ == nullptr || compensation_->empty() ||
      !(1 - compensation_->average() > 1e-5f)) {
    compensation_ = nullptr;  // nothing to compensate (a smooth mirror has E = 1)
    return;
  }
  // Kulla-Conty: the energy the multiple-scattering lobe returns, per wavelength.
  const float e_avg = compensation_->average();
  for (int i = 0; i < kSpectrumSamples; ++i) {
    const float fa = std::clamp((perfect_mirror_ ? 1.0f : f_avg[i]) * scale_, 0.0f, 1.0f);
    f_ms_[i] = fa * fa * e_avg / (1 - fa * (1 - e_avg));
  }
}

BsdfFlags ConductorBsdf::flags() const {
  return distrib_.effectively_smooth() ? kBsdfReflection | kBsdfSpecular : kBsdfReflection | kBsdfGlossy;
}

SampledSpectrum ConductorBsdf::fresnel(float cos_theta) const {
  if (perfect_mirror_) return SampledSpectrum(scale_);
  return fresnel_conductor(cos_theta, eta_, k_) * scale_;
}

float ConductorBsdf::multiple_scattering_weight(Vec3f wo) const {
  if (!compensation_) return 0;
  return std::clamp(1 - compensation_->albedo(wo), 0.0f, 1.0f);
}

SampledSpectrum ConductorBsdf::eval(Vec3f wo, Vec3f wi) const {
  if (distrib_.effectively_smooth()) return {};
  mirror_to_upper(wo, wi);
  if (wo.z <= 0 || wi.z <= 0) return {};
  Vec3f wm;
  if (!half_vector(wo, wi, &wm)) return {};
  SampledSpectrum f = fresnel(std::abs(dot(wo, wm))) * microfacet_reflection(distrib_, wo, wi, wm);
  if (compensation_) {
    const float e_o = compensation_->albedo(wo), e_i = compensation_->albedo(wi);
    f += f_ms_ * ((1 - e_o) * (1 - e_i) / (kPiF * (1 - compensation_->average())));
  }
  return f;
}

std::optional<BsdfSample> ConductorBsdf::sample(Vec3f wo, float uc, float u0, float u1) const {
  if (wo.z == 0) return std::nullopt;
  if (distrib_.effectively_smooth()) {
    const Vec3f wi = reflect_about_normal(wo);
    return BsdfSample{fresnel(std::abs(wo.z)) / std::abs(wi.z), wi, 1, kBsdfReflection | kBsdfSpecular, 1};
  }
  const bool below = wo.z < 0;
  Vec3f up = wo;
  if (below) up.z = -up.z;
  Vec3f wi;
  if (uc < multiple_scattering_weight(up)) {
    wi = sample_cosine_hemisphere({u0, u1});
  } else {
    const Vec3f wm = distrib_.sample_visible_normal(up, u0, u1);
    wi = reflect(up, wm);
  }
  if (!(wi.z > 0)) return std::nullopt;
  if (below) wi.z = -wi.z;
  const float p = pdf(wo, wi);
  if (!(p > 0)) return std::nullopt;
  return BsdfSample{eval(wo, wi), wi, p, kBsdfReflection | kBsdfGlossy, 1};
}

float ConductorBsdf::pdf(Vec3f wo, Vec3f wi) const {
  if (distrib_.effectively_smooth()) return 0;
  mirror_to_upper(wo, wi);
  if (wo.z <= 0 || wi.z <= 0) return 0;
  Vec3f wm;
  if (!half_vector(wo, wi, &wm)) return 0;
  const float p_ms = multiple_scattering_weight(wo);
  return (1 - p_ms) * microfacet_reflection_pdf(distrib_, wo, wm) + p_ms * wi.z * kInvPiF;
}

}  // namespace helix::render
