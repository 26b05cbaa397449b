// `helix denoise IN.exr -o OUT.exr`: denoise a Helix render written earlier (or merged
// from parts) with NFOR; see helix/denoise/denoise.h for the channels it needs.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "app.h"
#include "command.h"
#include "helix/denoise/denoise.h"
#include "helix/image/file_kinds.h"
#include "helix/image/image.h"
#include "outputs.h"

namespace helix::cli {

Command add_denoise_command(CLI::App& root) {
  struct Options {
    std::filesystem::path input, output;
    int threads = 0;
    bool half = false;
    bool quiet = false;
    denoise::DenoiseOptions tuning;  // the library's defaults unless given
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "denoise", "Denoise a Helix EXR (needs the half-buffer, variance, feature and id AOVs)");
  app->add_option("input", options->input, "Helix render (.exr) with half0.*, half1.*, variance.*, albedo, N, Z, id.*")
      ->required();
  app->add_option("-o,--output", options->output,
                  "Output EXR: R G B = denoised, noisy.R/G/B/A = the input's beauty, other channels kept")
      ->required();
  app->add_option("--threads", options->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  app->add_flag("--half", options->half, "Write 16-bit half floats (default: 32-bit float)");
  app->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  denoise::DenoiseOptions& tuning = options->tuning;
  app->add_option("--window-radius", tuning.window_radius, "Regression window radius r: (2r+1)^2 pixels")
      ->check(CLI::Range(1, 15))
      ->capture_default_str();
  app->add_option("--patch-radius", tuning.patch_radius, "NL-means patch radius")
      ->check(CLI::Range(0, 7))
      ->capture_default_str();
  app->add_option("--bandwidths", tuning.bandwidths, "NL-means bandwidths of the candidate filters (chosen per pixel)")
      ->check(CLI::Range(0.01f, 100.0f))
      ->capture_default_str();
  app->add_option("--fit-stride", tuning.fit_stride, "Fit regression windows at every n-th pixel in x and y")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();

  return {app, [options] {
            if (!image::is_exr_file(options->output))
              throw option_error("--output", fmt::format("`{}` is not an .exr file: the denoised render keeps its "
                                                         "AOVs, which only EXR holds",
                                                         options->output.string()));
            if (const std::string reason = unwritable_reason(options->output); !reason.empty())
              throw option_error("--output", reason);  // found before denoising, not after
            const image::Image in = image::read_image(options->input);
            denoise::DenoiseOptions settings = options->tuning;
            settings.threads = options->threads;
            denoise::DenoiseStats stats;
            const image::Image out = denoise::denoise(in, settings, options->input.string(), &stats);
            if (!options->output.parent_path().empty()) std::filesystem::create_directories(options->output.parent_path());
            image::ExrOptions exr;
            exr.pixel_type = options->half ? image::ExrPixelType::kHalf : image::ExrPixelType::kFloat;
            image::write_exr(out, options->output, exr);
            if (!options->quiet)
              std::fprintf(stderr, "helix: wrote %s (%dx%d, %zu fireflies repaired, %.2f s)\n",
                           options->output.string().c_str(), out.width, out.height, stats.fireflies, stats.time_s);
            return kExitOk;
          }};
}

}  // namespace helix::cli
