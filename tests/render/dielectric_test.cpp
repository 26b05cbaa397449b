// DielectricBsdf (bsdfs/dielectric.cpp): chi-square of sample() against pdf() from
// outside and inside, generalised reciprocity of transmission, albedo at most one.
#include <gtest/gtest.h>

#include <algorithm>

#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

class DielectricChi2 : public ::testing::TestWithParam<Chi2Case> {};
TEST_P(DielectricChi2, SampleMatchesPdf) { expect_chi2_passes(GetParam()); }
INSTANTIATE_TEST_SUITE_P(All, DielectricChi2, ::testing::ValuesIn(chi2_cases(MaterialModel::Dielectric)),
                         chi2_case_name);

TEST(DielectricReciprocity, TransmissionObeysGeneralisedReciprocity) {
  // Veach 1997, eq. 5.14: the radiance BTDF obeys f(wo, wi) / eta_o^2 = f(wi, wo) / eta_i^2
  // (eta_x: IOR on the side of direction x); the importance (adjoint) BTDF has the
  // inverse relation, and the two differ by 1/etap^2.
  Pcg32 rng(29);
  for (const MaterialDesc& d : {dielectric(0.1f, 0.1f), dielectric(0.4f, 0.15f), dielectric(0.3f, 0.3f, 1.33f)}) {
    const Material m(d);
    SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
    const Bsdf radiance = m.bsdf(lambda, TransportMode::Radiance), importance = m.bsdf(lambda, TransportMode::Importance);
    int nonzero = 0;
    for (int trial = 0; trial < 500; ++trial) {
      const Vec3f a = direction(89 * rng.next_float(), 360 * rng.next_float());
      const Vec3f b = direction(91 + 89 * rng.next_float(), 360 * rng.next_float());  // inside
      const float rab = radiance.eval(a, b)[0], rba = radiance.eval(b, a)[0];
      EXPECT_NEAR(rab, rba / (d.ior * d.ior), 1e-4f * std::max(1.0f, rab)) << d.name;
      const float iab = importance.eval(a, b)[0], iba = importance.eval(b, a)[0];
      EXPECT_NEAR(iba, iab / (d.ior * d.ior), 1e-4f * std::max(1.0f, iab)) << d.name;
      EXPECT_NEAR(rab, iab / (d.ior * d.ior), 1e-4f * std::max(1.0f, iab)) << d.name;
      nonzero += rab > 0;
    }
    EXPECT_GT(nonzero, 100) << d.name;
  }
}

TEST(DielectricEnergy, AlbedoAtMostOne) {
  for (const MaterialDesc& d : {dielectric(0, 0), dielectric(0.05f, 0.05f), dielectric(0.2f, 0.2f),
                                dielectric(0.5f, 0.5f), dielectric(0.1f, 0.5f), dielectric(0.3f, 0.3f, 1.33f)}) {
    const Material m(d);
    SampledWavelengths lambda = SampledWavelengths::sample_visible(0.1f);
    const Bsdf bsdf = m.bsdf(lambda, TransportMode::Importance);  // energy, not radiance
    for (float t : {0.0f, 30.0f, 60.0f, 85.0f, 100.0f, 140.0f, 180.0f}) {
      const Albedo a = albedo(bsdf, direction(t, 10), 40000, 3);
      EXPECT_LE(a.mean, 1.0 + 4 * a.stderr_ + 1e-6) << "alpha " << d.alpha_along << " theta " << t;
      if (d.alpha_along == 0) {
        EXPECT_NEAR(a.mean, 1.0, 1e-5) << "smooth: R + T = 1";
      }
      if (d.alpha_along <= 0.2f && t < 80) {
        EXPECT_GT(a.mean, 0.9) << "single scattering loss too large";
      }
    }
  }
}

}  // namespace
}  // namespace helix::render
