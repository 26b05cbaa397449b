// Dielectric interface: smooth or rough (GGX) reflection and transmission, eta = IOR
// inside / outside (wo.z < 0 = seen from inside).
//
// Rough (Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces"):
// wm = the generalised half vector, normalize(eta' wi + wo) turned to +z (eq. 16), with
// eta' = the relative IOR along the path (eta from outside, 1 / eta from inside, 1 for a
// reflection); F = the unpolarised dielectric Fresnel reflectance at wo . wm.
//   f_r = F D(wm) G(wo, wi) / (4 |cos wo| |cos wi|)                               (eq. 20)
//   f_t = tint (1 - F) D(wm) G(wo, wi) |wi . wm| |wo . wm|
//         / (|cos wi| |cos wo| (wi . wm + wo . wm / eta')^2)  [/ eta'^2 for radiance] (eq. 21)
// D = anisotropic GGX, G = height-correlated Smith (Heitz 2014, eq. 99). Microfacets that
// face away from wo or wi are discarded. The 1 / eta'^2 factor of radiance transport
// (Veach 1997, section 5.2, eq. 5.14) makes f_t obey the generalised reciprocity
// f(wo, wi) / eta_o^2 = f(wi, wo) / eta_i^2.
//
// Sampling: a visible normal (Heitz 2018, "Sampling the GGX Distribution of Visible
// Normals", JCGT 7(4)), then reflection with probability R = F(wo . wm) or refraction
// with probability T = 1 - R:
//   pdf_r = R D_visible(wo, wm) / (4 |wo . wm|),
//   pdf_t = T D_visible(wo, wm) |wi . wm| / (wi . wm + wo . wm / eta')^2   (eq. 17).
// Smooth (alpha < 1e-3 on both axes, or eta = 1): delta reflection and transmission
// chosen with probabilities R and T, weights R / |cos wi| and tint T / |cos wi|.
//
// Limits: single scattering only, no energy compensation (rough glass loses a few
// percent at alpha 0.5); the IOR is constant over wavelength (no dispersion).
#include "helix/render/bsdfs/dielectric.h"

#include <cmath>

namespace helix::render {
namespace {

// Generalised half vector of a dielectric pair, facing +z, and the relative IOR along
// the path. False for degenerate or back-facing configurations.
bool dielectric_half_vector(const Vec3f& wo, const Vec3f& wi, float eta, Vec3f* wm, float* etap) {
  const float cos_o = wo.z, cos_i = wi.z;
  if (cos_o == 0 || cos_i == 0) return false;
  const bool reflect = cos_o * cos_i > 0;
  *etap = reflect ? 1.0f : (cos_o > 0 ? eta : 1 / eta);
  Vec3f h = wi * *etap + wo;
  const float l2 = length_squared(h);
  if (!(l2 > 1e-12f)) return false;
  h = h / std::sqrt(l2);
  if (h.z < 0) h = -h;
  // Discard back-facing microfacets.
  if (dot(h, wi) * cos_i < 0 || dot(h, wo) * cos_o < 0) return false;
  *wm = h;
  return true;
}

}  // namespace

BsdfFlags DielectricBsdf::flags() const {
  const BsdfFlags lobe = specular() ? kBsdfSpecular : kBsdfGlossy;
  return (eta_ == 1 ? kBsdfTransmission : kBsdfReflection | kBsdfTransmission) | lobe;
}

std::optional<BsdfSample> DielectricBsdf::sample(Vec3f wo, float uc, float u0, float u1) const {
  if (wo.z == 0) return std::nullopt;
  if (specular()) return sample_specular(wo, uc);
  return sample_rough(wo, uc, u0, u1);
}

std::optional<BsdfSample> DielectricBsdf::sample_specular(Vec3f wo, float uc) const {
  const float R = fresnel_dielectric(wo.z, eta_), T = 1 - R;
  if (uc < R / (R + T)) {
    const Vec3f wi = reflect_about_normal(wo);
    return BsdfSample{SampledSpectrum(R / std::abs(wi.z)), wi, R / (R + T), kBsdfReflection | kBsdfSpecular, 1};
  }
  Vec3f wi;
  float etap = 1;
  if (!refract(wo, Vec3f(0, 0, 1), eta_, &wi, &etap) || !valid_direction(wi)) return std::nullopt;
  SampledSpectrum ft = tint_ * (T / std::abs(wi.z));
  if (mode_ == TransportMode::Radiance) ft /= etap * etap;
  return BsdfSample{ft, wi, T / (R + T), kBsdfTransmission | kBsdfSpecular, etap};
}

// Sample a visible microfacet, then reflect or refract about it.
std::optional<BsdfSample> DielectricBsdf::sample_rough(Vec3f wo, float uc, float u0, float u1) const {
  const Vec3f wm = distrib_.sample_visible_normal(wo, u0, u1);
  const float R = fresnel_dielectric(dot(wo, wm), eta_), T = 1 - R;
  Vec3f wi;
  BsdfFlags flags;
  float etap = 1;
  if (uc < R / (R + T)) {
    wi = reflect(wo, wm);
    if (!same_hemisphere(wo, wi)) return std::nullopt;
    flags = kBsdfReflection | kBsdfGlossy;
  } else {
    if (!refract(wo, wm, eta_, &wi, &etap) || same_hemisphere(wo, wi) || !valid_direction(wi)) return std::nullopt;
    flags = kBsdfTransmission | kBsdfGlossy;
  }
  if (!valid_direction(wi)) return std::nullopt;
  wi = normalize(wi);
  const float p = pdf(wo, wi);
  if (!(p > 0)) return std::nullopt;
  return BsdfSample{eval(wo, wi), wi, p, flags, etap};
}

SampledSpectrum DielectricBsdf::eval(Vec3f wo, Vec3f wi) const {
  if (specular()) return {};
  Vec3f wm;
  float etap;
  if (!dielectric_half_vector(wo, wi, eta_, &wm, &etap)) return {};
  const float F = fresnel_dielectric(dot(wo, wm), eta_);
  if (same_hemisphere(wo, wi))
    return SampledSpectrum(distrib_.D(wm) * distrib_.G(wo, wi) * F / std::abs(4 * wo.z * wi.z));
  const float denom = sqr(dot(wi, wm) + dot(wo, wm) / etap) * wi.z * wo.z;
  if (denom == 0) return {};
  float ft = distrib_.D(wm) * (1 - F) * distrib_.G(wo, wi) * std::abs(dot(wi, wm) * dot(wo, wm) / denom);
  if (mode_ == TransportMode::Radiance) ft /= etap * etap;
  if (!std::isfinite(ft)) return {};
  return tint_ * ft;
}

float DielectricBsdf::pdf(Vec3f wo, Vec3f wi) const {
  if (specular()) return 0;
  Vec3f wm;
  float etap;
  if (!dielectric_half_vector(wo, wi, eta_, &wm, &etap)) return 0;
  const float R = fresnel_dielectric(dot(wo, wm), eta_), T = 1 - R;
  float p;
  if (same_hemisphere(wo, wi)) {
    p = distrib_.D_visible(wo, wm) / (4 * std::abs(dot(wo, wm))) * R / (R + T);
  } else {
    const float denom = sqr(dot(wi, wm) + dot(wo, wm) / etap);
    if (denom == 0) return 0;
    p = distrib_.D_visible(wo, wm) * std::abs(dot(wi, wm)) / denom * T / (R + T);
  }
  return std::isfinite(p) ? p : 0.0f;
}

}  // namespace helix::render
