// EnvironmentMap: bilinear lookup (exact for ramps, continuous across the u seam),
// uplift round trip against rgb(), the coefficient table against the per-colour fit,
// sampling (normalised, chi-square against pdf(), covering the filtered support) and
// loading EXR files.
#include "environment_map.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "helix/core/error.h"
#include "helix/render/color.h"
#include "sampling_test_util.h"

namespace helix::render {
namespace {

std::vector<Rgb> random_texels(int w, int h, unsigned seed, float hi = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(0.0f, hi);
  std::vector<Rgb> t(std::size_t(w) * std::size_t(h));
  for (Rgb& c : t) c = {d(rng), d(rng), d(rng)};
  return t;
}

float max_abs_diff(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
float max_component(const Rgb& c) { return std::max({c.r, c.g, c.b}); }

// RGB of a spectrum s(lambda) (emission, 1/nm) by the 1 nm quadrature of color.h.
template <class F>
Rgb project(F s) {
  return xyz_to_linear_rec709(integrate_xyz(s));
}

SampledWavelengths single_wavelength(float lambda) {
  SampledWavelengths w;
  for (int i = 0; i < kSpectrumSamples; ++i) {
    w.lambda[i] = lambda;
    w.pdf[i] = 1;
  }
  return w;
}

Rgb project_radiance(const EnvironmentMap& map, float u, float v) {
  return project([&](float l) { return map.radiance(u, v, single_wavelength(l))[0]; });
}

std::string write_exr(const std::string& name, const std::vector<float>& rgb, int w, int h) {
  const std::string path = std::string(HELIX_TEST_OUTPUT_DIR) + "/" + name;
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return {};
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close()) return {};
  return path;
}

// ---------------------------------------------------------------- lookup

TEST(EnvironmentMap, BilinearIsExactForALinearRamp) {
  // r grows with i, g with j; between texel centres (away from the u seam and the
  // clamped half texels at the poles) bilinear interpolation reproduces the ramp.
  const int w = 8, h = 6;
  std::vector<Rgb> t;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) t.push_back({0.5f + float(i), 2.0f + 0.25f * float(j), 1.0f});
  const EnvironmentMap map = EnvironmentMap::from_texels(t, w, h);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> du(0.5f / w, (w - 0.5f) / w), dv(0.5f / h, (h - 0.5f) / h);
  for (int n = 0; n < 1000; ++n) {
    const float u = du(rng), v = dv(rng);
    const Rgb expect{0.5f + (u * w - 0.5f), 2.0f + 0.25f * (v * h - 0.5f), 1.0f};
    ASSERT_LT(max_abs_diff(map.rgb(u, v), expect), 2e-5f) << u << " " << v;
  }
  // At the texel centres it returns the texels.
  EXPECT_LT(max_abs_diff(map.rgb(3.5f / w, 2.5f / h), map.texel(3, 2)), 1e-6f);
}

TEST(EnvironmentMap, BilinearIsContinuousAcrossTheSeamAndClampsAtThePoles) {
  const int w = 16, h = 8;
  const EnvironmentMap map = EnvironmentMap::from_texels(random_texels(w, h, 7), w, h);
  for (int n = 0; n <= 40; ++n) {
    const float v = float(n) / 40;
    const Rgb left = map.rgb(std::nextafter(1.0f, 0.0f), v), at = map.rgb(0.0f, v), right = map.rgb(1e-6f, v);
    EXPECT_LT(max_abs_diff(left, at), 1e-4f) << v;
    EXPECT_LT(max_abs_diff(right, at), 1e-4f) << v;
    // u wraps: one turn later is the same direction.
    EXPECT_LT(max_abs_diff(map.rgb(0.3f, v), map.rgb(1.3f, v)), 1e-5f);
    EXPECT_LT(max_abs_diff(map.rgb(0.3f, v), map.rgb(-0.7f, v)), 1e-5f);
  }
  // On the seam, halfway between the last and the first texel of a row.
  const Rgb a = map.texel(w - 1, 3), b = map.texel(0, 3);
  EXPECT_LT(max_abs_diff(map.rgb(0.0f, 3.5f / h), (a + b) * 0.5f), 1e-6f);
  // Within half a texel of the pole the map is constant in v.
  EXPECT_LT(max_abs_diff(map.rgb(0.37f, 0.0f), map.rgb(0.37f, 0.5f / h)), 1e-6f);
  EXPECT_LT(max_abs_diff(map.rgb(0.37f, 1.0f), map.rgb(0.37f, 1 - 0.5f / h)), 1e-6f);
}

// ---------------------------------------------------------------- uplift

TEST(EnvironmentMap, RadianceProjectsToRgbForGreySaturatedAndHdrTexels) {
  // One row of characteristic texels; checked at the texel centres and between them.
  const std::vector<Rgb> t = {{0.5f, 0.5f, 0.5f},   {20, 20, 20},          {0.9f, 0.1f, 0.05f},
                              {40, 5, 1},           {0.05f, 0.2f, 0.8f},   {0.1f, 0.7f, 0.15f},
                              {3, 2.5f, 0.2f},      {0.001f, 0.002f, 0.0015f}};
  const int w = int(t.size());
  const EnvironmentMap map = EnvironmentMap::from_texels(t, w, 1);
  float worst = 0;
  for (int i = 0; i < w; ++i) {
    for (float f : {0.5f, 0.75f, 1.0f}) {
      const float u = (float(i) + f) / float(w);
      const Rgb ref = map.rgb(u, 0.5f), got = project_radiance(map, u, 0.5f);
      const float rel = max_abs_diff(got, ref) / max_component(ref);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 2e-3f) << "texel " << i << " + " << f << ": rgb " << ref.r << " " << ref.g << " " << ref.b
                            << " radiance projects to " << got.r << " " << got.g << " " << got.b;
    }
  }
  std::printf("uplift round trip: worst |rgb(radiance) - rgb| / max(rgb) = %.2e\n", worst);
  // At a texel centre the spectrum is the one every other colour gets,
  // RgbIlluminantSpectrum of the texel (not merely some spectrum with the same RGB).
  float worst_spectral = 0;
  for (int i = 0; i < w; ++i) {
    const RgbIlluminantSpectrum ref(t[std::size_t(i)]);
    for (int l = 360; l <= 830; l += 5) {
      const float got = map.radiance((float(i) + 0.5f) / float(w), 0.5f, single_wavelength(float(l)))[0];
      const float diff = std::abs(got - ref(float(l))) / (ref.scale() * d65_unit_luminance(float(l)) + 1e-30f);
      worst_spectral = std::max(worst_spectral, diff);
      EXPECT_LT(diff, 2e-3f) << "texel " << i << " at " << l << " nm: " << got << " vs " << ref(float(l));
    }
  }
  std::printf("spectra against RgbIlluminantSpectrum: worst |difference| / (scale D65) = %.2e\n", worst_spectral);
  // Greys are exact (the grey corner of the table is exactly 0, a constant shape).
  const Rgb g = project_radiance(map, 1.5f / w, 0.5f);
  EXPECT_LT(max_abs_diff(g, {20, 20, 20}) / 20, 1e-4f);
}

TEST(EnvironmentMap, SampledRadianceEstimatesRgb) {
  // The renderer's estimator: to_rgb over stratified wavelengths converges to rgb().
  const std::vector<Rgb> t = {{0.9f, 0.1f, 0.05f}, {40, 5, 1}, {0.5f, 0.5f, 0.5f}, {0.05f, 0.2f, 0.8f}};
  const EnvironmentMap map = EnvironmentMap::from_texels(t, 4, 1);
  for (float u : {0.125f, 0.3f, 0.5f, 0.875f}) {
    const int n = 4096;
    Rgb sum;
    for (int k = 0; k < n; ++k) {
      const SampledWavelengths lambda = SampledWavelengths::sample_visible((float(k) + 0.5f) / n);
      sum = sum + to_rgb(map.radiance(u, 0.5f, lambda), lambda) * (1.0f / n);
    }
    const Rgb ref = map.rgb(u, 0.5f);
    EXPECT_LT(max_abs_diff(sum, ref) / max_component(ref), 5e-3f) << u;
  }
}

TEST(EnvironmentMap, TableMatchesThePerColourFit) {
  // The table's uplift against RgbIlluminantSpectrum's own fit, for random colours
  // (saturations spread by cubing), by the RGB each projects to.
  const RgbIlluminantTable& table = RgbIlluminantTable::get();
  std::printf("largest residual at the table's nodes: %.2e\n", table.max_node_residual());
  EXPECT_LT(table.max_node_residual(), 0.05f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  double worst_table = 0, worst_fit = 0, sum_table = 0, sum_fit = 0;
  const std::vector<Rgb> primaries = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  const int n = 300 + int(primaries.size());
  for (int k = 0; k < n; ++k) {
    const float e = 0.1f + 10 * d(rng);
    const Rgb c = k < int(primaries.size()) ? primaries[std::size_t(k)]
                                             : Rgb{e * std::pow(d(rng), 3.0f), e * std::pow(d(rng), 3.0f),
                                                   e * std::pow(d(rng), 3.0f)};
    const float scale = 2 * max_component(c);
    const auto co = table.coefficients(c);
    const RgbReflectanceSpectrum shape = RgbReflectanceSpectrum::from_coefficients(co);
    const Rgb from_table = project([&](float l) { return scale * shape(l) * d65_unit_luminance(l); });
    const RgbIlluminantSpectrum direct(c);
    const Rgb from_fit = project(direct);
    const double et = max_abs_diff(from_table, c) / max_component(c);
    const double ef = max_abs_diff(from_fit, c) / max_component(c);
    worst_table = std::max(worst_table, et);
    worst_fit = std::max(worst_fit, ef);
    sum_table += et;
    sum_fit += ef;
    // Where the fit reproduces a colour, the table does too.
    EXPECT_LT(et, ef + 2e-3) << c.r << " " << c.g << " " << c.b;
  }
  std::printf("relative RGB error, table: mean %.2e max %.2e; per-colour fit: mean %.2e max %.2e\n",
              sum_table / n, worst_table, sum_fit / n, worst_fit);
}

// ---------------------------------------------------------------- sampling

TEST(EnvironmentMap, PdfIntegratesToOne) {
  const int w = 12, h = 6;
  std::vector<Rgb> t = random_texels(w, h, 5);
  t[7] = {50, 40, 30};  // a sun
  const EnvironmentMap map = EnvironmentMap::from_texels(t, w, h);
  // pdf is constant on texel cells: the midpoint rule on a refinement of them is exact.
  const int nu = 4 * w, nv = 4 * h;
  double sum = 0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) sum += map.pdf((float(i) + 0.5f) / nu, (float(j) + 0.5f) / nv);
  EXPECT_NEAR(sum / (nu * nv), 1.0, 1e-5);
}

TEST(EnvironmentMap, SamplesFollowThePdf) {
  const int w = 8, h = 4;
  std::vector<Rgb> t = random_texels(w, h, 9);
  t[10] = {8, 8, 2};
  const EnvironmentMap map = EnvironmentMap::from_texels(t, w, h);
  const int nu = 2 * w, nv = 2 * h, n = 200000;
  std::vector<double> obs(std::size_t(nu * nv), 0.0), expd(obs.size()), uniform(obs.size());
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  for (int k = 0; k < n; ++k) {
    const EnvironmentMap::UvSample s = map.sample(d(rng), d(rng));
    ASSERT_GT(s.pdf, 0);
    ASSERT_NEAR(s.pdf, map.pdf(s.u, s.v), 1e-4f * s.pdf);
    const int i = std::min(nu - 1, int(s.u * nu)), j = std::min(nv - 1, int(s.v * nv));
    obs[std::size_t(j * nu + i)] += 1;
  }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      expd[std::size_t(j * nu + i)] = double(n) * map.pdf((i + 0.5f) / nu, (j + 0.5f) / nv) / (nu * nv);
      uniform[std::size_t(j * nu + i)] = double(n) / (nu * nv);
    }
  EXPECT_TRUE(chi_square_ok(obs, expd));
  // Negative control: the same samples are not uniform.
  EXPECT_FALSE(chi_square_ok(obs, uniform));
}

TEST(EnvironmentMap, PdfCoversTheFilteredSupportOfASingleTexel) {
  // One bright texel in a black map: bilinear filtering spreads it half a texel into its
  // eight neighbours, and the pdf must be > 0 wherever the map is.
  const int w = 8, h = 8, bright_i = 0, bright_j = 3;  // on the u seam
  std::vector<Rgb> t(std::size_t(w * h));
  t[std::size_t(bright_j * w + bright_i)] = {0, 0, 5};  // pure blue: small luminance
  const EnvironmentMap map = EnvironmentMap::from_texels(t, w, h);
  int lit = 0, lit_outside_texel = 0;
  const int n = 256;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float u = (i + 0.5f) / n, v = (j + 0.5f) / n;
      if (max_component(map.rgb(u, v)) <= 0) continue;
      ++lit;
      if (int(u * w) != bright_i || int(v * h) != bright_j) ++lit_outside_texel;
      ASSERT_GT(map.pdf(u, v), 0) << u << " " << v;
    }
  // The check means something: much of the lit area lies outside the texel's own cell
  // (a distribution over the texels alone would miss it).
  EXPECT_GT(lit_outside_texel, lit / 2);
  // And the sampler goes there.
  // And the sampler goes there, wasting less than a quarter of its samples on the black
  // far halves of the neighbouring cells (piecewise constant over texel cells).
  int outside = 0, black = 0;
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  const int n_samples = 10000;
  for (int k = 0; k < n_samples; ++k) {
    const EnvironmentMap::UvSample s = map.sample(d(rng), d(rng));
    if (max_component(map.rgb(s.u, s.v)) <= 0) ++black;
    if (int(s.u * w) != bright_i || int(s.v * h) != bright_j) ++outside;
  }
  EXPECT_GT(outside, n_samples / 4);
  EXPECT_LT(black, n_samples / 4);
}

TEST(EnvironmentMap, SolidAnglePdfIsTheLatLongJacobian) {
  // d omega = 2 pi^2 sin(theta) du dv.
  const float pi = std::acos(-1.0f);
  EXPECT_NEAR(EnvironmentMap::solid_angle_pdf(1.0f, 0.5f), 1 / (2 * pi * pi), 1e-6f);
  EXPECT_EQ(EnvironmentMap::solid_angle_pdf(1.0f, 0.0f), 0.0f);
  const EnvironmentMap map = EnvironmentMap::from_texels(std::vector<Rgb>(32, Rgb{1, 1, 1}), 8, 4);
  EXPECT_NEAR(map.average_luminance(), 1.0f, 1e-5f);
  // A uniform map is sampled uniformly over the sphere (at the cells' centres, where
  // the per-row sin(theta) weight is evaluated; the midpoint rule costs 0.1% at 32 rows).
  const int w = 16, h = 32;
  const EnvironmentMap uniform = EnvironmentMap::from_texels(std::vector<Rgb>(std::size_t(w * h), Rgb{2, 2, 2}), w, h);
  for (int j = 0; j < h; ++j) {
    const float u = 0.3f, v = (float(j) + 0.5f) / float(h);
    EXPECT_NEAR(EnvironmentMap::solid_angle_pdf(uniform.pdf(u, v), v) * 4 * pi, 1.0f, 2e-3f) << "row " << j;
  }
}

// ---------------------------------------------------------------- files

TEST(EnvironmentMap, LoadsAnExrWithScaleAndCleanUp) {
  const int w = 6, h = 3;
  std::vector<float> px(std::size_t(w * h * 3));
  for (std::size_t k = 0; k < px.size(); ++k) px[k] = 0.1f * float(k);
  px[4] = -1;          // negative: becomes 0
  px[5] = INFINITY;    // not finite: becomes 0
  const std::string path = write_exr("envmap_test.exr", px, w, h);
  ASSERT_FALSE(path.empty()) << "could not write a test EXR: " << OIIO::geterror();
  const EnvironmentMap map = EnvironmentMap::load(path, {2, 1, 0.5f});
  ASSERT_EQ(map.width(), w);
  ASSERT_EQ(map.height(), h);
  EXPECT_FLOAT_EQ(map.texel(0, 0).r, 0.0f);
  EXPECT_FLOAT_EQ(map.texel(1, 0).g, 0.0f);
  EXPECT_FLOAT_EQ(map.texel(1, 0).b, 0.0f);
  const Rgb c = map.texel(2, 1);  // pixel 8: components 24, 25, 26
  EXPECT_NEAR(c.r, 2 * 2.4f, 1e-5f);
  EXPECT_NEAR(c.g, 2.5f, 1e-5f);
  EXPECT_NEAR(c.b, 0.5f * 2.6f, 1e-5f);
  EXPECT_GT(map.pdf(0.5f, 0.5f), 0);
}

TEST(EnvironmentMap, AMissingFileIsAnInputErrorNamingFileAndKey) {
  const std::string path = std::string(HELIX_TEST_OUTPUT_DIR) + "/no_such_map.exr";
  try {
    (void)EnvironmentMap::load(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.file, path);
    EXPECT_EQ(e.diagnostics()[0].where.key, "environment.map");
  }
  EXPECT_THROW((void)EnvironmentMap::from_texels(std::vector<Rgb>(5), 2, 2), InputError);
}

TEST(EnvironmentMap, AFileWhoseContentIsNotItsExtensionsFormatIsRefused) {
  // A valid image named .exr: OpenImageIO's open() would fall back to the PNG reader
  // (and its fallback readers take some corrupt files as huge images: a fuzz timeout).
  const std::string exr = write_exr("renamed_png.exr", std::vector<float>(2 * 2 * 3, 0.5f), 2, 2);
  ASSERT_FALSE(exr.empty());
  const std::string png = std::string(HELIX_TEST_OUTPUT_DIR) + "/renamed_png.png";
  std::filesystem::rename(write_exr("renamed_png_source.png", std::vector<float>(2 * 2 * 3, 0.5f), 2, 2), png);
  EXPECT_EQ(EnvironmentMap::load(png).width(), 2);
  std::filesystem::copy_file(png, exr, std::filesystem::copy_options::overwrite_existing);
  try {
    (void)EnvironmentMap::load(exr);
    FAIL() << "a PNG named .exr was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].where.file, exr);
    EXPECT_EQ(e.diagnostics()[0].where.key, "environment.map");
  }
}

// Blender's studio lights (Debian package `blender`), when installed; CI does not have
// them (the EXR test above covers loading there). HELIX_ENVIRONMENT_MAP names another
// map to time.
TEST(EnvironmentMap, LoadsBlenderStudioLights) {
  std::vector<std::string> files;
  if (const char* env = std::getenv("HELIX_ENVIRONMENT_MAP")) files.push_back(env);
  const std::filesystem::path dir = "/usr/share/blender/datafiles/studiolights/world";
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec))
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.path().extension() == ".exr") files.push_back(e.path().string());
  if (files.empty()) GTEST_SKIP() << dir << " is absent (Debian package blender not installed)";
  (void)RgbIlluminantTable::get();  // timed separately: built once per process
  for (const std::string& f : files) {
    const auto t0 = std::chrono::steady_clock::now();
    const EnvironmentMap map = EnvironmentMap::load(f);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %d x %d loaded in %.3f s, mean luminance %.3f\n", f.c_str(), map.width(), map.height(), s,
                map.average_luminance());
    EXPECT_GT(map.width(), 0);
    EXPECT_GT(map.average_luminance(), 0);
    // A few lookups round-trip through the uplift.
    for (float u : {0.1f, 0.45f, 0.8f}) {
      const Rgb ref = map.rgb(u, 0.4f), got = project_radiance(map, u, 0.4f);
      if (max_component(ref) > 0) {
        EXPECT_LT(max_abs_diff(got, ref) / max_component(ref), 5e-3f) << f << " " << u;
      }
    }
  }
}

}  // namespace
}  // namespace helix::render
