// The denoiser on synthetic renders whose truth is known. Each property has a negative
// control: switching off the mechanism it checks (the id guard, the firefly repair) makes
// the same check fail.
#include "helix/denoise/denoise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "helix/core/error.h"
#include "synthetic.h"

namespace helix::denoise {
namespace {

using test::make_render;
using test::Rgb;
using test::Synthetic;

float value(const image::Image& img, int x, int y, const char* channel) { return img.at(x, y, img.channel_index(channel)); }

/// Root-mean-square error of R G B against the truth.
double rms_error(const image::Image& img, const Synthetic& s, const char* prefix = "") {
  double sum = 0.0;
  const std::string names[] = {std::string(prefix) + "R", std::string(prefix) + "G", std::string(prefix) + "B"};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double e = img.at(x, y, img.channel_index(names[c])) - s.colour(x, y)[static_cast<std::size_t>(c)];
        sum += e * e;
      }
  return std::sqrt(sum / (3.0 * static_cast<double>(img.num_pixels())));
}

TEST(Denoise, NoiseFreeImageIsKept) {
  // Texture, shading gradient and two elements with a hard edge; both halves equal.
  Synthetic s;
  s.sigma = 0.0f;
  s.albedo = [](int x, int y) { return Rgb{0.2f + 0.6f * float((x / 4 + y / 4) % 2), 0.5f, 0.3f + 0.01f * float(x)}; };
  s.colour = [&](int x, int y) {
    const Rgb a = s.albedo(x, y);
    const float light = 0.5f + 0.02f * float(y) + (x >= 40 ? 3.0f : 0.0f);
    return Rgb{a[0] * light, a[1] * light, a[2] * light};
  };
  s.element = [](int x, int) { return x >= 40 ? 2 : 1; };
  const image::Image in = make_render(s);
  const image::Image out = denoise(in);
  double worst = 0.0;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (const char* c : {"R", "G", "B"}) {
        const double rel = std::fabs(value(out, x, y, c) - value(in, x, y, c)) / std::max(1e-3f, value(in, x, y, c));
        worst = std::max(worst, rel);
      }
  EXPECT_LT(worst, 1e-3);
}

TEST(Denoise, HalfBufferNoiseIsReadFromTheHalvesNotFromTheVarianceScale) {
  // The variance AOV gives the shape of the noise; its scale is taken from the halves'
  // own difference (Helix's variance.* and the even / odd halves are estimated
  // differently: adaptive.h). So a variance AOV 4x too large or too small gives the
  // same image, and one that is right gives the noise-level result.
  Synthetic s;
  s.sigma = 0.2f;
  s.colour = [](int x, int y) { return Rgb{0.2f + 0.01f * float(x), 0.5f, 0.3f + 0.005f * float(y)}; };
  const image::Image in = make_render(s);
  const image::Image reference = denoise(in);
  for (const float scale : {0.25f, 4.0f}) {
    image::Image scaled = in;
    for (const char* name : {"variance.R", "variance.G", "variance.B"})
      for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) scaled.at(x, y, in.channel_index(name)) *= scale;
    const image::Image out = denoise(scaled);
    double largest = 0;
    for (int y = 0; y < in.height; ++y)
      for (int x = 0; x < in.width; ++x)
        largest = std::max(largest, std::fabs(double(value(out, x, y, "G")) - value(reference, x, y, "G")));
    EXPECT_LT(largest, 1e-4) << "variance x " << scale;
  }
  EXPECT_LT(rms_error(reference, s), rms_error(in, s) / 3.0);
}

TEST(Denoise, ConstantColourConvergesAsNoiseFalls) {
  double previous = 1e30;
  for (const float sigma : {0.4f, 0.2f, 0.1f, 0.05f}) {
    Synthetic s;
    s.sigma = sigma;
    const image::Image in = make_render(s);
    const image::Image out = denoise(in);
    const double before = rms_error(in, s), after = rms_error(out, s);
    EXPECT_LT(after, before / 5.0) << "sigma " << sigma;
    EXPECT_LT(after, previous) << "sigma " << sigma;
    previous = after;
  }
}

/// Left of column 32 one element, right another: colours `left` and `right`, the same
/// albedo, normal, depth and material, so that only the element id tells them apart.
/// Returns the largest relative deviation, over the two columns beside the edge, of the
/// column mean of the denoised image (two 64x128 renders, 256 pixels a column) from that
/// side's truth. Its noise (one standard error) is sigma / sqrt(2 * 256) = 1.3% at 0.3.
double edge_deviation(float left, float right, float sigma, bool use_ids) {
  double mean[2] = {0.0, 0.0};
  for (const std::uint64_t seed : {1u, 2u}) {
    Synthetic s;
    s.height = 128;
    s.seed = seed;
    s.sigma = sigma;
    s.colour = [=](int x, int) { return x < 32 ? Rgb{left, left, left} : Rgb{right, right, right}; };
    s.element = [](int x, int) { return x < 32 ? 4 : 5; };
    DenoiseOptions options;
    options.use_ids = use_ids;
    const image::Image out = denoise(make_render(s), options);
    for (int k = 0; k < 2; ++k)
      for (int y = 0; y < out.height; ++y) mean[k] += value(out, 31 + k, y, "G") / (2.0 * out.height);
  }
  return std::max(std::fabs(mean[0] - left) / left, std::fabs(mean[1] - right) / right);
}

TEST(Denoise, NoBleedingAcrossElementEdge) {
  // Very different colours: each side stays within noise (3 standard errors) of itself.
  EXPECT_LT(edge_deviation(0.05f, 5.0f, 0.3f, true), 0.04);
  // Close colours: the patches that straddle the edge look alike to NL-means.
  EXPECT_LT(edge_deviation(1.0f, 1.3f, 0.3f, true), 0.04);
}

TEST(Denoise, NegativeControlWithoutIdGuardTheEdgeBleeds) {
  EXPECT_GT(edge_deviation(0.05f, 5.0f, 0.3f, false), 0.08);
  EXPECT_GT(edge_deviation(1.0f, 1.3f, 0.3f, false), 0.08);
}

TEST(Denoise, NoBleedingAcrossMaterialEdge) {
  Synthetic s;
  s.sigma = 0.5f;
  s.colour = [](int, int y) { return y < 32 ? Rgb{1.0f, 1.0f, 1.0f} : Rgb{1.3f, 1.3f, 1.3f}; };
  s.material = [](int, int y) { return y < 32 ? 0 : 7; };
  s.element = [](int, int) { return -1; };  // the backdrop: no element, two materials
  const image::Image out = denoise(make_render(s));
  for (const int y : {31, 32}) {
    double mean = 0.0;
    for (int x = 0; x < out.width; ++x) mean += value(out, x, y, "R");
    mean /= out.width;
    EXPECT_NEAR(mean, y < 32 ? 1.0 : 1.3, 0.03 * (y < 32 ? 1.0 : 1.3)) << "row " << y;
  }
}

/// Largest value of the denoised G channel in the 11x11 block around (32, 32), leaving
/// out the pixel itself, after a 1000x firefly at (32, 32) in half 0.
struct FireflyResult {
  float centre = 0, neighbours = 0;
};
FireflyResult firefly(bool repair) {
  Synthetic s;
  s.sigma = 0.05f;
  image::Image in = make_render(s);
  for (int c = 0; c < 3; ++c) test::set_half(in, 0, 32, 32, c, 500.0f);
  DenoiseOptions options;
  options.repair_fireflies = repair;
  DenoiseStats stats;
  const image::Image out = denoise(in, options, "firefly", &stats);
  FireflyResult r;
  for (int y = 27; y <= 37; ++y)
    for (int x = 27; x <= 37; ++x) {
      const float v = value(out, x, y, "G");
      if (x == 32 && y == 32) r.centre = v;
      else r.neighbours = std::max(r.neighbours, v);
    }
  if (repair) {
    EXPECT_GE(stats.fireflies, 1u);
  }
  return r;
}

TEST(Denoise, FireflyDoesNotSpread) {
  const FireflyResult r = firefly(true);
  EXPECT_LT(r.neighbours, 0.5f * 1.1f);  // within noise of the background 0.5
  EXPECT_LT(r.centre, 0.5f * 3.0f);
}

TEST(Denoise, NegativeControlWithoutRepairTheFireflySpreads) {
  const FireflyResult r = firefly(false);
  EXPECT_GT(r.neighbours, 0.5f * 1.1f);
}

bool all_finite(const image::Image& img) {
  for (const float v : img.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

TEST(Denoise, NoNanOrInfFromFiniteInput) {
  Synthetic zeros;
  zeros.colour = [](int, int) { return Rgb{0, 0, 0}; };
  zeros.albedo = zeros.colour;
  EXPECT_TRUE(all_finite(denoise(make_render(zeros)))) << "all zeros";

  Synthetic huge;
  huge.colour = [](int x, int y) { return Rgb{1e30f * float((x + y) % 3), 1e37f * float(x % 2), 1e-30f}; };
  huge.sigma = 1.0f;
  image::Image in = make_render(huge);
  for (float& v : in.pixels) v = std::isfinite(v) ? v : 3e38f;  // variances overflow: the largest float instead
  for (int x = 0; x < in.width; ++x) in.at(x, 5, in.channel_index("variance.G")) = 3e38f;
  EXPECT_TRUE(all_finite(denoise(in))) << "huge values";

  Synthetic fireflies;
  image::Image with_fireflies = make_render(fireflies);
  for (int k = 0; k < 40; ++k) test::set_half(with_fireflies, k % 2, (k * 37) % 64, (k * 11) % 64, k % 3, 1e20f);
  with_fireflies.at(3, 3, with_fireflies.channel_index("Z")) = 1e10f;  // nothing hit
  with_fireflies.at(4, 3, with_fireflies.channel_index("N.X")) = -1e30f;
  EXPECT_TRUE(all_finite(denoise(with_fireflies))) << "fireflies";

  Synthetic negative;  // renders can carry small negative values (filter lobes)
  negative.colour = [](int x, int) { return Rgb{x % 2 ? -0.1f : 0.4f, 0.0f, 1.0f}; };
  EXPECT_TRUE(all_finite(denoise(make_render(negative)))) << "negative";
}

TEST(Denoise, BitIdenticalForAnyThreadCount) {
  Synthetic s;
  s.width = 150;  // not a multiple of the tile size
  s.height = 90;
  s.sigma = 0.3f;
  s.colour = [](int x, int y) { return Rgb{0.1f + 0.01f * float(x), 0.5f, 0.2f + 0.005f * float(y)}; };
  s.albedo = [](int x, int) { return Rgb{x % 20 < 10 ? 0.2f : 0.7f, 0.5f, 0.5f}; };
  s.element = [](int x, int y) { return (x / 30 + y / 30) % 3; };
  const image::Image in = make_render(s);
  DenoiseOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const image::Image a = denoise(in, one), b = denoise(in, two);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
}

TEST(Denoise, OutputKeepsNoisyBeautyAndEveryChannel) {
  Synthetic s;
  const image::Image in = make_render(s);
  const image::Image out = denoise(in);
  for (const std::string& c : in.channels) EXPECT_TRUE(out.has_channel(c)) << c;
  for (const char* c : {"noisy.R", "noisy.G", "noisy.B", "noisy.A"}) ASSERT_TRUE(out.has_channel(c)) << c;
  EXPECT_EQ(out.channels.size(), in.channels.size() + 4);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      EXPECT_EQ(value(out, x, y, "noisy.R"), value(in, x, y, "R"));
      EXPECT_EQ(value(out, x, y, "noisy.A"), value(in, x, y, "A"));
      EXPECT_EQ(value(out, x, y, "A"), value(in, x, y, "A"));
      EXPECT_EQ(value(out, x, y, "id.element"), value(in, x, y, "id.element"));
    }
  EXPECT_EQ(out.metadata.at("helix:denoiser"), "nfor");
}

TEST(Denoise, MissingChannelsAreNamed) {
  Synthetic s;
  const image::Image full = make_render(s);
  std::vector<std::string> kept;
  for (const std::string& c : full.channels)
    if (c != "half1.G" && c != "variance.N") kept.push_back(c);
  const image::Image partial = image::select_channels(full, kept);
  try {
    denoise(partial, {}, "render.exr");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[0].where.file, "render.exr");
    EXPECT_NE(e.diagnostics()[0].format().find("half1.G"), std::string::npos);
    EXPECT_NE(e.diagnostics()[1].format().find("variance.N"), std::string::npos);
  }
}

}  // namespace
}  // namespace helix::denoise
