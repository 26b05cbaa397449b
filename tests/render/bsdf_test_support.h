#pragma once
// Shared by the BSDF tests (bsdf_test.cpp and one file per model): directions, the test
// materials, quadrature, the chi-square goodness-of-fit test of sample() against pdf()
// and a Monte Carlo albedo estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "helix/core/rng.h"
#include "helix/render/bsdf.h"
#include "helix/render/material.h"

namespace helix::render::test {

inline constexpr double kPi = std::numbers::pi;

/// Unit direction at polar angle theta and azimuth phi (degrees), local frame.
Vec3f direction(float theta_deg, float phi_deg);

// ---------------------------------------------------------------- materials for tests

// Copper and brass n, k fallbacks (when materials/<name>.toml is missing).
extern const SpectralTable kCopperN, kCopperK, kBrassN, kBrassK;
/// n, k of a metal from the project's materials library, or the fallback tables.
std::pair<SpectralTable, SpectralTable> metal_optics(const std::string& name, const SpectralTable& n,
                                                     const SpectralTable& k);

MaterialDesc conductor(float ax, float ay, bool perfect = false);  // copper
MaterialDesc dielectric(float ax, float ay, float ior = 1.5f);
MaterialDesc plastic(float ax, float ay, Rgb base, float clearcoat = 0, float clearcoat_alpha = 0.02f);
MaterialDesc diffuse(Rgb base);

// ---------------------------------------------------------------- quadrature

/// Adaptive Simpson quadrature of f over [a, b], first split into `splits` intervals so
/// that narrow lobes are not stepped over.
double integrate(const std::function<double(double)>& f, double a, double b, double eps, int splits = 4);

// ---------------------------------------------------------------- chi-square

struct Chi2Result {
  double p_value = 0, chi2 = 0;
  int dof = 0;
  double pdf_integral = 0;
  std::string message;
};

/// The (cos theta, phi) grid of the chi-square test: solid angle = d(cos theta) d(phi);
/// `sphere` bins the whole sphere (transmission), otherwise the upper hemisphere.
struct Chi2Grid {
  explicit Chi2Grid(bool sphere)
      : n_cos(sphere ? 32 : 16), cos_lo(sphere ? -1.0 : 0.0), dcos((1 - cos_lo) / n_cos), dphi(2 * kPi / n_phi) {}
  std::size_t cell(const Vec3f& w) const;
  std::size_t cells() const { return static_cast<std::size_t>(n_cos * n_phi); }
  int n_cos, n_phi = 32;
  double cos_lo, dcos, dphi;
};

/// Pearson's statistic of observed against expected counts, cells with expected count < 5
/// pooled (in order of expectation); p-value from the chi-square distribution.
Chi2Result pearson_chi2(const std::vector<double>& observed, const std::vector<double>& expected);

/// Pearson chi-square test of sample() against pdf() on a Chi2Grid. Specular samples are
/// left out (pdf() covers the non-delta part only). B: anything with sample() and pdf().
template <class B>
Chi2Result chi2_test(const B& bsdf, const Vec3f& wo, bool sphere, int samples, std::uint64_t seed) {
  const Chi2Grid grid(sphere);
  std::vector<double> observed(grid.cells(), 0), expected(grid.cells(), 0);
  Pcg32 rng(seed, 0x51);
  for (int i = 0; i < samples; ++i) {
    const float uc = rng.next_float(), u0 = rng.next_float(), u1 = rng.next_float();
    const auto s = bsdf.sample(wo, uc, u0, u1);
    if (!s || s->is_specular()) continue;
    if (!(s->pdf > 0) || !std::isfinite(s->pdf)) {
      Chi2Result invalid;
      invalid.message = "sample with invalid pdf";
      return invalid;
    }
    observed[grid.cell(s->wi)] += 1;
  }
  auto pdf_at = [&](double c, double phi) {
    const double s = std::sqrt(std::max(0.0, 1 - c * c));
    const Vec3f wi(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)), static_cast<float>(c));
    return static_cast<double>(bsdf.pdf(wo, wi));
  };
  double pdf_integral = 0;
  for (int ic = 0; ic < grid.n_cos; ++ic)
    for (int ip = 0; ip < grid.n_phi; ++ip) {
      const double c0 = grid.cos_lo + ic * grid.dcos, p0 = ip * grid.dphi;
      const double v = integrate(
          [&](double phi) { return integrate([&](double c) { return pdf_at(c, phi); }, c0, c0 + grid.dcos, 1e-7, 2); },
          p0, p0 + grid.dphi, 1e-7, 2);
      expected[static_cast<std::size_t>(ic * grid.n_phi + ip)] = v * samples;
      pdf_integral += v;
    }
  Chi2Result res = pearson_chi2(observed, expected);
  res.pdf_integral = pdf_integral;
  return res;
}

/// One chi-square case: a material seen from (theta, phi).
struct Chi2Case {
  std::string name;
  MaterialDesc desc;
  float theta_deg, phi_deg;
  bool sphere = false;  // transmission: bin the whole sphere
};
inline void PrintTo(const Chi2Case& c, std::ostream* os) { *os << c.name; }
inline std::string chi2_case_name(const ::testing::TestParamInfo<Chi2Case>& info) { return info.param.name; }

/// All chi-square cases, every model (the Sidak correction counts them all).
std::vector<Chi2Case> chi2_cases();
/// The cases of one model.
std::vector<Chi2Case> chi2_cases(MaterialModel model);
/// Runs a case: 200000 samples at fixed wavelengths, p-value above the Sidak-corrected
/// threshold for significance 0.01 over all cases, pdf integral at most 1.
void expect_chi2_passes(const Chi2Case& c);

// ---------------------------------------------------------------- albedo

struct Albedo {
  double mean = 0, stderr_ = 0;
};
/// Directional albedo estimate: mean of f |cos| / pdf (all wavelengths averaged).
Albedo albedo(const Bsdf& bsdf, const Vec3f& wo, int n, std::uint64_t seed);

}  // namespace helix::render::test
