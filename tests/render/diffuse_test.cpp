// DiffuseBsdf (bsdfs/diffuse.cpp): chi-square of sample() against pdf(), white furnace.
#include <gtest/gtest.h>


#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

class DiffuseChi2 : public ::testing::TestWithParam<Chi2Case> {};
TEST_P(DiffuseChi2, SampleMatchesPdf) { expect_chi2_passes(GetParam()); }
INSTANTIATE_TEST_SUITE_P(All, DiffuseChi2, ::testing::ValuesIn(chi2_cases(MaterialModel::Diffuse)),
                         chi2_case_name);

TEST(DiffuseFurnace, WhiteDiffuseIsOne) {
  const Material m(diffuse({1, 1, 1}));
  SampledWavelengths lambda = SampledWavelengths::sample_visible(0.2f);
  for (float t : {0.0f, 45.0f, 85.0f}) EXPECT_NEAR(albedo(m.bsdf(lambda), direction(t, 0), 20000, 1).mean, 1.0, 1e-5);
}

}  // namespace
}  // namespace helix::render
