// Adaptive sampling's error estimates (adaptive.h): the split variance (the newest
// power-of-two block of samples against those before it), the marginal gain that decides
// where samples go, the neighbourhood rule, and the variance AOV's scaling of the
// i.i.d. estimate.
#include <gtest/gtest.h>

#include <vector>

#include "adaptive.h"
#include "helix/core/rng.h"
#include "sampler.h"

namespace helix::render {
namespace {

// A pixel of the samples first..last-1 of grey value value(i).
template <class Value>
PixelSums grey_pixel(std::uint32_t first, std::uint32_t last, Value value) {
  PixelSums p;
  for (std::uint32_t i = first; i < last; ++i) {
    RadianceSample s;
    const float v = value(i);
    s.radiance = {v, v, v};
    add_sample(p, s, i);
  }
  return p;
}

// A pixel of n samples of grey value mean +- noise (uniform), seeded per pixel.
PixelSums pixel(float mean, float noise, std::uint32_t n, std::uint64_t seed) {
  Pcg32 rng(seed);
  return grey_pixel(0, n, [&](std::uint32_t) { return mean + noise * (2 * rng.next_float() - 1); });
}

TEST(Adaptive, SplitVarianceIsUnbiasedForIndependentSamples) {
  // Uniform noise of half-width a: per-sample variance a^2 / 3, of the mean / n. 32
  // samples split 16 + 16, 40 split 32 + 8.
  const float a = 0.3f;
  for (const std::uint32_t n : {32u, 40u}) {
    double sum = 0;
    const int trials = 4000;
    for (int t = 0; t < trials; ++t) sum += split_variance(pixel(0.5f, a, n, std::uint64_t(t)), 0);
    EXPECT_NEAR(sum / trials, a * a / 3 / n, 0.06 * a * a / 3 / n) << n << " samples";
  }
}

// A pixel whose sample i is f of the Sobol sampler's first dimensions: a lit disk over
// the pixel area (the first pair) times a soft shadow (the next dimension), i.e. an
// edge and a penumbra, the kind of integrand Owen-scrambled points converge on faster
// than i.i.d. ones.
PixelSums sobol_pixel(std::uint64_t pixel_index, std::uint32_t n) {
  return grey_pixel(0, n, [&](std::uint32_t i) {
    SobolSampler sampler(7, pixel_index, i);
    const Sample2 u = sampler.get_2d();
    const float light = sampler.get_1d();
    const float disk = (u.x - 0.3f) * (u.x - 0.3f) + (u.y - 0.4f) * (u.y - 0.4f) < 0.2f ? 1.0f : 0.2f;
    return disk * (light < 0.6f ? 1.0f : 0.3f);
  });
}

TEST(Adaptive, SplitVarianceFollowsTheErrorOfSobolPoints) {
  // Over many pixels (independent scrambles): the true variance of a pixel's mean, and
  // the mean of the estimates. The even and odd samples each fill one half of the first
  // coordinate, so their difference overstates the error several times; the two blocks
  // of the split are nets over the whole pixel.
  const int pixels = 4000;
  for (const std::uint32_t n : {16u, 64u}) {
    double sum = 0, sum_sq = 0, split = 0, even_odd = 0;
    for (int k = 0; k < pixels; ++k) {
      const PixelSums p = sobol_pixel(std::uint64_t(k), n);
      const double m = p.mean(0);
      sum += m;
      sum_sq += m * m;
      split += split_variance(p, 0);
      const double d = p.even_mean(0) - p.odd_mean(0);
      even_odd += d * d / 4;  // (m_even - m_odd)^2 / (n (2/n + 2/n))
    }
    const double truth = (sum_sq - sum * sum / pixels) / (pixels - 1);
    split /= pixels;
    even_odd /= pixels;
    EXPECT_GT(split, 0.7 * truth) << n << " samples";
    EXPECT_LT(split, 1.6 * truth) << n << " samples";
    EXPECT_GT(even_odd, 2.0 * truth) << n << " samples";
  }
}

TEST(Adaptive, NoisyPixelsGainMoreAndQuietNeighbourhoodsConverge) {
  const int w = 12, h = 6;
  std::vector<PixelSums> pixels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels.push_back(pixel(0.5f, x < 6 ? 0.01f : 0.5f, 16, std::uint64_t(y * w + x)));
  const std::vector<double> gain = marginal_gain(pixels, w, h);
  EXPECT_GT(gain[3 * w + 10], 100 * gain[3 * w + 1]);
  std::vector<PixelProgress> progress(pixels.size());
  update_convergence(pixels, progress, w, h, 0.05, 16);
  EXPECT_TRUE(progress[3 * w + 1].converged);    // quiet, quiet neighbours
  EXPECT_FALSE(progress[3 * w + 5].converged);   // quiet, but next to the noisy half
  EXPECT_FALSE(progress[3 * w + 10].converged);  // noisy
  // Below min_spp nothing stops.
  progress.assign(pixels.size(), PixelProgress{});
  update_convergence(pixels, progress, w, h, 0.05, 32);
  for (const PixelProgress& p : progress) EXPECT_FALSE(p.converged);
}

TEST(Adaptive, TimeLimitedRoundsRestTheQuietHalf) {
  // Columns 0-3 quiet, 5-7 noisy; column 4 is quiet but takes its noisy neighbours' gain
  // (the 3x3 dilation), so the noisy-looking half is columns 4-7 and the median falls
  // between the halves.
  const int w = 8, h = 4;
  std::vector<PixelSums> pixels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels.push_back(pixel(0.5f, x < 5 ? 0.01f : 0.5f, 16, std::uint64_t(100 + y * w + x)));
  std::vector<PixelProgress> progress(pixels.size());
  rest_quiet_half(pixels, progress, w, h);
  int resting = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_TRUE(progress[std::size_t(y * w + x)].resting) << x << "," << y;
    for (int x = 5; x < w; ++x) EXPECT_FALSE(progress[std::size_t(y * w + x)].resting) << x << "," << y;
    for (int x = 0; x < w; ++x) resting += progress[std::size_t(y * w + x)].resting;
  }
  EXPECT_NEAR(resting, w * h / 2, 1);
}

TEST(Adaptive, VarianceAovFollowsTheSplitEstimate) {
  // Samples 0-7 at +d, 8-15 at -d: the i.i.d. estimate sees about d^2 / n, the split into
  // the newest block (8-15) and the samples before it sees the full difference 2d.
  const int w = 6, h = 6;
  const std::vector<PixelSums> pixels(w * h, grey_pixel(0, 16, [](std::uint32_t i) { return i >= 8 ? 0.4f : 0.6f; }));
  EXPECT_EQ(pixels[0].block_samples, 8u);
  EXPECT_EQ(pixels[0].block_log2, 3);
  const std::vector<float> v = pixel_variance(pixels, w, h, 0);
  for (float x : v) EXPECT_NEAR(x, split_variance(pixels[0], 0), 1e-6);
  EXPECT_NEAR(split_variance(pixels[0], 0), 0.01, 1e-6);  // (2 d)^2 / (16 (1/8 + 1/8))
}

TEST(Adaptive, MergedSampleRangesKeepTheNewestBlock) {
  // Samples 0-19 rendered as 0-5, 6-11 and 12-19 (as farm parts): the merged sums hold
  // the block 16-19 as the single render's do.
  const auto range = [](std::uint32_t first, std::uint32_t last) {
    return grey_pixel(first, last, [](std::uint32_t i) { return float(i); });
  };
  const PixelSums whole = range(0, 20);
  PixelSums merged = range(0, 6);
  merged.merge(range(6, 12));
  merged.merge(range(12, 20));
  EXPECT_EQ(merged.block_log2, whole.block_log2);
  EXPECT_EQ(merged.block_samples, 4u);
  EXPECT_EQ(merged.block_samples, whole.block_samples);
  EXPECT_DOUBLE_EQ(merged.block[0], whole.block[0]);
  EXPECT_DOUBLE_EQ(merged.block[0], 16.0 + 17 + 18 + 19);
  // A part within the newest block of the one before it adds to that block.
  PixelSums within = range(16, 18);
  within.merge(range(18, 20));
  EXPECT_EQ(within.block_samples, 4u);
  EXPECT_DOUBLE_EQ(within.block[0], whole.block[0]);
}

}  // namespace
}  // namespace helix::render
