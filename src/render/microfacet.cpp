#include "helix/render/microfacet.h"

#include <algorithm>
#include <cmath>

#include "sampling.h"

namespace helix::render {

bool refract(const Vec3f& wi, Vec3f n, float eta, Vec3f* wt, float* eta_relative) {
  float cos_i = dot(n, wi);
  if (cos_i < 0) {  // arriving from the other side: swap the media
    eta = 1 / eta;
    cos_i = -cos_i;
    n = -n;
  }
  const float sin2_i = std::max(0.0f, 1 - cos_i * cos_i);
  const float sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1) return false;  // total internal reflection
  const float cos_t = std::sqrt(1 - sin2_t);
  *wt = -wi / eta + n * (cos_i / eta - cos_t);
  if (eta_relative) *eta_relative = eta;
  return true;
}

float fresnel_dielectric(float cos_i, float eta) {
  cos_i = std::clamp(cos_i, -1.0f, 1.0f);
  if (cos_i < 0) {
    eta = 1 / eta;
    cos_i = -cos_i;
  }
  const float sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  const float cos_t = std::sqrt(std::max(0.0f, 1 - sin2_t));
  const float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const float f = (r_parallel * r_parallel + r_perpendicular * r_perpendicular) / 2;
  return std::isfinite(f) ? std::clamp(f, 0.0f, 1.0f) : 1.0f;
}

float fresnel_conductor(float cos_i_f, float eta_f, float k_f) {
  // The exact Fresnel equations for a complex IOR eta + ik (incident medium of IOR 1)
  // in real arithmetic: with a^2 + b^2 = sqrt((eta^2 - k^2 - sin^2)^2 + 4 eta^2 k^2) and
  // a^2 = (a^2 + b^2 + eta^2 - k^2 - sin^2) / 2 (Born & Wolf, Principles of Optics,
  // section 14.2), R_s and R_p follow in closed form. Double precision: |eta + ik|^2
  // overflows float for the huge k of an ideal mirror.
  const double c = std::clamp(static_cast<double>(cos_i_f), 0.0, 1.0);
  const double n = eta_f, k = k_f;
  const double c2 = c * c, s2 = 1 - c2;
  const double t0 = n * n - k * k - s2;
  const double a2b2 = std::sqrt(t0 * t0 + 4 * n * n * k * k);
  const double a = std::sqrt(std::max(0.0, 0.5 * (a2b2 + t0)));
  const double rs = (a2b2 + c2 - 2 * a * c) / (a2b2 + c2 + 2 * a * c);
  const double t1 = c2 * a2b2 + s2 * s2, t2 = 2 * a * c * s2;
  const double rp = rs * (t1 - t2) / (t1 + t2);
  const double f = (rs + rp) / 2;
  return std::isfinite(f) ? static_cast<float>(std::clamp(f, 0.0, 1.0)) : 1.0f;
}

SampledSpectrum fresnel_conductor(float cos_i, const SampledSpectrum& eta, const SampledSpectrum& k) {
  // Same closed form as above in float, one lane per wavelength (vectorises). n and k
  // are clamped to [0, 1e4] so that no square overflows; beyond, F differs from 1 by
  // less than 1e-7 anyway.
  const float c = std::clamp(cos_i, 0.0f, 1.0f);
  const float c2 = c * c, s2 = 1 - c2;
  SampledSpectrum f;
  for (int i = 0; i < kSpectrumSamples; ++i) {
    const float n = std::clamp(eta[i], 0.0f, 1e4f), kk = std::clamp(k[i], 0.0f, 1e4f);
    const float t0 = n * n - kk * kk - s2;
    const float a2b2 = std::sqrt(t0 * t0 + 4 * n * n * kk * kk);
    const float a = std::sqrt(std::max(0.0f, 0.5f * (a2b2 + t0)));
    const float rs = (a2b2 + c2 - 2 * a * c) / (a2b2 + c2 + 2 * a * c);
    const float t1 = c2 * a2b2 + s2 * s2, t2 = 2 * a * c * s2;
    const float rp = rs * (t1 - t2) / (t1 + t2);
    const float r = (rs + rp) / 2;
    f[i] = r >= 0 && r <= 1 ? r : 1.0f;  // NaN (0/0 at grazing incidence on eta = 1, k = 0): 1
  }
  return f;
}

// ---------------------------------------------------------------- GGX

TrowbridgeReitz::TrowbridgeReitz(float alpha_x, float alpha_y)
    : ax_(std::max(alpha_x, 1e-4f)), ay_(std::max(alpha_y, 1e-4f)) {
  if (!std::isfinite(ax_)) ax_ = 1;
  if (!std::isfinite(ay_)) ay_ = 1;
}

float TrowbridgeReitz::D(const Vec3f& wm) const {
  if (wm.z <= 0) return 0;
  // 1 / (pi ax ay (x^2/ax^2 + y^2/ay^2 + z^2)^2) for unit wm: the ellipsoid form.
  const float e = sqr(wm.x / ax_) + sqr(wm.y / ay_) + wm.z * wm.z;
  const float d = 1 / (kPiF * ax_ * ay_ * e * e);
  return std::isfinite(d) ? d : 0.0f;
}

float TrowbridgeReitz::lambda(const Vec3f& w) const {
  if (w.z == 0) return INFINITY;
  const float alpha2_tan2 = (sqr(w.x * ax_) + sqr(w.y * ay_)) / (w.z * w.z);
  return (std::sqrt(1 + alpha2_tan2) - 1) / 2;
}

float TrowbridgeReitz::D_visible(const Vec3f& w, const Vec3f& wm) const {
  // As the sampler, treat a w below the surface as its mirror -w; microfacets facing
  // away from w are invisible.
  const float c = std::abs(w.z);
  if (c == 0) return 0;
  const float cos_wm = w.z > 0 ? dot(w, wm) : -dot(w, wm);
  return cos_wm > 0 ? G1(w) / c * D(wm) * cos_wm : 0.0f;
}

Vec3f TrowbridgeReitz::sample_visible_normal(const Vec3f& w, float u1, float u2) const {
  // Stretch the view direction to the hemisphere configuration (alpha = 1).
  Vec3f wh = normalize(Vec3f(ax_ * w.x, ay_ * w.y, w.z));
  if (wh.z < 0) wh = -wh;
  // Orthonormal basis around wh.
  const Vec3f t1 = wh.z < 0.99999f ? normalize(cross(Vec3f(0, 0, 1), wh)) : Vec3f(1, 0, 0);
  const Vec3f t2 = cross(wh, t1);
  // Uniform point on the unit disk, then warp to the visible projected half-disk.
  const float r = std::sqrt(u1), phi = 2 * kPiF * u2;
  float px = r * std::cos(phi), py = r * std::sin(phi);
  const float h = std::sqrt(std::max(0.0f, 1 - px * px));
  const float s = (1 + wh.z) / 2;
  py = (1 - s) * h + s * py;
  const float pz = std::sqrt(std::max(0.0f, 1 - px * px - py * py));
  const Vec3f nh = t1 * px + t2 * py + wh * pz;
  // Unstretch.
  return normalize(Vec3f(ax_ * nh.x, ay_ * nh.y, std::max(1e-6f, nh.z)));
}

// ---------------------------------------------------------------- albedo tables

MicrofacetAlbedoTable::MicrofacetAlbedoTable(const TrowbridgeReitz& distrib, float eta) {
  n_phi_ = distrib.isotropic() ? 1 : 7;
  table_.assign(static_cast<std::size_t>(kMu * n_phi_), 0.0f);
  // Deterministic quadrature over the VNDF sampler's unit square: stratum midpoints,
  // with u1 (the radial coordinate, whose end u1 -> 1 holds GGX's long tail of steep
  // microfacets) warped by u1 = 1 - (1 - v)^3 to put more nodes in the tail.
  constexpr int kRadial = 48, kAngular = 24;
  for (int p = 0; p < n_phi_; ++p) {
    const float phi = n_phi_ == 1 ? 0.0f : (kPiF / 2) * static_cast<float>(p) / static_cast<float>(n_phi_ - 1);
    for (int m = 0; m < kMu; ++m) {
      const float mu = std::max(1e-3f, static_cast<float>(m) / (kMu - 1));
      const float sin_o = std::sqrt(std::max(0.0f, 1 - mu * mu));
      const Vec3f wo(sin_o * std::cos(phi), sin_o * std::sin(phi), mu);
      const float g1 = distrib.G1(wo);
      double sum = 0;
      for (int i = 0; i < kRadial; ++i) {
        const double v = (i + 0.5) / kRadial;
        const double u1 = 1 - (1 - v) * (1 - v) * (1 - v), jacobian = 3 * (1 - v) * (1 - v);
        for (int j = 0; j < kAngular; ++j) {
          const Vec3f wm = distrib.sample_visible_normal(wo, static_cast<float>(u1), (j + 0.5f) / kAngular);
          const Vec3f wi = reflect(wo, wm);
          if (wi.z <= 0) continue;
          // f cos / pdf for VNDF sampling = F * G2 / G1(wo).
          const float F = eta > 0 ? fresnel_dielectric(dot(wo, wm), eta) : 1.0f;
          sum += jacobian * F * distrib.G(wo, wi) / g1;
        }
      }
      table_[static_cast<std::size_t>(p * kMu + m)] = static_cast<float>(sum / (kRadial * kAngular));
    }
  }
  // E_avg = 2 int_0^1 E(mu) mu dmu, averaged over phi (trapezoid rules).
  double avg = 0;
  for (int p = 0; p < n_phi_; ++p) {
    double a = 0;
    for (int m = 0; m < kMu - 1; ++m) {
      const double mu0 = double(m) / (kMu - 1), mu1 = double(m + 1) / (kMu - 1);
      const double e0 = table_[static_cast<std::size_t>(p * kMu + m)] * mu0;
      const double e1 = table_[static_cast<std::size_t>(p * kMu + m + 1)] * mu1;
      a += (e0 + e1) / 2 * (mu1 - mu0);
    }
    const double w = (n_phi_ == 1) ? 1.0 : ((p == 0 || p == n_phi_ - 1) ? 0.5 : 1.0) / (n_phi_ - 1);
    avg += 2 * a * w;
  }
  average_ = static_cast<float>(avg);
}

float MicrofacetAlbedoTable::albedo(const Vec3f& wo) const {
  if (table_.empty()) return 1;
  const float mu = std::clamp(std::abs(wo.z), 0.0f, 1.0f);
  const float x = mu * (kMu - 1);
  const int m = std::min(static_cast<int>(x), kMu - 2);
  const float tm = x - static_cast<float>(m);
  auto row = [&](int p) {
    const float* r = &table_[static_cast<std::size_t>(p * kMu)];
    return (1 - tm) * r[m] + tm * r[m + 1];
  };
  if (n_phi_ == 1) return row(0);
  const float phi = std::atan2(std::abs(wo.y), std::abs(wo.x));  // symmetry: [0, pi/2]
  const float y = std::clamp(phi / (kPiF / 2), 0.0f, 1.0f) * static_cast<float>(n_phi_ - 1);
  const int p = std::min(static_cast<int>(y), n_phi_ - 2);
  const float tp = y - static_cast<float>(p);
  return (1 - tp) * row(p) + tp * row(p + 1);
}

}  // namespace helix::render
