// Whole renders of tiny scenes: determinism, robustness, furnace, crop, settings,
// backdrop modes, cancellation.
#include <algorithm>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

#include "helix/core/error.h"
#include "helix/render/render.h"
#include "render_test_scenes.h"

namespace helix::render {
namespace {

bool identical(const RenderOutput& a, const RenderOutput& b) {
  if (a.width != b.width || a.height != b.height || a.channels.size() != b.channels.size()) return false;
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    if (a.channels[c].name != b.channels[c].name) return false;
    if (std::memcmp(a.channels[c].data.data(), b.channels[c].data.data(), a.channels[c].data.size() * sizeof(float)))
      return false;
  }
  return true;
}

double channel_mean(const RenderOutput& o, const char* name) {
  const Channel* c = o.find(name);
  double s = 0;
  for (float v : c->data) s += v;
  return s / double(c->data.size());
}

TEST(RenderImage, OutputHasAllChannels) {
  const RenderOutput out = render(test::small_scene(16, 2));
  EXPECT_EQ(out.width, 16);
  EXPECT_EQ(out.height, 16);
  for (const char* name : {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z",
                           "id.element", "id.layer", "id.material", "sample_count", "variance.R", "variance.G",
                           "variance.B"}) {
    const Channel* c = out.find(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->data.size(), 256u);
  }
  EXPECT_EQ(out.interleaved({"R", "G", "B", "A"}).size(), 4u * 256u);
  EXPECT_THROW(out.interleaved({"nope"}), std::out_of_range);
  EXPECT_EQ(out.stats.samples, 2u * 256u);
  EXPECT_GT(out.stats.rays, out.stats.samples);
  EXPECT_GT(channel_mean(out, "R"), 0.01);
  // Something of the cable is seen: element ids of the wires and the core's material.
  bool saw_wire = false;
  for (float id : out.find("id.element")->data) saw_wire |= id >= 1 && id <= 6;
  EXPECT_TRUE(saw_wire);
}

TEST(RenderImage, DeterministicAcrossThreadCountsAndRuns) {
  SceneDescription s = test::small_scene(32, 4);
  s.settings.threads = 1;
  const RenderOutput one = render(s);
  s.settings.threads = 2;
  const RenderOutput two = render(s);
  EXPECT_TRUE(identical(one, two));
  const RenderOutput again = render(s);
  EXPECT_TRUE(identical(two, again));
  s.settings.seed = 99;
  const RenderOutput other = render(s);
  EXPECT_FALSE(identical(one, other));
}

TEST(RenderImage, CropRendersTheSamePixels) {
  SceneDescription s = test::small_scene(32, 2);
  const RenderOutput full = render(s);
  s.settings.crop = std::array<int, 4>{8, 4, 24, 20};
  const RenderOutput crop = render(s);
  ASSERT_EQ(crop.width, 16);
  ASSERT_EQ(crop.height, 16);
  EXPECT_EQ(crop.x0, 8);
  EXPECT_EQ(crop.y0, 4);
  EXPECT_EQ(crop.full_width, 32);
  for (const char* name : {"R", "G", "B", "Z"}) {
    const auto& a = full.find(name)->data;
    const auto& b = crop.find(name)->data;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        ASSERT_EQ(a[std::size_t((y + 4) * 32 + x + 8)], b[std::size_t(y * 16 + x)]) << name << " " << x << "," << y;
  }
  s.settings.crop = std::array<int, 4>{8, 4, 40, 20};
  EXPECT_THROW(render(s), InputError);
}

TEST(RenderImage, SettingsAreRespected) {
  SceneDescription s = test::small_scene(8, 3);
  s.settings.width = 12;
  const RenderOutput out = render(s);
  EXPECT_EQ(out.width, 12);
  EXPECT_EQ(out.height, 8);
  for (float n : out.find("sample_count")->data) EXPECT_EQ(n, 3.0f);
  // max_depth 1 = direct light only. Samples use the same dimensions for the first
  // bounce, so deeper paths only add light: luminance grows pixel by pixel.
  const auto lum = [](const RenderOutput& o, std::size_t i) {
    return 0.2126 * o.find("R")->data[i] + 0.7152 * o.find("G")->data[i] + 0.0722 * o.find("B")->data[i];
  };
  s.settings.max_depth = 1;
  const RenderOutput direct = render(s);
  s.settings.max_depth = 8;
  const RenderOutput deep = render(s);
  double sum_direct = 0, sum_deep = 0;
  for (std::size_t i = 0; i < 96; ++i) {
    EXPECT_GE(lum(deep, i), lum(direct, i) - 1e-5);
    sum_direct += lum(direct, i);
    sum_deep += lum(deep, i);
  }
  EXPECT_GT(sum_deep, sum_direct * 1.01);
  // Clamping bounds every sample's luminance.
  s.settings.clamp = 0.05f;
  const RenderOutput clamped = render(s);
  for (std::size_t i = 0; i < 96; ++i) EXPECT_LE(lum(clamped, i), 0.05 + 1e-4);
  s.settings.samples_per_pixel = 0;
  EXPECT_THROW(render(s), InputError);
}

TEST(RenderImage, AdaptiveSamplingStopsConvergedPixels) {
  SceneDescription s = test::small_scene(16, 64);
  s.settings.min_samples = 8;
  s.settings.noise_threshold = 0.05f;
  s.area_lights.clear();
  s.distant_lights.clear();  // smooth environment light only: many pixels converge early
  const RenderOutput out = render(s);
  const auto& n = out.find("sample_count")->data;
  float lo = 1e9f, hi = 0;
  for (float v : n) { lo = std::min(lo, v); hi = std::max(hi, v); }
  EXPECT_GE(lo, 8.0f);
  EXPECT_LE(hi, 64.0f);
  EXPECT_LT(lo, 64.0f);  // background pixels (constant env) stop at the minimum
  EXPECT_LT(out.stats.samples, 64u * 256u);
}

TEST(RenderImage, NoNanOrInfWithExtremeInputs) {
  SceneDescription s = test::small_scene(16, 4);
  s.area_lights[0].intensity = 1e30f;
  s.area_lights[0].width = 1e-9;
  AreaLightDesc degenerate;
  degenerate.position = {0, 0, 0};
  degenerate.target = {0, 0, 0};  // no direction
  degenerate.up = {0, 0, 0};
  degenerate.intensity = 1e20f;
  degenerate.spread_deg = 0;
  s.area_lights.push_back(degenerate);
  s.distant_lights[0].direction = {0, 0, 0};
  s.distant_lights[0].irradiance = 1e25f;
  s.distant_lights[0].angular_diameter_deg = 1e-7f;
  MaterialDesc mirror;
  mirror.model = MaterialModel::Conductor;
  mirror.perfect_mirror_fresnel = true;
  mirror.alpha_along = mirror.alpha_across = 0;
  mirror.eta = {{400, 700}, {1, 1}};
  mirror.k = {{400, 700}, {5, 5}};
  s.materials[1] = mirror;
  s.camera.orbit->elevation_deg = 90;  // view direction parallel to up
  s.settings.max_depth = 50;
  s.settings.russian_roulette_depth = 100;
  const RenderOutput out = render(s);
  for (const Channel& c : out.channels)
    for (float v : c.data) ASSERT_TRUE(std::isfinite(v)) << c.name;
}

// One object of `material` in a uniform unit environment, seen from 10 units away.
SceneDescription furnace_scene(const MaterialDesc& material, const ShapeDesc& shape) {
  SceneDescription s;
  s.materials.push_back(material);
  PrototypeDesc p;
  p.shapes.push_back(shape);
  s.prototypes.push_back(p);
  s.instances.push_back({});
  s.camera.orbit = Orbit{0, 10, 0};
  s.environment = EnvironmentDesc{};
  s.settings.width = s.settings.height = 24;
  return s;
}

// Mean of (R + G + B) / 3 over the pixels whose (2 margin + 1)^2 neighbourhood sees
// material 0 only (a margin of 2 keeps the pixel filter's footprint off the sky).
double mean_on_object(const RenderOutput& out, int margin, int* count) {
  const auto& id = out.find("id.material")->data;
  const auto on_object = [&](int x, int y) {
    for (int j = y - margin; j <= y + margin; ++j)
      for (int i = x - margin; i <= x + margin; ++i)
        if (i < 0 || j < 0 || i >= out.width || j >= out.height || id[std::size_t(j * out.width + i)] != 0)
          return false;
    return true;
  };
  double sum = 0;
  *count = 0;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      if (!on_object(x, y)) continue;
      const std::size_t i = std::size_t(y * out.width + x);
      sum += (out.find("R")->data[i] + out.find("G")->data[i] + out.find("B")->data[i]) / 3;
      ++*count;
    }
  return *count > 0 ? sum / *count : 0;
}

// White furnace: a white Lambertian object in a uniform unit environment renders 1.
TEST(RenderImage, WhiteFurnace) {
  for (bool curve : {false, true}) {
    ShapeDesc shape;
    if (curve) shape.curve = test::straight_wire(-6, 6, 3);
    else shape.mesh = test::uv_sphere({0, 0, 0}, 5, 24, 48);
    SceneDescription s = furnace_scene(test::white_diffuse(), shape);
    s.settings.samples_per_pixel = s.settings.min_samples = 64;
    s.settings.max_depth = 64;
    s.settings.russian_roulette_depth = 3;
    int count = 0;
    const double mean = mean_on_object(render(s), 0, &count);
    ASSERT_GT(count, 50);
    EXPECT_NEAR(mean, 1.0, 0.02) << (curve ? "curve" : "mesh");
  }
}

// Grey furnace with Russian roulette from the first bounce: a convex grey object in a
// uniform unit environment renders its albedo whatever the survival probability, as
// long as the survivors are reweighted. Dark albedos put the throughput below the
// roulette's threshold, so paths are terminated (without the reweighting, the
// BSDF-sampled half of the light would be lost in part and the mean fall by ~30%).
TEST(RenderImage, GreyFurnaceWithRussianRouletteFromTheFirstBounce) {
  for (float albedo : {0.05f, 0.15f}) {
    MaterialDesc grey = test::white_diffuse();
    grey.base_color = {albedo, albedo, albedo};
    ShapeDesc sphere;
    sphere.mesh = test::uv_sphere({0, 0, 0}, 5, 24, 48);
    SceneDescription s = furnace_scene(grey, sphere);
    s.settings.samples_per_pixel = s.settings.min_samples = 256;
    s.settings.russian_roulette_depth = 1;
    int count = 0;
    const double mean = mean_on_object(render(s), 2, &count);
    ASSERT_GT(count, 50);
    EXPECT_NEAR(mean, albedo, 0.03 * albedo) << "albedo " << albedo;
  }
}

TEST(RenderImage, StudioBackdropModes) {
  SceneDescription s = test::small_scene(24, 8);
  s.area_lights.clear();
  s.distant_lights.clear();
  s.environment.reset();
  s.studio.enabled = true;
  s.camera.orbit->elevation_deg = 35;
  s.backdrop.material = 0;
  s.backdrop.mode = BackdropDesc::Mode::Visible;
  const RenderOutput visible = render(s);
  // Every pixel sees the cable or the cyclorama: opaque, and lit by the softboxes.
  EXPECT_NEAR(channel_mean(visible, "A"), 1.0, 1e-6);
  EXPECT_GT(channel_mean(visible, "G"), 0.05);

  s.backdrop.mode = BackdropDesc::Mode::Transparent;
  const RenderOutput transparent = render(s);
  const double coverage = channel_mean(transparent, "A");
  EXPECT_GT(coverage, 0.01);
  EXPECT_LT(coverage, 0.9);

  s.backdrop.mode = BackdropDesc::Mode::ShadowCatcher;
  const RenderOutput catcher = render(s);
  // The shadow catcher adds some opacity (the cable's shadow) on top of the coverage.
  EXPECT_GE(channel_mean(catcher, "A"), coverage);
  for (float a : catcher.find("A")->data) {
    ASSERT_GE(a, 0.0f);
    ASSERT_LE(a, 1.0f);
  }
}

TEST(RenderImage, CancelReturnsPartialImage) {
  SceneDescription s = test::small_scene(16, 1000);
  std::atomic<bool> cancel{true};
  RenderCallbacks cb;
  cb.cancel = &cancel;
  int reports = 0;
  bool done = false;
  cb.progress = [&](const ProgressInfo& p) { ++reports; done |= p.done; };
  const RenderOutput out = render(s, cb);
  EXPECT_TRUE(out.stats.stopped_early);
  EXPECT_TRUE(out.stats.cancelled);
  EXPECT_LT(out.stats.samples, 1000u * 256u);
  EXPECT_TRUE(done);
  EXPECT_EQ(out.channels.size(), 27u);
}

TEST(RenderImage, TimeLimitStopsEarly) {
  SceneDescription s = test::small_scene(16, 100000);
  s.settings.time_limit_s = 0.2;
  const RenderOutput out = render(s);
  EXPECT_TRUE(out.stats.stopped_early);
  EXPECT_FALSE(out.stats.cancelled);
  EXPECT_LT(out.stats.time_s, 5.0);
}

// A time limit shorter than one pass over the image still gives every pixel a sample:
// the clock stopped the first round of 16 tile by tile and left the rest black.
TEST(RenderImage, TimeLimitNeverLeavesAPixelUnsampled) {
  SceneDescription s = test::small_scene(64, 100000);
  s.settings.time_limit_s = 1e-6;
  const RenderOutput out = render(s);
  EXPECT_TRUE(out.stats.stopped_early);
  const auto& counts = out.find("sample_count")->data;
  ASSERT_EQ(counts.size(), 64u * 64u);
  EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 1.0f);
  EXPECT_LT(out.stats.samples, 64u * 64u * 100u);  // it did stop soon after the first pass
}

/// The key a settings error names (the scene file's key, not an internal name).
std::string key_of_error(const SceneDescription& s) {
  try {
    render(s);
  } catch (const InputError& e) {
    return e.diagnostics().front().where.key;
  }
  return "no error";
}

TEST(RenderImage, SettingsErrorsNameTheSceneFileKeys) {
  SceneDescription s = test::small_scene(8, 1);
  s.settings.width = 32769;  // the scene parser's limit, not 65536
  EXPECT_EQ(key_of_error(s), "output.width");
  s = test::small_scene(8, 1);
  s.settings.height = 0;
  EXPECT_EQ(key_of_error(s), "output.height");
  s = test::small_scene(8, 1);
  s.settings.crop = std::array<int, 4>{4, 4, 2, 6};
  EXPECT_EQ(key_of_error(s), "output.crop");
  s = test::small_scene(8, 1);
  s.settings.samples_per_pixel = 0;
  EXPECT_EQ(key_of_error(s), "render.spp");
  s = test::small_scene(8, 4);
  s.settings.sample_range = std::array<int, 2>{2, 9};
  EXPECT_EQ(key_of_error(s), "--samples");
}

TEST(RenderImage, MissingEnvironmentMapIsInputError) {
  SceneDescription s = test::small_scene(8, 1);
  s.environment->map_path = "/nonexistent/sky.exr";
  EXPECT_THROW(render(s), InputError);
}

TEST(RenderImage, OrthographicAndThinLensRender) {
  SceneDescription s = test::small_scene(16, 4);
  s.camera.projection = CameraDesc::Projection::Orthographic;
  const RenderOutput ortho = render(s);
  EXPECT_GT(channel_mean(ortho, "G"), 0.01);
  s.camera.projection = CameraDesc::Projection::Perspective;
  s.camera.f_stop = 2.8;
  s.camera.focal_length_mm = 50;
  const RenderOutput lens = render(s);
  EXPECT_GT(channel_mean(lens, "G"), 0.01);
}

}  // namespace
}  // namespace helix::render

namespace helix::render {
namespace {

// An HDR lat-long map read through OpenImageIO (PFM: the simplest float format to
// write by hand) and seen directly by the camera: the image reproduces its colour.
TEST(RenderImage, EnvironmentMapIsReadAndSeen) {
  const std::string path = std::string(HELIX_TEST_OUTPUT_DIR) + "/render_env_test.pfm";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const int w = 8, h = 4;
    std::fprintf(f, "PF\n%d %d\n-1.0\n", w, h);
    for (int i = 0; i < w * h; ++i) {
      const float px[3] = {0.25f, 0.5f, 1.0f};
      std::fwrite(px, sizeof(float), 3, f);
    }
    std::fclose(f);
  }
  SceneDescription s = test::small_scene(8, 32);
  s.instances.clear();
  s.area_lights.clear();
  s.distant_lights.clear();
  s.environment->map_path = path;
  s.environment->color = {1, 1, 1};
  s.environment->intensity = 2;
  const RenderOutput out = render(s);
  EXPECT_NEAR(channel_mean(out, "R"), 0.5, 0.02);
  EXPECT_NEAR(channel_mean(out, "G"), 1.0, 0.03);
  EXPECT_NEAR(channel_mean(out, "B"), 2.0, 0.06);
  EXPECT_NEAR(channel_mean(out, "A"), 1.0, 1e-6);
}

}  // namespace
}  // namespace helix::render

namespace helix::render {
namespace {

// Direct light on a grey Lambertian plane, seen straight down by an orthographic
// camera: radiance = albedo * E / pi for each light type (the cone and the area light
// go through both NEE and BSDF sampling, combined by MIS).
TEST(RenderImage, DirectLightingMatchesAnalyticIrradiance) {
  SceneDescription base;
  MaterialDesc grey = test::white_diffuse();
  grey.base_color = {0.5f, 0.5f, 0.5f};
  base.materials.push_back(grey);
  geometry::TriangleMesh plane;
  plane.positions = {{-500, -500, 0}, {500, -500, 0}, {500, 500, 0}, {-500, 500, 0}};
  plane.normals.assign(4, Vec3f(0, 0, 1));
  plane.triangles = {{0, 1, 2}, {0, 2, 3}};
  PrototypeDesc p;
  p.shapes.push_back({plane, {}, 0});
  base.prototypes.push_back(p);
  base.instances.push_back({});
  base.placements.at(0).axis = {0, 0, 1};
  base.placements.at(0).up = {0, 1, 0};
  base.camera.projection = CameraDesc::Projection::Orthographic;
  base.camera.look_at = LookAt{{0, 0, 50}, {0, 0, 0}, {0, 1, 0}};
  base.camera.ortho_height = 0.5;
  base.settings.width = base.settings.height = 8;
  base.settings.samples_per_pixel = base.settings.min_samples = 128;
  base.settings.max_depth = 1;

  struct Case {
    const char* name;
    SceneDescription scene;
    double expected;
  };
  std::vector<Case> cases;
  {
    SceneDescription s = base;
    s.distant_lights.push_back({{0, 0, 1}, {1, 1, 1}, 2.0f, 0.0f});
    cases.push_back({"delta distant", s, 0.5 * 2 / kPi});
  }
  {
    SceneDescription s = base;
    s.distant_lights.push_back({{0, 0, 1}, {1, 1, 1}, 2.0f, 20.0f});
    cases.push_back({"cone distant", s, 0.5 * 2 / kPi});
  }
  {
    SceneDescription s = base;
    AreaLightDesc disk;
    disk.shape = AreaLightDesc::Shape::Disk;
    disk.position = {0, 0, 20};
    disk.target = {0, 0, 0};
    disk.width = 40;  // half-angle 45 degrees: E = pi L sin^2 = pi L / 2
    s.area_lights.push_back(disk);
    cases.push_back({"disk light", s, 0.5 * 0.5});
  }
  {
    SceneDescription s = base;
    s.environment = EnvironmentDesc{};  // uniform unit sky: E = pi over the upper hemisphere
    cases.push_back({"uniform environment", s, 0.5});
  }
  for (const Case& c : cases) {
    const RenderOutput out = render(c.scene);
    for (const char* ch : {"R", "G", "B"}) EXPECT_NEAR(channel_mean(out, ch) / c.expected, 1.0, 0.02) << c.name << " " << ch;
  }
}

}  // namespace
}  // namespace helix::render
