// Golden-image regression tests, noise-aware (after Mitsuba 3's render tests).
//
// Each scene in scenes/ is rendered by the built `helix` at a low sample count with a
// seed different from the reference's, then compared with the stored reference (many
// more samples) using the variance AOVs both carry:
//  * per pixel: a z-test of the mean difference, Sidak-corrected over all pixels —
//    catches local breakage (a black wire, fireflies, a seam);
//  * per block of 8x8 pixels and over the whole image: the same z-test on the sums,
//    Sidak-corrected over the blocks — catches a small bias (wrong Fresnel, a missing
//    or 20% brighter light) that no single noisy pixel reveals.
// Both are image::noise_test, the test `helix compare` uses on renders with variance.
// A sampling change within noise passes both; the Bias tests below render deliberately
// wrong variants and require them to fail.
//
// HELIX_UPDATE_REFERENCES=1 re-renders the references and prints how each changed.
// A failure leaves new image, reference and a diff heat map in the build folder and
// names them in the message.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "helix/image/colormap.h"
#include "helix/image/color_management.h"
#include "helix/image/compare.h"
#include "helix/image/image.h"
#include "e2e_support.h"

namespace fs = std::filesystem;
using helix::image::Image;

namespace {

const fs::path kScenes = fs::path(HELIX_SOURCE_DIR) / "tests/regression/scenes";
const fs::path kReferences = fs::path(HELIX_SOURCE_DIR) / "tests/regression/references";
const fs::path kOut = fs::path(HELIX_TEST_OUTPUT_DIR) / "output";

constexpr int kReferenceSpp = 256;
constexpr int kTestSpp = 64;
constexpr const char* kReferenceSeed = "1";
/// The test renders' seed; HELIX_REGRESSION_SEED overrides it (to check that the
/// tests do not fail on the noise of other seeds).
const char* test_seed() {
  const char* v = std::getenv("HELIX_REGRESSION_SEED");
  return v != nullptr && *v != '\0' ? v : "2";
}
const std::vector<std::string> kRgb = {"R", "G", "B"};
const std::vector<std::string> kVariance = {"variance.R", "variance.G", "variance.B"};

bool updating() {
  const char* v = std::getenv("HELIX_UPDATE_REFERENCES");
  return v != nullptr && std::string(v) == "1";
}

int run(const std::string& args, std::string* output = nullptr) {
  const helix::test::RunResult result = helix::test::run_helix(args);
  if (output != nullptr) *output = result.out;
  return result.exit_code;
}

/// Renders scene `name` (+ extra --set arguments) with the given samples and seed to
/// `path` (float EXR with every AOV).
void render(const std::string& name, const fs::path& path, int spp, const char* seed, const std::string& extra = {}) {
  fs::create_directories(path.parent_path());
  std::string log;
  const int code = run("render --quiet '" + (kScenes / (name + ".toml")).string() + "' -o '" + path.string() +
                           "' --spp " + std::to_string(spp) + " --seed " + seed + " " + extra,
                       &log);
  ASSERT_EQ(code, 0) << "rendering " << name << " failed:\n" << log;
}

/// The noise-aware test (per pixel, 8x8 blocks and the whole image; image::noise_test)
/// of the RGB channels against their variance AOVs.
helix::image::NoiseTestResult compare(const Image& test, const Image& reference) {
  const Image a = helix::image::select_channels(test, kRgb), b = helix::image::select_channels(reference, kRgb);
  // The variance images are named like the images they describe.
  Image va = helix::image::select_channels(test, kVariance), vb = helix::image::select_channels(reference, kVariance);
  va.channels = vb.channels = kRgb;
  return helix::image::noise_test(a, va, b, vb);
}

/// Mean absolute difference of the RGB channels (for the update report).
double mean_abs_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return INFINITY;
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (const std::string& ch : kRgb)
        sum += std::abs(a.at(x, y, a.channel_index(ch)) - b.at(x, y, b.channel_index(ch)));
  return sum / (3.0 * a.width * a.height);
}

/// Writes the absolute-error heat map of the RGB mean next to the failing render.
fs::path write_diff(const Image& test, const Image& reference, const fs::path& path) {
  std::vector<float> error(test.num_pixels(), 0.f);
  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x) {
      float e = 0;
      for (const std::string& ch : kRgb)
        e += std::abs(test.at(x, y, test.channel_index(ch)) - reference.at(x, y, reference.channel_index(ch)));
      error[std::size_t(y) * test.width + x] = e / 3;
    }
  helix::image::write_display_referred(helix::image::heat_map(error, test.width, test.height, 4.0f), path);
  return path;
}

class Regression : public ::testing::TestWithParam<std::string> {};

TEST_P(Regression, MatchesReferenceWithinNoise) {
  const std::string name = GetParam();
  const fs::path reference_path = kReferences / (name + ".exr");

  if (updating()) {
    const fs::path fresh = kOut / "references" / (name + ".exr");
    render(name, fresh, kReferenceSpp, kReferenceSeed);
    // Keep only what the comparison needs: beauty and its variance (small files).
    Image full = helix::image::read_image(fresh);
    std::vector<std::string> keep = {"R", "G", "B", "A"};
    keep.insert(keep.end(), kVariance.begin(), kVariance.end());
    Image kept = helix::image::select_channels(full, keep);
    kept.metadata = full.metadata;
    if (fs::exists(reference_path)) {
      const Image old = helix::image::read_image(reference_path);
      std::printf("regression: %s: mean |new - old reference| = %.5f\n", name.c_str(), mean_abs_difference(kept, old));
    } else {
      std::printf("regression: %s: new reference\n", name.c_str());
    }
    helix::image::write_exr(kept, reference_path, {helix::image::ExrPixelType::kHalf, "zip"});
    return;
  }

  ASSERT_TRUE(fs::exists(reference_path)) << reference_path << " is missing: run `make update-references`";
  const fs::path test_path = kOut / (name + ".exr");
  render(name, test_path, kTestSpp, test_seed());
  const Image test = helix::image::read_image(test_path);
  const Image reference = helix::image::read_image(reference_path);
  ASSERT_EQ(test.width, reference.width);
  ASSERT_EQ(test.height, reference.height);

  const helix::image::NoiseTestResult v = compare(test, reference);
  if (!v.passed) {
    const fs::path diff = write_diff(test, reference, kOut / (name + ".diff.png"));
    ADD_FAILURE() << name << " differs from its reference beyond Monte Carlo noise: " << v.pass_fraction * 100
                  << "% of pixels pass (need 99%), " << v.block_pass_fraction * 100
                  << "% of blocks pass (8x8 and whole image; need 100%, worst p = " << v.min_block_p_value << ").\n  new:       " << test_path
                  << "\n  reference: " << reference_path << "\n  diff:      " << diff;
  }
}

std::vector<std::string> scene_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kScenes))
    if (entry.path().extension() == ".toml" && entry.path().stem() != "common") names.push_back(entry.path().stem());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(scenes, Regression, ::testing::ValuesIn(scene_names()),
                         [](const auto& info) { return info.param; });

// A deliberately wrong render must fail: otherwise the suite could not catch anything.
struct BiasCase {
  const char* name;
  const char* scene;
  const char* change;  // --set arguments that bias the image
};

class RegressionBias : public ::testing::TestWithParam<BiasCase> {};

TEST_P(RegressionBias, BiasedRenderFails) {
  if (updating()) GTEST_SKIP() << "references are being updated";
  const BiasCase& c = GetParam();
  const fs::path reference_path = kReferences / (std::string(c.scene) + ".exr");
  ASSERT_TRUE(fs::exists(reference_path));
  const fs::path test_path = kOut / "bias" / (std::string(c.name) + ".exr");
  render(c.scene, test_path, kTestSpp, test_seed(), c.change);
  const helix::image::NoiseTestResult v =
      compare(helix::image::read_image(test_path), helix::image::read_image(reference_path));
  std::printf("bias %s: %.4f of pixels pass, worst block p = %.3g\n", c.name, v.pass_fraction, v.min_block_p_value);
  EXPECT_FALSE(v.passed) << c.name << " (" << c.change << ") passed as if unbiased: " << v.pass_fraction
                           << " of pixels, " << v.block_pass_fraction << " of blocks";
}

INSTANTIATE_TEST_SUITE_P(
    scenes, RegressionBias,
    ::testing::Values(
        // Wrong Fresnel: brass optics where the reference has copper.
        BiasCase{"wrong_fresnel", "conductor_studio", "--set 'cable.layers.1.material=\"brass:drawn\"'"},
        // A softbox 20% too bright.
        BiasCase{"brighter_light", "plastic_tube_rect", "--set lights.0.intensity=4.8"},
        // The sun missing: only the dim environment is left.
        BiasCase{"missing_light", "keystone_distant_ortho", "--set lights.0.irradiance=0"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
