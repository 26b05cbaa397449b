// What every BSDF model must satisfy (bsdf.h): sample() agrees with eval() and pdf(),
// reflection is reciprocal, extreme inputs give no NaN or Inf. Each model's own tests
// (chi-square, furnace, energy, colour) are in <model>_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bsdf_test_support.h"

namespace helix::render {
namespace {

using namespace test;

std::vector<MaterialDesc> consistency_materials() {
  return {diffuse({0.5f, 0.5f, 0.5f}),
          conductor(0.05f, 0.05f),
          conductor(0.3f, 0.3f),
          conductor(0.05f, 0.5f),
          conductor(0, 0),
          dielectric(0.1f, 0.1f),
          dielectric(0.4f, 0.15f),
          dielectric(0, 0),
          plastic(0.2f, 0.2f, {0.8f, 0.1f, 0.1f}),
          plastic(0.05f, 0.3f, {0.1f, 0.8f, 0.1f}, 0.5f, 0.03f),
          plastic(0, 0, {0.1f, 0.1f, 0.8f}, 1.0f, 0)};
}

TEST(BsdfConsistency, SampleValuesEqualEvalAndPdf) {
  Pcg32 rng(17);
  for (const MaterialDesc& d : consistency_materials()) {
    const Material m(d);
    for (int trial = 0; trial < 200; ++trial) {
      SampledWavelengths lambda = SampledWavelengths::sample_visible(rng.next_float());
      const Bsdf bsdf = m.bsdf(lambda);
      const float ct = 2 * rng.next_float() - 1;
      const float st = std::sqrt(std::max(0.0f, 1 - ct * ct)), phi = 2 * static_cast<float>(kPi) * rng.next_float();
      const Vec3f wo(st * std::cos(phi), st * std::sin(phi), ct);
      for (int k = 0; k < 20; ++k) {
        const auto s = bsdf.sample(wo, rng.next_float(), rng.next_float(), rng.next_float());
        if (!s) continue;
        ASSERT_TRUE(s->f.is_finite()) << d.name;
        ASSERT_NEAR(length(s->wi), 1.0f, 1e-4f) << d.name;
        if (s->is_specular()) {
          EXPECT_TRUE(bsdf.eval(wo, s->wi).is_black() || has_flag(bsdf.flags(), kBsdfGlossy) ||
                      has_flag(bsdf.flags(), kBsdfDiffuse)) << d.name;
          continue;
        }
        const float p = bsdf.pdf(wo, s->wi);
        EXPECT_NEAR(s->pdf, p, 2e-3f * std::max(p, 1.0f)) << d.name << " wo.z=" << wo.z;
        const SampledSpectrum f = bsdf.eval(wo, s->wi);
        for (int i = 0; i < kSpectrumSamples; ++i)
          EXPECT_NEAR(s->f[i], f[i], 2e-3f * std::max(f[i], 1.0f)) << d.name;
        EXPECT_EQ(s->is_transmission(), !same_hemisphere(wo, s->wi)) << d.name;
      }
    }
  }
}

TEST(BsdfConsistency, ReflectionIsReciprocal) {
  Pcg32 rng(23);
  for (const MaterialDesc& d : consistency_materials()) {
    const Material m(d);
    SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
    const Bsdf bsdf = m.bsdf(lambda);
    for (int trial = 0; trial < 500; ++trial) {
      const Vec3f a = direction(89 * rng.next_float(), 360 * rng.next_float());
      const Vec3f b = direction(89 * rng.next_float(), 360 * rng.next_float());
      const SampledSpectrum fab = bsdf.eval(a, b), fba = bsdf.eval(b, a);
      for (int i = 0; i < kSpectrumSamples; ++i)
        EXPECT_NEAR(fab[i], fba[i], 1e-4f * std::max(1.0f, fab[i])) << d.name;
    }
  }
}

// ---------------------------------------------------------------- robustness

TEST(BsdfRobustness, ExtremeInputsGiveNoNanOrInf) {
  std::vector<MaterialDesc> descs = consistency_materials();
  descs.push_back(conductor(1e-4f, 1e-4f));
  descs.push_back(conductor(1.1e-3f, 1.1e-3f));
  descs.push_back(conductor(1.0f, 1.0f));
  descs.push_back(dielectric(1e-4f, 1e-4f));
  descs.push_back(dielectric(1.1e-3f, 2e-3f));
  descs.push_back(dielectric(1.0f, 1.0f, 2.4f));
  descs.push_back(plastic(1e-4f, 1e-4f, {1, 0, 0}, 1, 1e-4f));
  descs.push_back(plastic(1.0f, 1.0f, {0, 0, 0}));
  MaterialDesc k0 = conductor(0.2f, 0.2f);
  k0.k = SpectralTable{{400, 700}, {0, 0}};
  descs.push_back(k0);
  MaterialDesc huge_k = conductor(0.2f, 0.2f);
  huge_k.k = SpectralTable{{400, 700}, {1e6f, 1e7f}};
  descs.push_back(huge_k);
  MaterialDesc tiny_n = conductor(0.02f, 0.02f);
  tiny_n.eta = SpectralTable{{400, 700}, {0.0f, 1e-6f}};
  descs.push_back(tiny_n);
  const Vec3f dirs[] = {{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, normalize(Vec3f(1, 0, 1e-7f)), normalize(Vec3f(1, 1, -1e-7f)),
                        normalize(Vec3f(0.3f, -0.9f, 1e-4f)), normalize(Vec3f(1e-8f, 0, 1)), normalize(Vec3f(-0.6f, 0.8f, 0.001f))};
  Pcg32 rng(99);
  for (const MaterialDesc& d : descs) {
    const Material m(d);
    SampledWavelengths lambda = SampledWavelengths::sample_visible(rng.next_float());
    const Bsdf bsdf = m.bsdf(lambda);
    for (const Vec3f& wo : dirs) {
      for (const Vec3f& wi : dirs) {
        const SampledSpectrum f = bsdf.eval(wo, wi);
        const float p = bsdf.pdf(wo, wi);
        ASSERT_TRUE(f.is_finite()) << d.name;
        ASSERT_GE(f.min_component(), 0.0f) << d.name;
        ASSERT_TRUE(std::isfinite(p) && p >= 0) << d.name;
      }
      for (int i = 0; i < 200; ++i) {
        const float u[3] = {i == 0 ? 0.0f : rng.next_float(), i == 1 ? 0.99999994f : rng.next_float(), rng.next_float()};
        const auto s = bsdf.sample(wo, u[0], u[1], u[2]);
        if (!s) continue;
        ASSERT_TRUE(s->f.is_finite()) << d.name << " wo " << wo.x << " " << wo.y << " " << wo.z;
        ASSERT_GE(s->f.min_component(), 0.0f) << d.name;
        ASSERT_TRUE(std::isfinite(s->pdf) && s->pdf > 0) << d.name;
        ASSERT_TRUE(std::isfinite(s->wi.x) && std::isfinite(s->wi.y) && std::isfinite(s->wi.z)) << d.name;
      }
    }
  }
}

}  // namespace
}  // namespace helix::render
