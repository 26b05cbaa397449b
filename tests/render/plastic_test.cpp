// PlasticBsdf (bsdfs/plastic.cpp): chi-square of sample() against pdf() (rough, smooth
// coat, clearcoat), energy: a white base is exactly one, a coloured one below.
#include <gtest/gtest.h>


#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

class PlasticChi2 : public ::testing::TestWithParam<Chi2Case> {};
TEST_P(PlasticChi2, SampleMatchesPdf) { expect_chi2_passes(GetParam()); }
INSTANTIATE_TEST_SUITE_P(All, PlasticChi2, ::testing::ValuesIn(chi2_cases(MaterialModel::Plastic)),
                         chi2_case_name);

TEST(PlasticEnergy, WhiteBaseIsOneAndColouredBelowOne) {
  for (const MaterialDesc& base : {plastic(0, 0, {1, 1, 1}), plastic(0.05f, 0.05f, {1, 1, 1}),
                                   plastic(0.2f, 0.2f, {1, 1, 1}), plastic(0.5f, 0.5f, {1, 1, 1}),
                                   plastic(0.1f, 0.4f, {1, 1, 1}), plastic(0.2f, 0.2f, {1, 1, 1}, 0.6f, 0.05f),
                                   plastic(0.3f, 0.3f, {1, 1, 1}, 1.0f, 0.0f)}) {
    const Material m(base);
    SampledWavelengths lambda = SampledWavelengths::sample_visible(0.8f);
    for (float t : {0.0f, 30.0f, 60.0f, 80.0f}) {
      const Albedo a = albedo(m.bsdf(lambda), direction(t, 30), 40000, 9);
      if (base.clearcoat == 0) {
        // Coat + base: exactly energy preserving for a white base.
        EXPECT_NEAR(a.mean, 1.0, 0.01) << "alpha " << base.alpha_along << " theta " << t;
      } else {
        // The clearcoat ignores light bouncing between it and the layer below: <= 1, a
        // few percent lost.
        EXPECT_LE(a.mean, 1.0 + 4 * a.stderr_) << "alpha " << base.alpha_along << " theta " << t;
        EXPECT_GT(a.mean, 0.88) << "alpha " << base.alpha_along << " theta " << t;
      }
    }
    MaterialDesc coloured = base;
    coloured.base_color = {0.8f, 0.3f, 0.05f};
    const Material mc(coloured);
    for (float t : {0.0f, 45.0f, 85.0f}) {
      const Albedo a = albedo(mc.bsdf(lambda), direction(t, 30), 40000, 9);
      EXPECT_LE(a.mean, 1.0 + 4 * a.stderr_);
      EXPECT_GT(a.mean, 0.02);
    }
  }
}

}  // namespace
}  // namespace helix::render
