// ConductorBsdf (bsdfs/conductor.cpp): chi-square of sample() against pdf() with its
// negative control, white furnace with and without Kulla-Conty compensation, copper and
// brass colour against a CIE reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "helix/render/color.h"

#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

class ConductorChi2 : public ::testing::TestWithParam<Chi2Case> {};
TEST_P(ConductorChi2, SampleMatchesPdf) { expect_chi2_passes(GetParam()); }
INSTANTIATE_TEST_SUITE_P(All, ConductorChi2, ::testing::ValuesIn(chi2_cases(MaterialModel::Conductor)),
                         chi2_case_name);

// The test itself must be able to fail: a pdf that disagrees with the sampler
// (conductor pdf of one roughness, sampler of another) is rejected.
TEST(ConductorChi2Power, RejectsAMismatchedPdf) {
  // Sampler of one roughness, pdf of another (0.2 vs 0.23): the test must fail.
  class Shim {
   public:
    Shim(const Bsdf& s, const Bsdf& p) : s_(s), p_(p) {}
    std::optional<BsdfSample> sample(const Vec3f& wo, float uc, float u0, float u1) const { return s_.sample(wo, uc, u0, u1); }
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return p_.pdf(wo, wi); }

   private:
    const Bsdf& s_;
    const Bsdf& p_;
  };
  const Material a(conductor(0.2f, 0.2f)), b(conductor(0.23f, 0.23f));
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.37f);
  const Bsdf sampler = a.bsdf(lambda), density = b.bsdf(lambda);
  const Chi2Result r = chi2_test(Shim(sampler, density), direction(40, 0), false, 200000, 5);
  EXPECT_LT(r.p_value, 1e-6) << "chi2 = " << r.chi2 << ", dof = " << r.dof;
  // And the matched pair passes.
  const Chi2Result ok = chi2_test(Shim(sampler, sampler), direction(40, 0), false, 200000, 5);
  EXPECT_GT(ok.p_value, 1e-3);
}

// ---------------------------------------------------------------- furnace

TEST(ConductorFurnace, RoughMirrorConservesEnergyWithCompensationOnly) {
  struct R {
    float ax, ay;
  };
  const R roughs[] = {{0.05f, 0.05f}, {0.2f, 0.2f}, {0.5f, 0.5f}, {1.0f, 1.0f}, {0.1f, 0.5f}, {0.6f, 0.15f}};
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.6f);
  for (const R& r : roughs) {
    const Material with(conductor(r.ax, r.ay, true));
    const Material without(conductor(r.ax, r.ay, true), Material::Options{false});
    for (float t : {0.0f, 30.0f, 60.0f, 80.0f}) {
      const Vec3f wo = direction(t, 25);
      const Albedo a = albedo(with.bsdf(lambda), wo, 40000, 7);
      EXPECT_NEAR(a.mean, 1.0, 0.01) << "alpha " << r.ax << "," << r.ay << " theta " << t;
      const Albedo b = albedo(without.bsdf(lambda), wo, 40000, 7);
      EXPECT_LE(b.mean, 1.0 + 3 * b.stderr_);
      std::printf("furnace alpha (%.2f, %.2f) theta %2.0f: compensated %.4f, single scattering %.4f\n", r.ax, r.ay,
                  t, a.mean, b.mean);
      // Without compensation rough metal visibly loses energy.
      if (r.ax >= 0.5f && r.ay >= 0.5f && t >= 60) {
        EXPECT_LT(b.mean, 0.95);
      }
    }
  }
}

// ---------------------------------------------------------------- metal colour

TEST(ConductorColour, SpectralPipelineMatchesCieReferenceForCopperAndBrass) {
  struct Metal {
    const char* name;
    SpectralTable n, k;
  };
  const auto [cu_n, cu_k] = metal_optics("copper", kCopperN, kCopperK);
  const auto [br_n, br_k] = metal_optics("brass", kBrassN, kBrassK);
  for (const Metal& metal : {Metal{"copper", cu_n, cu_k}, Metal{"brass", br_n, br_k}}) {
    // Reference: normal-incidence reflectance under D65 (unit luminance) integrated at
    // 1 nm against the CIE 1931 observer.
    auto reflectance = [&](float l) { return fresnel_conductor(1, interpolate(metal.n, l), interpolate(metal.k, l)); };
    const Xyz ref = integrate_xyz([&](float l) { return reflectance(l) * d65_unit_luminance(l); });
    const Rgb ref_rgb = xyz_to_linear_rec709(ref);
    EXPECT_GT(ref_rgb.r, ref_rgb.g) << metal.name;  // a warm metal
    EXPECT_GT(ref_rgb.g, ref_rgb.b) << metal.name;
    // Spectral pipeline: a smooth conductor seen head-on, lit by RGB (1,1,1) (= D65),
    // hero wavelengths through to_rgb.
    MaterialDesc d = conductor(0, 0);
    d.name = metal.name;
    d.eta = metal.n;
    d.k = metal.k;
    const Material m(d);
    const RgbIlluminantSpectrum light(Rgb{1, 1, 1});
    double r = 0, g = 0, b = 0;
    const int n = 20000;
    Pcg32 rng(31);
    for (int i = 0; i < n; ++i) {
      SampledWavelengths lambda = SampledWavelengths::sample_visible(rng.next_float());
      const Bsdf bsdf = m.bsdf(lambda);
      const auto s = bsdf.sample(Vec3f(0, 0, 1), 0.5f, 0.5f, 0.5f);
      ASSERT_TRUE(s && s->is_specular());
      const Rgb c = to_rgb(s->f * (std::abs(s->wi.z) / s->pdf) * light.sample(lambda), lambda);
      r += c.r, g += c.g, b += c.b;
    }
    const Rgb est{static_cast<float>(r / n), static_cast<float>(g / n), static_cast<float>(b / n)};
    const double de = delta_e_2000(xyz_to_lab(linear_rec709_to_xyz(est)), xyz_to_lab(ref));
    std::printf("%s: reference linear sRGB (%.4f %.4f %.4f), spectral estimate (%.4f %.4f %.4f), dE2000 %.3f\n",
                metal.name, ref_rgb.r, ref_rgb.g, ref_rgb.b, est.r, est.g, est.b, de);
    EXPECT_LT(de, 2.0) << metal.name;
  }
}

}  // namespace
}  // namespace helix::render

namespace helix::render {
namespace {

// Path regularization (render.filter_glossy): a roughness floor below the material's
// alpha changes nothing; above it, the metal is exactly the rougher metal without
// energy compensation, and sampling stays consistent with its pdf.
TEST(ConductorRoughnessFloor, BlursOnlyWhenRougherThanTheMaterial) {
  const Material polished(test::conductor(0.05f, 0.05f));
  const Material rough(test::conductor(0.4f, 0.4f), Material::Options{false});
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.61f);
  const Vec3f wo = normalize(Vec3f(0.3f, 0.1f, 0.9f)), off_peak = normalize(Vec3f(0.2f, -0.5f, 0.8f));
  const Bsdf nominal = polished.bsdf(lambda), floor_below = polished.bsdf(lambda, TransportMode::Radiance, 0.01f);
  EXPECT_EQ(nominal.eval(wo, off_peak), floor_below.eval(wo, off_peak));
  const Bsdf blurred = polished.bsdf(lambda, TransportMode::Radiance, 0.4f), reference = rough.bsdf(lambda);
  const SampledSpectrum a = blurred.eval(wo, off_peak), b = reference.eval(wo, off_peak);
  for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_NEAR(a[i], b[i], 1e-5f * b[i]);
  EXPECT_GT(a[0], 10 * nominal.eval(wo, off_peak)[0]);
  const auto s = blurred.sample(wo, 0.5f, 0.3f, 0.7f);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->pdf, blurred.pdf(wo, s->wi), 1e-4f * s->pdf);
}

}  // namespace
}  // namespace helix::render
