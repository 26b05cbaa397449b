// The NFOR pipeline: read, repair fireflies, prefilter features, cross-filter both halves
// by first-order regression for each bandwidth, select per pixel, write the image.
#include "helix/denoise/denoise.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "feature_prefilter.h"
#include "inputs.h"
#include "outliers.h"
#include "regression.h"
#include "selection.h"

namespace helix::denoise {
namespace {

/// Albedo (3), normal (3) and depth (1), prefiltered, as one 7-channel buffer.
Planes prefiltered_features(const DenoiseInputs& in, const DenoiseOptions& options) {
  // Features are far less noisy than colour: a small window and patch suffice.
  Planes features(in.width, in.height, 7);
  if (!options.prefilter_features) {
    int c = 0;
    for (const Planes* group : {&in.albedo, &in.normal, &in.depth})
      for (int k = 0; k < group->channels; ++k)
        std::copy(group->plane(k), group->plane(k) + group->plane_size(), features.plane(c++));
    return features;
  }
  const NlmParams params{std::min(3, options.window_radius), std::min(2, options.patch_radius)};
  constexpr float kBandwidth = 0.5f;
  const Planes albedo = prefilter_feature(in.albedo, in.albedo_variance, in.ids, params, kBandwidth);
  const Planes normal = prefilter_feature(in.normal, in.normal_variance, in.ids, params, kBandwidth);
  const Planes depth = prefilter_feature(in.depth, in.depth_variance, in.ids, params, kBandwidth);
  int c = 0;
  for (const Planes* group : {&albedo, &normal, &depth})
    for (int k = 0; k < group->channels; ++k)
      std::copy(group->plane(k), group->plane(k) + group->plane_size(), features.plane(c++));
  return features;
}

Planes run_pipeline(DenoiseInputs& in, const DenoiseOptions& options, DenoiseStats& stats) {
  if (options.repair_fireflies) stats.fireflies = repair_fireflies(in.half, in.half_variance, options.firefly_factor);
  const Planes features = prefiltered_features(in, options);
  RegressionParams params;
  params.window = {options.window_radius, options.patch_radius};
  params.bandwidths = options.bandwidths;
  params.ridge = options.ridge;
  params.collaborative = options.collaborative;
  params.stride = options.fit_stride;
  params.leverage = options.bandwidths.size() > 1;  // only selection needs it
  // Cross-filtering: each half is regressed with weights computed on the other.
  std::vector<Filtered> a = regress(in.half[0], features, in.half[1], in.half_variance, in.ids, params);
  std::vector<Filtered> b = regress(in.half[1], features, in.half[0], in.half_variance, in.ids, params);
  std::vector<Candidate> candidates;
  for (std::size_t k = 0; k < a.size(); ++k) candidates.push_back({std::move(a[k]), std::move(b[k])});
  return select_candidates(candidates, in.half, in.half_variance, in.ids);
}

/// The output image: the input with R G B denoised and the beauty kept as noisy.*.
image::Image assemble(const image::Image& input, const Planes& denoised) {
  image::Image out = input;
  const char* beauty[] = {"R", "G", "B", "A"};
  const char* noisy[] = {"noisy.R", "noisy.G", "noisy.B", "noisy.A"};
  std::vector<int> source(4, -1), target(4, -1);
  for (int i = 0; i < 4; ++i) {
    source[static_cast<std::size_t>(i)] = input.channel_index(beauty[i]);
    if (source[static_cast<std::size_t>(i)] < 0) continue;  // an image without alpha
    int t = input.channel_index(noisy[i]);
    if (t < 0) {
      out.channels.emplace_back(noisy[i]);
      t = static_cast<int>(out.channels.size()) - 1;
    }
    target[static_cast<std::size_t>(i)] = t;
  }
  const std::size_t n_in = input.channels.size(), n_out = out.channels.size();
  if (n_out != n_in) {
    out.pixels.assign(input.num_pixels() * n_out, 0.0f);
    for (std::size_t p = 0; p < input.num_pixels(); ++p)
      std::copy(input.pixels.begin() + static_cast<std::ptrdiff_t>(p * n_in),
                input.pixels.begin() + static_cast<std::ptrdiff_t>((p + 1) * n_in),
                out.pixels.begin() + static_cast<std::ptrdiff_t>(p * n_out));
  }
  for (std::size_t p = 0; p < input.num_pixels(); ++p) {
    for (int i = 0; i < 4; ++i) {
      const int s = source[static_cast<std::size_t>(i)];
      if (s < 0) continue;
      const float raw = input.pixels[p * n_in + static_cast<std::size_t>(s)];
      out.pixels[p * n_out + static_cast<std::size_t>(target[static_cast<std::size_t>(i)])] = raw;
      if (i < 3) {
        const float v = denoised.plane(i)[p];
        // A last guard: where the filter could not give a finite value, keep the input's.
        out.pixels[p * n_out + static_cast<std::size_t>(s)] = std::isfinite(v) ? v : (std::isfinite(raw) ? raw : 0.0f);
      }
    }
  }
  out.metadata["helix:denoiser"] = "nfor";
  return out;
}

}  // namespace

image::Image denoise(const image::Image& image, const DenoiseOptions& options, const std::string& source,
                     DenoiseStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  check_inputs(image, source);
  if (options.bandwidths.empty() || options.window_radius < 1 || options.patch_radius < 0)
    throw std::invalid_argument("denoise: needs a bandwidth, a window radius >= 1 and a patch radius >= 0");
  DenoiseStats local_stats;
  DenoiseInputs in = read_inputs(image, options.use_ids);
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  Planes denoised;
  arena.execute([&] { denoised = run_pipeline(in, options, local_stats); });
  image::Image out = assemble(image, denoised);
  local_stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stats) *stats = local_stats;
  return out;
}

}  // namespace helix::denoise
