// `helix denoise` as a user runs it: exit codes, messages, outputs and determinism.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "helix/image/color_management.h"
#include "helix/image/image.h"
#include "synthetic.h"
#include "e2e_support.h"

namespace fs = std::filesystem;

namespace {

using helix::test::fresh_dir;
using helix::test::quote;
using helix::test::run_helix;
using Result = helix::test::RunResult;

fs::path write_render(const fs::path& dir, const std::string& name) {
  helix::denoise::test::Synthetic s;
  s.sigma = 0.3f;
  s.element = [](int x, int) { return x < 30 ? 0 : 1; };
  const fs::path path = dir / name;
  helix::image::ExrOptions exr;
  exr.pixel_type = helix::image::ExrPixelType::kFloat;
  helix::image::write_exr(helix::denoise::test::make_render(s), path, exr);
  return path;
}

TEST(DenoiseCli, HelpAndListing) {
  const Result help = run_helix("denoise --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--threads"), std::string::npos);
  EXPECT_NE(run_helix("--help").out.find("denoise"), std::string::npos);
}

TEST(DenoiseCli, DenoisesAnExrDeterministically) {
  const fs::path dir = fresh_dir("denoise_ok");
  const fs::path in = write_render(dir, "in.exr");
  const Result one = run_helix("denoise " + quote(in) + " -o " + quote(dir / "one.exr") + " --threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.out;
  const Result two = run_helix("denoise " + quote(in) + " -o " + quote(dir / "two.exr") + " --threads 2 -q");
  ASSERT_EQ(two.exit_code, 0) << two.out;
  EXPECT_TRUE(two.out.empty()) << two.out;
  const helix::image::Image a = helix::image::read_image(dir / "one.exr");
  const helix::image::Image b = helix::image::read_image(dir / "two.exr");
  for (const char* c : {"R", "G", "B", "A", "noisy.R", "noisy.G", "noisy.B", "noisy.A", "id.element", "half0.R"})
    EXPECT_TRUE(a.has_channel(c)) << c;
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
  // Denoised is closer to the truth (0.5) than the noisy beauty.
  double noisy = 0, denoised = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      noisy += std::pow(a.at(x, y, a.channel_index("noisy.G")) - 0.5, 2);
      denoised += std::pow(a.at(x, y, a.channel_index("G")) - 0.5, 2);
    }
  EXPECT_LT(denoised, noisy / 10);
}

TEST(DenoiseCli, TuningOptionsReachTheDenoiser) {
  const fs::path dir = fresh_dir("denoise_tuning");
  const fs::path in = write_render(dir, "in.exr");
  // Squared error against the truth (0.5) of green after denoising with these options.
  const auto error_with = [&](const std::string& options) {
    const Result run = run_helix("denoise -q " + quote(in) + " -o " + quote(dir / "out.exr") + " " + options);
    EXPECT_EQ(run.exit_code, 0) << options << ": " << run.out;
    const helix::image::Image out = helix::image::read_image(dir / "out.exr");
    double error = 0;
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) error += std::pow(out.at(x, y, out.channel_index("G")) - 0.5, 2);
    return error;
  };
  const double defaults = error_with("");
  EXPECT_EQ(error_with("--window-radius 5 --patch-radius 3 --bandwidths 0.5 0.7 --fit-stride 2"), defaults);
  // On a constant image every wider filter is closer to the truth, a narrower one further.
  EXPECT_LT(error_with("--window-radius 9 --bandwidths 2"), defaults);
  EXPECT_GT(error_with("--window-radius 1 --bandwidths 0.05"), defaults);
  for (const char* bad : {"--window-radius 0", "--bandwidths 0", "--fit-stride 9", "--patch-radius -1"}) {
    const Result run = run_helix("denoise " + quote(in) + " -o " + quote(dir / "bad.exr") + " " + bad);
    EXPECT_EQ(run.exit_code, 2) << bad << ": " << run.out;
    EXPECT_FALSE(fs::exists(dir / "bad.exr")) << bad;
  }
}

TEST(DenoiseCli, BadInputIsExitTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("denoise_bad");
  // An EXR without the half buffers.
  helix::denoise::test::Synthetic s;
  const helix::image::Image full = helix::denoise::test::make_render(s);
  helix::image::write_exr(helix::image::select_channels(full, {"R", "G", "B", "A", "albedo.R"}), dir / "plain.exr");
  const Result missing = run_helix("denoise " + quote(dir / "plain.exr") + " -o " + quote(dir / "out.exr"));
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
  EXPECT_NE(missing.out.find("plain.exr"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("half0.R"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("variance.albedo"), std::string::npos) << missing.out;

  // A PNG.
  const fs::path png = dir / "picture.png";
  helix::image::write_display_image(helix::image::select_channels(full, {"R", "G", "B"}), png);
  const Result write_png = run_helix("denoise " + quote(png) + " -o " + quote(dir / "out.exr"));
  EXPECT_EQ(write_png.exit_code, 2) << write_png.out;
  EXPECT_NE(write_png.out.find("picture.png"), std::string::npos) << write_png.out;

  // A missing file, no arguments, a wrong output format.
  EXPECT_EQ(run_helix("denoise " + quote(dir / "none.exr") + " -o " + quote(dir / "out.exr")).exit_code, 2);
  EXPECT_EQ(run_helix("denoise").exit_code, 2);
  const fs::path in = write_render(dir, "in.exr");
  const Result png_out = run_helix("denoise " + quote(in) + " -o " + quote(dir / "out.png"));
  EXPECT_EQ(png_out.exit_code, 2) << png_out.out;
  EXPECT_NE(png_out.out.find("--output"), std::string::npos) << png_out.out;
  EXPECT_EQ(run_helix("denoise " + quote(in) + " -o " + quote(dir / "out.exr") + " --threads 0").exit_code, 2);

  EXPECT_FALSE(fs::exists(dir / "out.exr"));
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);  // plain.exr, picture.png and in.exr: no temporary left behind
}

TEST(DenoiseCli, RenderWithDenoiseKeepsTheNoisyBeauty) {
  const fs::path dir = fresh_dir("render_denoise");
  const fs::path scene = fs::path(HELIX_SOURCE_DIR) / "tests/cli/scenes/strand.toml";
  const std::string size = " --spp 4 --width 48 --height 32 -q";
  const Result on = run_helix("render " + quote(scene) + " -o " + quote(dir / "on") + size + " --denoise");
  ASSERT_EQ(on.exit_code, 0) << on.out;
  const helix::image::Image denoised = helix::image::read_image(dir / "on.exr");
  EXPECT_TRUE(denoised.has_channel("noisy.R"));
  EXPECT_EQ(denoised.metadata.count("helix:denoiser"), 1u);
  EXPECT_TRUE(fs::exists(dir / "on.png"));

  const Result off = run_helix("render " + quote(scene) + " -o " + quote(dir / "off.exr") + size + " --no-denoise");
  ASSERT_EQ(off.exit_code, 0) << off.out;
  EXPECT_FALSE(helix::image::read_image(dir / "off.exr").has_channel("noisy.R"));
}

}  // namespace
