// microfacet.h: Fresnel equations, the GGX distribution and its visible normals, the
// albedo tables of the energy compensation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>

#include "helix/render/microfacet.h"

#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

TEST(Fresnel, KnownValues) {
  EXPECT_NEAR(fresnel_dielectric(1, 1.5f), 0.04f, 1e-6f);
  EXPECT_NEAR(fresnel_dielectric(-1, 1.5f), 0.04f, 1e-6f);
  EXPECT_EQ(fresnel_dielectric(-0.3f, 1.5f), 1.0f);  // total internal reflection
  EXPECT_NEAR(fresnel_dielectric(0, 1.5f), 1.0f, 1e-6f);
  // Normal incidence on a conductor: ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
  for (auto [n, k] : {std::pair{0.27f, 3.4f}, std::pair{1.5f, 0.0f}, std::pair{2.9f, 3.1f}})
    EXPECT_NEAR(fresnel_conductor(1, n, k), (sqr(n - 1) + k * k) / (sqr(n + 1) + k * k), 1e-6f);
  // k = 0 reduces to the dielectric formula.
  for (float c : {0.1f, 0.5f, 0.9f}) EXPECT_NEAR(fresnel_conductor(c, 1.5f, 0), fresnel_dielectric(c, 1.5f), 1e-6f);
  EXPECT_NEAR(fresnel_conductor(0, 0.3f, 3.0f), 1.0f, 1e-6f);
  // The float spectral version agrees with the double scalar one.
  const SampledSpectrum n(0.2f, 1.2f, 1.5f, 0.05f), k(3.5f, 2.4f, 0.0f, 1e5f);
  for (float c : {0.0f, 0.01f, 0.3f, 0.7f, 1.0f}) {
    const SampledSpectrum f = fresnel_conductor(c, n, k);
    for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_NEAR(f[i], fresnel_conductor(c, n[i], k[i]), 2e-5f) << c << " " << i;
  }
  EXPECT_EQ(fresnel_conductor(0, SampledSpectrum(1.0f), SampledSpectrum(0.0f)), SampledSpectrum(1.0f));
  EXPECT_NEAR(fresnel_conductor(0.5f, 1, 1e8f), 1.0f, 1e-6f);
}

TEST(Microfacet, DistributionAndVisibleNormalsAreNormalised) {
  for (auto [ax, ay] : {std::pair{0.05f, 0.05f}, std::pair{0.3f, 0.3f}, std::pair{0.1f, 0.6f}, std::pair{1.0f, 1.0f}}) {
    const TrowbridgeReitz d(ax, ay);
    auto integrate_sphere = [&](const std::function<double(const Vec3f&)>& f) {
      return integrate([&](double phi) {
        return integrate([&](double c) {
          const double s = std::sqrt(std::max(0.0, 1 - c * c));
          return f(Vec3f(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)), static_cast<float>(c)));
        }, 0, 1, 1e-7, 8);
      }, 0, 2 * kPi, 1e-7, 8);
    };
    EXPECT_NEAR(integrate_sphere([&](const Vec3f& m) { return d.D(m) * m.z; }), 1.0, 2e-3) << ax << "," << ay;
    for (float t : {0.0f, 45.0f, 80.0f}) {
      const Vec3f w = direction(t, 20);
      EXPECT_NEAR(integrate_sphere([&](const Vec3f& m) { return d.D_visible(w, m); }), 1.0, 3e-3) << ax << " " << t;
    }
  }
}

TEST(Microfacet, AlbedoTableMatchesMonteCarlo) {
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
  for (auto [ax, ay] : {std::pair{0.05f, 0.05f}, std::pair{0.4f, 0.4f}, std::pair{0.1f, 0.6f}}) {
    const TrowbridgeReitz d(ax, ay);
    const MicrofacetAlbedoTable table(d, 0.0f);
    const Material single(conductor(ax, ay, true), Material::Options{false});
    for (float t : {0.0f, 40.0f, 70.0f, 85.0f})
      for (float phi : {0.0f, 30.0f, 90.0f}) {
        const Vec3f wo = direction(t, phi);
        const Albedo a = albedo(single.bsdf(lambda), wo, 40000, 4);
        EXPECT_NEAR(table.albedo(wo), a.mean, 4 * a.stderr_ + 1.5e-3) << ax << "," << ay << " theta " << t << " phi " << phi;
      }
    EXPECT_GT(table.average(), 0.6f);
    EXPECT_LT(table.average(), 1.0f);
  }
  // Dielectric coat table: at normal incidence a smooth-ish coat reflects ~F(0) = 4 %.
  const MicrofacetAlbedoTable coat(TrowbridgeReitz(0.02f, 0.02f), 1.5f);
  EXPECT_NEAR(coat.albedo(Vec3f(0, 0, 1)), 0.04f, 1e-3f);
}

}  // namespace
}  // namespace helix::render
