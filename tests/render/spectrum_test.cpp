// Spectral sampling, CIE colorimetry, RGB uplift and CIEDE2000.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helix/core/rng.h"
#include "helix/render/color.h"
#include "helix/render/spectrum.h"

namespace helix::render {
namespace {

TEST(SpectrumVisibleSampling, DensityIntegratesToOneAndInvertsTheCdf) {
  double integral = 0;
  for (int i = 0; i < 4700; ++i) integral += visible_wavelength_pdf(360.05f + 0.1f * static_cast<float>(i)) * 0.1;
  EXPECT_NEAR(integral, 1.0, 1e-4);
  EXPECT_EQ(visible_wavelength_pdf(359.0f), 0.0f);
  EXPECT_EQ(visible_wavelength_pdf(831.0f), 0.0f);
  // CDF(sample(u)) == u, by numerical integration of the density.
  for (float u : {0.01f, 0.2f, 0.5f, 0.77f, 0.99f}) {
    const float lambda = sample_visible_wavelength(u);
    double cdf = 0;
    const int n = 20000;
    const double h = (lambda - 360.0) / n;
    for (int i = 0; i < n; ++i) cdf += visible_wavelength_pdf(static_cast<float>(360 + (i + 0.5) * h)) * h;
    EXPECT_NEAR(cdf, u, 2e-4) << "u=" << u;
  }
  EXPECT_GE(sample_visible_wavelength(0.0f), kLambdaMin);
  EXPECT_LE(sample_visible_wavelength(0.99999994f), kLambdaMax);
}

TEST(SpectrumRgbSampling, DensityIntegratesToOneAndInvertsTheCdf) {
  double integral = 0;
  for (int i = 0; i < 4700; ++i) integral += rgb_wavelength_pdf(360.05f + 0.1f * static_cast<float>(i)) * 0.1;
  EXPECT_NEAR(integral, 1.0, 1e-4);
  EXPECT_EQ(rgb_wavelength_pdf(359.0f), 0.0f);
  for (float u : {0.01f, 0.2f, 0.5f, 0.77f, 0.99f}) {
    const SampledWavelengths w = sample_rgb_wavelengths(u);
    double cdf = 0;
    for (float l = 360.05f; l < w.lambda[0]; l += 0.1f) cdf += rgb_wavelength_pdf(l) * 0.1;
    EXPECT_NEAR(cdf, u, 2e-3) << "u=" << u;
    EXPECT_FLOAT_EQ(w.pdf[0], rgb_wavelength_pdf(w.lambda[0]));
  }
}

// Mean and per-channel variance of to_rgb over stratified hero wavelengths.
struct RgbEstimate {
  double mean[3] = {0, 0, 0};
  double variance = 0;  // summed over channels, per sample
};
template <class Sample, class Spectrum>
RgbEstimate estimate_rgb(Sample sample, Spectrum radiance, int n) {
  RgbEstimate e;
  double sq[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const SampledWavelengths w = sample((i + 0.5f) / float(n));
    SampledSpectrum L;
    for (int k = 0; k < kSpectrumSamples; ++k) L[k] = radiance(w.lambda[k]);
    const Rgb c = to_rgb(L, w);
    const double v[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k) {
      e.mean[k] += v[k] / n;
      sq[k] += v[k] * v[k] / n;
    }
  }
  for (int k = 0; k < 3; ++k) e.variance += sq[k] - e.mean[k] * e.mean[k];
  return e;
}

TEST(SpectrumRgbSampling, UnbiasedAndLessColourNoiseThanLuminanceSampling) {
  // D65 white, and a copper-like reflectance under D65 (dark blue, bright red).
  const auto white = [](float l) { return d65_unit_luminance(l); };
  const auto copper = [](float l) { return d65_unit_luminance(l) * (0.3f + 0.65f / (1 + std::exp(-(l - 570) / 15))); };
  const auto rgb = [](float u) { return sample_rgb_wavelengths(u); };
  const auto visible = [](float u) { return SampledWavelengths::sample_visible(u); };
  for (int which = 0; which < 2; ++which) {
    const auto f = [&](float l) { return which ? copper(l) : white(l); };
    const RgbEstimate a = estimate_rgb(rgb, f, 200000), b = estimate_rgb(visible, f, 200000);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.mean[k], b.mean[k], 2e-3) << which << " channel " << k;
    if (which == 0) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.mean[k], 1.0, 2e-3);
    }
    std::printf("%s: RGB variance %.5f (RGB-sensitivity mixture) vs %.5f (luminance-shaped)\n",
                which ? "copper" : "white", a.variance, b.variance);
    EXPECT_LT(a.variance, 0.5 * b.variance) << which << ": " << a.variance << " vs " << b.variance;
  }
}

TEST(SpectrumVisibleSampling, HeroRotationsAndTermination) {
  SampledWavelengths w = SampledWavelengths::sample_visible(0.9f);
  for (int i = 0; i < kSpectrumSamples; ++i) {
    const float u = std::fmod(0.9f + 0.25f * static_cast<float>(i), 1.0f);
    EXPECT_NEAR(w.lambda[i], sample_visible_wavelength(u), 1e-3f);
    EXPECT_FLOAT_EQ(w.pdf[i], visible_wavelength_pdf(w.lambda[i]));
  }
  EXPECT_FALSE(w.secondary_terminated());
  const float hero_pdf = w.pdf[0];
  w.terminate_secondary();
  EXPECT_TRUE(w.secondary_terminated());
  EXPECT_FLOAT_EQ(w.pdf[0], hero_pdf / kSpectrumSamples);
  for (int i = 1; i < kSpectrumSamples; ++i) EXPECT_EQ(w.pdf[i], 0.0f);
  w.terminate_secondary();  // idempotent
  EXPECT_FLOAT_EQ(w.pdf[0], hero_pdf / kSpectrumSamples);
}

TEST(SpectrumArithmetic, Basics) {
  const SampledSpectrum a(1, 2, 3, 4), b(2.0f);
  EXPECT_EQ(a + b, SampledSpectrum(3, 4, 5, 6));
  EXPECT_EQ(a * b, SampledSpectrum(2, 4, 6, 8));
  EXPECT_EQ(a / SampledSpectrum(1, 0, 1, 2), SampledSpectrum(1, 0, 3, 2));  // 0 where divisor is 0
  EXPECT_EQ(a.max_component(), 4.0f);
  EXPECT_EQ(a.min_component(), 1.0f);
  EXPECT_EQ(a.average(), 2.5f);
  EXPECT_TRUE(SampledSpectrum().is_black());
  EXPECT_FALSE(a.is_black());
  EXPECT_TRUE(SampledSpectrum(1, NAN, 0, 0).has_nan());
  EXPECT_FALSE(SampledSpectrum(1, INFINITY, 0, 0).is_finite());
  EXPECT_EQ(max(a, SampledSpectrum(2.5f)), SampledSpectrum(2.5f, 2.5f, 3, 4));
}

TEST(SpectrumCie, ObserverAndIlluminantTables) {
  // Published: integral of ybar over 360-830 nm at 1 nm is 106.857 (CIE 015:2018 table);
  // our trapezoid over the interpolated 5 nm table must be within 0.1 %.
  EXPECT_NEAR(cie_y_integral(), 106.857, 0.11);
  EXPECT_FLOAT_EQ(cie_y(555), 1.0f);
  EXPECT_FLOAT_EQ(cie_d65(560), 100.0f);
  EXPECT_NEAR(cie_x(602.5f), (1.0622f + 1.0456f) / 2, 1e-6f);  // interpolation
  EXPECT_EQ(cie_x(300), 0.0f);
  // D65 white point chromaticity (CIE 015:2018: x = 0.31272, y = 0.32903).
  const Xyz w = d65_white_xyz();
  EXPECT_NEAR(w.x / (w.x + w.y + w.z), 0.31272, 2e-4);
  EXPECT_NEAR(w.y / (w.x + w.y + w.z), 0.32903, 2e-4);
  // The matrix matches IEC 61966-2-1 sRGB (built from the same primaries, white from the table).
  const Rgb r = xyz_to_linear_rec709(Xyz{1, 0, 0});
  EXPECT_NEAR(r.r, 3.2406f, 3e-3f);
  EXPECT_NEAR(r.g, -0.9689f, 3e-3f);
  EXPECT_NEAR(r.b, 0.0557f, 3e-3f);
  const Rgb white = xyz_to_linear_rec709(w);
  EXPECT_NEAR(white.r, 1.0f, 1e-5f);
  EXPECT_NEAR(white.g, 1.0f, 1e-5f);
  EXPECT_NEAR(white.b, 1.0f, 1e-5f);
  const Xyz back = linear_rec709_to_xyz(Rgb{0.2f, 0.5f, 0.9f});
  const Rgb again = xyz_to_linear_rec709(back);
  EXPECT_NEAR(again.r, 0.2f, 1e-5f);
  EXPECT_NEAR(again.g, 0.5f, 1e-5f);
  EXPECT_NEAR(again.b, 0.9f, 1e-5f);
}

TEST(SpectrumCie, WhiteIlluminantRendersWhite) {
  const RgbIlluminantSpectrum white(Rgb{1, 1, 1});
  const Xyz xyz = integrate_xyz(white);
  const Xyz d65 = d65_white_xyz();
  EXPECT_NEAR(xyz.x, d65.x, 1e-4f);
  EXPECT_NEAR(xyz.y, 1.0f, 1e-4f);
  EXPECT_NEAR(xyz.z, d65.z, 1e-4f);
  // Monte Carlo estimator with hero wavelengths converges to RGB (1, 1, 1).
  double r = 0, g = 0, b = 0;
  const int n = 20000;
  Pcg32 rng(7);
  for (int i = 0; i < n; ++i) {
    const SampledWavelengths w = SampledWavelengths::sample_visible(rng.next_float());
    const Rgb c = to_rgb(white.sample(w), w);
    r += c.r, g += c.g, b += c.b;
  }
  EXPECT_NEAR(r / n, 1.0, 5e-3);
  EXPECT_NEAR(g / n, 1.0, 5e-3);
  EXPECT_NEAR(b / n, 1.0, 5e-3);
}

TEST(SpectrumCie, EstimatorHandlesTerminatedWavelengths) {
  // Terminating the secondaries keeps the estimator unbiased (hero weighted N times).
  const RgbIlluminantSpectrum light(Rgb{0.8f, 0.3f, 0.1f});
  const Xyz ref = integrate_xyz(light);
  double y = 0, x = 0;
  const int n = 40000;
  Pcg32 rng(11);
  for (int i = 0; i < n; ++i) {
    SampledWavelengths w = SampledWavelengths::sample_visible(rng.next_float());
    w.terminate_secondary();
    const Xyz c = to_xyz(light.sample(w), w);
    x += c.x;
    y += c.y;
  }
  EXPECT_NEAR(x / n, ref.x, 0.01 * ref.x);
  EXPECT_NEAR(y / n, ref.y, 0.01 * ref.y);
}

TEST(SpectrumUplift, RoundTripOverAGridIncludingSaturatedColours) {
  const float levels[] = {0.0f, 0.05f, 0.3f, 0.6f, 0.9f, 1.0f};
  double worst = 0;
  for (float r : levels)
    for (float g : levels)
      for (float b : levels) {
        const RgbReflectanceSpectrum s = RgbReflectanceSpectrum::fit(Rgb{r, g, b});
        const Rgb p = s.project();
        const double err = std::max({std::abs(p.r - r), std::abs(p.g - g), std::abs(p.b - b)});
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-3) << "rgb " << r << " " << g << " " << b << " -> " << p.r << " " << p.g << " " << p.b;
        for (int l = 360; l <= 830; l += 10) {
          const float v = s(static_cast<float>(l));
          ASSERT_GE(v, 0.0f);
          ASSERT_LE(v, 1.0f);
        }
      }
  std::printf("worst uplift round-trip error over the grid: %.2e\n", worst);
}

TEST(SpectrumUplift, IlluminantRoundTripAndReflectanceEstimator) {
  for (const Rgb c : {Rgb{2.0f, 1.0f, 0.5f}, Rgb{0.1f, 0.2f, 3.0f}, Rgb{0, 0, 0}}) {
    const RgbIlluminantSpectrum s(c);
    const Rgb p = xyz_to_linear_rec709(integrate_xyz(s));
    EXPECT_NEAR(p.r, c.r, 2e-3f * std::max(1.0f, c.r));
    EXPECT_NEAR(p.g, c.g, 2e-3f * std::max(1.0f, c.g));
    EXPECT_NEAR(p.b, c.b, 2e-3f * std::max(1.0f, c.b));
  }
  // Reflectance under a white light, through the MC estimator.
  const RgbReflectanceSpectrum refl = RgbReflectanceSpectrum::fit(Rgb{0.7f, 0.2f, 0.05f});
  const RgbIlluminantSpectrum white(Rgb{1, 1, 1});
  double r = 0, g = 0, b = 0;
  const int n = 40000;
  Pcg32 rng(3);
  for (int i = 0; i < n; ++i) {
    const SampledWavelengths w = SampledWavelengths::sample_visible(rng.next_float());
    const Rgb c = to_rgb(refl.sample(w) * white.sample(w), w);
    r += c.r, g += c.g, b += c.b;
  }
  EXPECT_NEAR(r / n, 0.7, 0.01);
  EXPECT_NEAR(g / n, 0.2, 0.01);
  EXPECT_NEAR(b / n, 0.05, 0.01);
}

TEST(SpectrumColorDifference, Ciede2000MatchesSharmaWuDalalTestData) {
  // Pairs 1, 4, 7 and 10 of Table 1 of Sharma, Wu & Dalal 2005.
  EXPECT_NEAR(delta_e_2000({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(delta_e_2000({50, -1.3802, -84.2814}, {50, 0, -82.7485}), 1.0000, 1e-4);
  EXPECT_NEAR(delta_e_2000({50, 0, 0}, {50, -1, 2}), 2.3669, 1e-4);
  EXPECT_NEAR(delta_e_2000({50, 2.49, -0.001}, {50, -2.49, 0.0009}), 7.1792, 1e-4);
  EXPECT_DOUBLE_EQ(delta_e_2000({40, 10, -5}, {40, 10, -5}), 0.0);
  // Symmetric.
  EXPECT_NEAR(delta_e_2000({50, 0, -82.7485}, {50, 2.6772, -79.7751}), 2.0425, 1e-4);
  // Lab of the white is (100, 0, 0).
  const Lab w = xyz_to_lab(d65_white_xyz());
  EXPECT_NEAR(w.l, 100, 1e-4);
  EXPECT_NEAR(w.a, 0, 1e-3);
  EXPECT_NEAR(w.b, 0, 1e-3);
}

}  // namespace
}  // namespace helix::render
