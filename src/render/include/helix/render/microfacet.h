#pragma once
// Trowbridge-Reitz (GGX) microfacet distribution, Fresnel equations, the GGX reflection
// terms the BSDFs share, and the albedo tables used for multiple-scattering energy
// compensation. All directions are in the local shading frame: z = normal, x = tangent
// along the wire (alpha_x = alpha_along), y = across the wire (alpha_y = alpha_across).
#include <algorithm>
#include <cmath>
#include <vector>

#include "helix/core/math.h"
#include "helix/core/vector.h"
#include "helix/render/spectrum.h"

namespace helix::render {

// ---------------------------------------------------------------- local-frame trig

inline float cos_theta(const Vec3f& w) { return w.z; }
inline float abs_cos_theta(const Vec3f& w) { return std::abs(w.z); }
inline float cos2_theta(const Vec3f& w) { return w.z * w.z; }
inline float sin2_theta(const Vec3f& w) { return std::max(0.0f, 1.0f - w.z * w.z); }
inline float tan2_theta(const Vec3f& w) { return sin2_theta(w) / cos2_theta(w); }
inline bool same_hemisphere(const Vec3f& a, const Vec3f& b) { return a.z * b.z > 0; }
inline Vec3f reflect(const Vec3f& wo, const Vec3f& n) { return -wo + n * (2 * dot(wo, n)); }
/// Refract wi about n (n on wi's side) with relative IOR eta = eta_t / eta_i.
/// Returns false on total internal reflection.
bool refract(const Vec3f& wi, Vec3f n, float eta, Vec3f* wt, float* eta_relative = nullptr);
/// Mirror direction of wo about the shading normal (perfect specular reflection).
inline Vec3f reflect_about_normal(const Vec3f& wo) { return {-wo.x, -wo.y, wo.z}; }
/// Reflection-only models are two-sided: mirror the frame so that wo is above.
inline void mirror_to_upper(Vec3f& wo, Vec3f& wi) {
  if (wo.z < 0) {
    wo.z = -wo.z;
    wi.z = -wi.z;
  }
}
/// Finite and not in the tangent plane: usable as a sampled direction.
inline bool valid_direction(const Vec3f& w) {
  return std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) && w.z != 0;
}

// ---------------------------------------------------------------- Fresnel

/// Unpolarised Fresnel reflectance of a dielectric interface; cos_theta_i < 0 means the
/// light arrives from inside (eta = eta_inside / eta_outside).
float fresnel_dielectric(float cos_theta_i, float eta);
/// Exact unpolarised Fresnel reflectance of a conductor with complex IOR eta + i k
/// (relative to the outside medium), from the complex form of the Fresnel equations.
float fresnel_conductor(float cos_theta_i, float eta, float k);
/// The same at the path's wavelengths, in float (n, k clamped to [0, 1e4]).
SampledSpectrum fresnel_conductor(float cos_theta_i, const SampledSpectrum& eta, const SampledSpectrum& k);

// ---------------------------------------------------------------- GGX

class TrowbridgeReitz {
 public:
  TrowbridgeReitz() = default;
  TrowbridgeReitz(float alpha_x, float alpha_y);

  float alpha_x() const { return ax_; }
  float alpha_y() const { return ay_; }
  /// Below this roughness the surface is treated as a perfect specular interface.
  bool effectively_smooth() const { return std::max(ax_, ay_) < 1e-3f; }
  bool isotropic() const { return ax_ == ay_; }

  /// Normal distribution D(wm), normalised so that integral D(wm) cos(wm) dwm = 1.
  float D(const Vec3f& wm) const;
  /// Smith Lambda(w) (auxiliary function of the masking term).
  float lambda(const Vec3f& w) const;
  float G1(const Vec3f& w) const { return 1 / (1 + lambda(w)); }
  /// Height-correlated Smith masking-shadowing (Heitz 2014, "Understanding the
  /// Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 99).
  float G(const Vec3f& wo, const Vec3f& wi) const { return 1 / (1 + lambda(wo) + lambda(wi)); }
  /// Density of visible normals seen from w: G1(w) / |cos w| * D(wm) * max(0, w . wm)
  /// (w below the surface is taken as -w, as in sample_visible_normal).
  float D_visible(const Vec3f& w, const Vec3f& wm) const;
  /// Sample a visible normal (Heitz 2018, "Sampling the GGX Distribution of Visible
  /// Normals", JCGT 7(4)); density D_visible(w, wm). A w below the surface is first
  /// mirrored to z > 0; the result always has wm.z > 0.
  Vec3f sample_visible_normal(const Vec3f& w, float u1, float u2) const;

 private:
  float ax_ = 0.1f, ay_ = 0.1f;
};

// ---------------------------------------------------------------- microfacet reflection
// Shared by the BSDFs with a GGX reflection lobe (conductor, plastic coat and
// clearcoat); wo and wi above the surface.

/// Half vector of a reflection pair, or false when degenerate (wo = -wi).
inline bool half_vector(const Vec3f& wo, const Vec3f& wi, Vec3f* wm) {
  const Vec3f h = wo + wi;
  const float l2 = length_squared(h);
  if (!(l2 > 1e-12f)) return false;
  *wm = h / std::sqrt(l2);
  return true;
}
/// Single-scattering GGX reflection f / F (the Fresnel factor left out):
/// D(wm) G(wo, wi) / (4 cos(wo) cos(wi)) (Walter et al. 2007, eq. 20).
inline float microfacet_reflection(const TrowbridgeReitz& d, const Vec3f& wo, const Vec3f& wi, const Vec3f& wm) {
  return d.D(wm) * d.G(wo, wi) / (4 * wo.z * wi.z);
}
/// Density of wi = reflect(wo, wm) for a VNDF-sampled wm: D_visible(wo, wm) / (4 |wo . wm|)
/// (the Jacobian of the reflection, Walter et al. 2007, eq. 14).
inline float microfacet_reflection_pdf(const TrowbridgeReitz& d, const Vec3f& wo, const Vec3f& wm) {
  const float c = std::abs(dot(wo, wm));
  return c > 0 ? d.D_visible(wo, wm) / (4 * c) : 0.0f;
}

// ---------------------------------------------------------------- albedo tables

/// Directional albedo E(wo) = integral of f_single(wo, wi) cos(wi) dwi of single
/// scattering GGX reflection (Fresnel = 1 for a conductor, or the dielectric Fresnel
/// at the microfacet for a coat), tabulated over (cos theta_o, phi_o); phi only for
/// anisotropic roughness (by symmetry phi in [0, pi/2]). Built once per material by
/// deterministic stratified integration over visible normals; E_avg = (1/pi) integral
/// E(w) cos(w) dw. Used by Kulla & Conty 2017 energy compensation and by the plastic
/// coat-transmittance term.
class MicrofacetAlbedoTable {
 public:
  MicrofacetAlbedoTable() = default;
  /// eta <= 0: Fresnel = 1 (conductor). eta > 0: dielectric reflection Fresnel F(wo.wm, eta).
  MicrofacetAlbedoTable(const TrowbridgeReitz& distribution, float eta);

  /// E for wo with wo.z > 0 (|wo.z| is used), bilinear in (cos theta, phi).
  float albedo(const Vec3f& wo) const;
  float average() const { return average_; }
  bool empty() const { return table_.empty(); }

 private:
  static constexpr int kMu = 48;
  int n_phi_ = 1;
  std::vector<float> table_;  // [phi][mu]
  float average_ = 1;
};

}  // namespace helix::render
