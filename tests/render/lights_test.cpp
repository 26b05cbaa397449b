// Light sampling: chi-square tests of every light's sample() against its pdf(), the
// spherical-rectangle warp against the exact solid angle, the importance estimates
// used to choose lights, and the light sampler's distribution.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "area_light.h"
#include "distant_light.h"
#include "environment_light.h"
#include "helix/core/rng.h"
#include "helix/render/color.h"
#include "light_sampler.h"
#include "sampling_test_util.h"

namespace helix::render {
namespace {

LightSampleContext at(const Vec3f& p, const Vec3f& n = {0, 0, 0}) { return {p, n, true}; }

TEST(RenderLights, EnvironmentMapSamplingMatchesPdf) {
  // A map with a bright sun-like blob, a gradient and a black region.
  const int w = 32, h = 16;
  std::vector<Rgb> texels(std::size_t(w * h));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      float v = 0.1f + 0.9f * float(j) / h;
      if (i >= 5 && i <= 6 && j >= 3 && j <= 4) v = 40;
      if (i >= 20 && i < 26) v = 0;
      texels[std::size_t(j * w + i)] = {v, v * 0.8f, v * 0.5f};
    }
  EnvironmentDesc desc;
  desc.rotation_deg = 30;
  const EnvironmentLight env(texels, w, h, desc);
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.3f);
  const LightSampleContext ctx = at({0, 0, 0});
  direction_chi_square([&](Sample2 u) -> std::optional<Vec3f> {
        const auto s = env.sample(ctx, u, lambda);
        if (!s) return std::nullopt;
        EXPECT_NEAR(s->pdf, env.pdf(ctx, s->wi), 1e-3f * s->pdf);
        return s->wi;
      },
      [&](Vec3f d) { return env.pdf(ctx, d); }, {0, 0, 1}, -1, 400000, 24);
}

TEST(RenderLights, EnvironmentUvMappingRoundTrips) {
  EnvironmentDesc desc;
  desc.rotation_deg = 75;
  const EnvironmentLight env(std::vector<Rgb>(8, Rgb{1, 1, 1}), 4, 2, desc);
  for (float u : {0.1f, 0.4f, 0.9f})
    for (float v : {0.2f, 0.5f, 0.8f}) {
      float u2, v2;
      env.uv_from_direction(env.direction_from_uv(u, v), &u2, &v2);
      EXPECT_NEAR(u, u2, 1e-5f);
      EXPECT_NEAR(v, v2, 1e-5f);
    }
}

TEST(RenderLights, UniformEnvironmentSamplingMatchesPdf) {
  EnvironmentDesc desc;
  const EnvironmentLight env(desc);
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
  const LightSampleContext anywhere = at({0, 0, 0});
  direction_chi_square([&](Sample2 u) -> std::optional<Vec3f> { return env.sample(anywhere, u, lambda)->wi; },
                       [&](Vec3f d) { return env.pdf(anywhere, d); }, {0, 0, 1}, -1, 200000);
  // From a reflecting surface: cosine-distributed about its normal, nothing below it.
  const Vec3f n = normalize(Vec3f(0.3f, -0.2f, 1));
  const LightSampleContext surface = at({0, 0, 0}, n);
  direction_chi_square([&](Sample2 u) -> std::optional<Vec3f> {
        const auto s = env.sample(surface, u, lambda);
        if (!s) return std::nullopt;
        EXPECT_NEAR(s->pdf, env.pdf(surface, s->wi), 1e-4f);
        return s->wi;
      },
      [&](Vec3f d) { return env.pdf(surface, d); }, n, 0, 200000);
  EXPECT_EQ(env.pdf(surface, -n), 0.0f);
}

// Solid angle of a rectangle seen from p by brute-force quadrature of cos / r^2 dA.
double solid_angle_by_quadrature(const Vec3d& p, const Vec3d& corner, const Vec3d& ex, const Vec3d& ey, double lx,
                                 double ly) {
  const int n = 800;
  const Vec3d z = cross(ex, ey);
  double s = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3d q = corner + ex * (lx * (i + 0.5) / n) + ey * (ly * (j + 0.5) / n);
      const Vec3d d = q - p;
      const double r2 = length_squared(d);
      s += std::abs(dot(d, z)) / (r2 * std::sqrt(r2));
    }
  return s * lx * ly / (double(n) * n);
}

TEST(RenderLights, SphericalRectangleSolidAngleAndWarpAreExact) {
  const Vec3d corner{-3, 1, 5}, ex = normalize(Vec3d{1, 0.2, 0}), ey = normalize(cross(Vec3d{0, 0, 1}, ex));
  // Close up (solid angle near 2 pi) down to small (0.002 sr, just above the area-sampled).
  for (const Vec3d p : {Vec3d{0, 0, 0}, Vec3d{4, -2, 1}, Vec3d{-1, 3, 9}, Vec3d{0, 0, 4.9}, Vec3d{40, -30, 130}}) {
    const SphericalRectangle r(Vec3f(p), Vec3f(corner), Vec3f(ex), Vec3f(ey), 6, 2.5f);
    const double exact = solid_angle_by_quadrature(p, corner, ex, ey, 6, 2.5);
    EXPECT_NEAR(r.solid_angle(), exact, 2e-4 * exact + 2e-6) << "from " << p.x << " " << p.y << " " << p.z;
    // Samples land on the rectangle, to float precision of the coordinates (~10).
    Pcg32 rng(3);
    for (int i = 0; i < 200; ++i) {
      const Vec3d q = Vec3d(r.sample({rng.next_float(), rng.next_float()})) - corner;
      EXPECT_NEAR(dot(q, cross(ex, ey)), 0, 2e-5);
      EXPECT_GE(dot(q, ex), -2e-5);
      EXPECT_LE(dot(q, ex), 6 + 2e-5);
      EXPECT_GE(dot(q, ey), -2e-5);
      EXPECT_LE(dot(q, ey), 2.5 + 2e-5);
    }
  }
}

TEST(RenderLights, AreaLightSamplingMatchesSolidAnglePdf) {
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
  for (auto shape : {AreaLightDesc::Shape::Rectangle, AreaLightDesc::Shape::Disk}) {
    AreaLightDesc desc;
    desc.shape = shape;
    desc.position = {10, 5, 30};
    desc.target = {0, 0, 0};
    desc.width = 40;
    desc.height = 15;
    std::unique_ptr<Light> light;
    if (shape == AreaLightDesc::Shape::Disk) light = std::make_unique<DiskLight>(desc, Rgb{1, 1, 1});
    else light = std::make_unique<RectLight>(desc, Rgb{1, 1, 1});
    for (const Vec3f p : {Vec3f{1, -2, 0}, Vec3f{12, 3, 25}}) {  // far, and close to the light
      const LightSampleContext ctx = at(p);
      const Vec3f axis = normalize(Vec3f(desc.position) - p);
      direction_chi_square([&](Sample2 u) -> std::optional<Vec3f> {
            const auto s = light->sample(ctx, u, lambda);
            if (!s) return std::nullopt;
            EXPECT_TRUE(light->intersect(p, s->wi, INFINITY));
            EXPECT_NEAR(s->pdf, light->pdf(ctx, s->wi), 2e-3f * s->pdf);
            return s->wi;
          },
          [&](Vec3f d) { return light->pdf(ctx, d); }, axis, p.z > 20 ? -1.0f : 0.6f, 200000, 24);
    }
  }
}

TEST(RenderLights, RectangleIsSampledUniformlyInSolidAngle) {
  // The point of spherical-rectangle sampling: a constant pdf of 1 / solid angle even
  // close to a large light, where area sampling's density varies by orders of magnitude.
  AreaLightDesc desc;
  desc.position = {0, 0, 10};
  desc.target = {0, 0, 0};
  desc.width = desc.height = 100;
  const RectLight light(desc, Rgb{1, 1, 1});
  const LightSampleContext ctx = at({20, 0, 0});
  const SphericalRectangle r({20, 0, 0}, {-50, -50, 10}, {1, 0, 0}, {0, 1, 0}, 100, 100);
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
  Pcg32 rng(8);
  for (int i = 0; i < 100; ++i) {
    const auto s = light.sample(ctx, {rng.next_float(), rng.next_float()}, lambda);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->pdf, 1 / r.solid_angle(), 1e-4 / r.solid_angle());
  }
}

TEST(RenderLights, OneSidedAreaLightIsDarkFromBehindAndSpreadLimitsIt) {
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5f);
  AreaLightDesc desc;
  desc.position = {0, 0, 10};
  desc.target = {0, 0, 0};
  const RectLight light(desc, {1, 1, 1});
  EXPECT_TRUE(light.sample(at({0, 0, 0}), {0.5f, 0.5f}, lambda));
  EXPECT_FALSE(light.sample(at({0, 0, 20}), {0.5f, 0.5f}, lambda));
  EXPECT_EQ(light.importance(at({0, 0, 20})), 0.0f);
  EXPECT_GT(light.importance(at({0, 0, 0})), 0.0f);
  desc.two_sided = true;
  EXPECT_TRUE(RectLight(desc, {1, 1, 1}).sample(at({0, 0, 20}), {0.5f, 0.5f}, lambda));
  desc.two_sided = false;
  desc.spread_deg = 20;
  const RectLight grid(desc, {1, 1, 1});
  EXPECT_TRUE(grid.sample(at({0, 0, 0}), {0.5f, 0.5f}, lambda));
  // From 300 mm aside every point of the 100 mm light is > 20 degrees off its normal;
  // from 30 mm aside only the part of the light within 20 degrees is ever sampled.
  Pcg32 rng(4);
  for (int i = 0; i < 100; ++i) {
    const Sample2 u{rng.next_float(), rng.next_float()};
    EXPECT_FALSE(grid.sample(at({300, 0, 0}), u, lambda));
    if (const auto s = grid.sample(at({30, 0, 0}), u, lambda)) {
      EXPECT_GE(dot(s->wi, Vec3f(0, 0, 1)), std::cos(float(radians(20.0))) - 1e-5f);
    }
  }
}

TEST(RenderLights, ImportanceIsZeroOnlyBelowTheSurface) {
  AreaLightDesc desc;
  desc.position = {0, 0, 10};
  desc.target = {0, 0, 0};
  desc.width = desc.height = 4;
  const RectLight light(desc, {1, 1, 1});
  // Facing the light, facing away, and edge-on with part of the light above the horizon.
  EXPECT_GT(light.importance(at({0, 0, 0}, {0, 0, 1})), 0.0f);
  EXPECT_EQ(light.importance(at({0, 0, 0}, {0, 0, -1})), 0.0f);
  EXPECT_GT(light.importance(at({0, 0, 9.5f}, {0, 0, -1})), 0.0f);
  // A transmitting surface sees the light from either side.
  EXPECT_GT(light.importance({{0, 0, 0}, {0, 0, -1}, false}), 0.0f);
  // Nearer is brighter, roughly by the inverse square.
  const float near = light.importance(at({0, 0, 5})), far = light.importance(at({0, 0, -10}));
  EXPECT_NEAR(near / far, 16.0f, 2.0f);
}

TEST(RenderLights, DistantConeSamplingAndIrradiance) {
  DistantLightDesc desc;
  desc.direction = {0, 1, 1};
  desc.angular_diameter_deg = 8;
  desc.irradiance = 3;
  const DistantLight light(desc);
  const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.5f);
  const Vec3f axis = normalize(Vec3f(0, 1, 1));
  const LightSampleContext ctx = at({0, 0, 0});
  direction_chi_square([&](Sample2 u) -> std::optional<Vec3f> { return light.sample(ctx, u, lambda)->wi; },
                       [&](Vec3f d) { return light.pdf(ctx, d); }, axis, std::cos(float(radians(4.0))), 100000);
  // Irradiance at normal incidence: integral of L cos over the cone = E (for D65 white,
  // to_rgb of L is the luminance scale, so check the radiance scale via the estimator).
  Pcg32 rng(1);
  double e = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const SampledWavelengths li = SampledWavelengths::sample_visible(rng.next_float());
    const auto s = light.sample(ctx, {rng.next_float(), rng.next_float()}, li);
    e += luminance(s->L, li) * dot(s->wi, axis) / s->pdf;
  }
  // White (D65) light of irradiance 3: luminance of the irradiance estimate is 3.
  EXPECT_NEAR(e / n / 3.0, 1.0, 0.03);
}

TEST(RenderLightSampler, ChoosesLightsInProportionToImportance) {
  LightSet lights;
  AreaLightDesc key;
  key.position = {0, 0, 10};
  key.target = {0, 0, 0};
  key.width = key.height = 4;
  lights.add(std::make_unique<RectLight>(key, Rgb{5, 5, 5}));
  AreaLightDesc back = key;
  back.position = {0, 0, -10};
  lights.add(std::make_unique<RectLight>(back, Rgb{5, 5, 5}));
  EnvironmentDesc sky;
  sky.color = {0.05f, 0.05f, 0.05f};
  lights.add(std::make_unique<EnvironmentLight>(sky));
  const LightSampler sampler(lights, {0, 0, 0});
  const LightDistribution d = sampler.distribution(at({0, 0, 0}, {0, 0, 1}));
  // The light below the surface is never chosen; the others in proportion to importance.
  EXPECT_EQ(d.pmf(1), 0.0f);
  EXPECT_NEAR(d.pmf(0) + d.pmf(2), 1.0f, 1e-6f);
  EXPECT_NEAR(d.pmf(0) / d.pmf(2), lights[0].importance(at({0, 0, 0}, {0, 0, 1})) /
                                       lights[2].importance(at({0, 0, 0}, {0, 0, 1})), 1e-3f);
  EXPECT_GT(d.pmf(0), d.pmf(2));
  std::vector<double> count(3, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const auto c = d.sample((i + 0.5f) / n);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->pmf, d.pmf(c->light));
    count[c->light] += 1;
  }
  for (std::uint32_t l = 0; l < 3; ++l) EXPECT_NEAR(count[l] / n, d.pmf(l), 1e-3);
}

}  // namespace
}  // namespace helix::render
