#include "inputs.h"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <utility>

#include "helix/core/error.h"
#include "helix/denoise/denoise.h"

namespace helix::denoise {
namespace {

constexpr float kNoHitDepth = 1e9f;  // Z at or beyond this means nothing was hit (Helix writes 1e10)

const char* why(const std::string& channel) {
  if (channel == "R" || channel == "G" || channel == "B") return "the beauty";
  if (channel.starts_with("half")) return "the two half buffers (means of the even and odd samples)";
  if (channel.starts_with("variance.")) return "the variance AOVs";
  if (channel.starts_with("id.")) return "the element and material ids";
  return "the albedo, normal and depth AOVs";
}

// Magnitudes beyond these are not physical; bounding them keeps every sum and square in
// the filters finite (colour^2 and variance sums below 1e37, feature products below 1e17).
constexpr float kMaxColour = 1e18f, kMaxVariance = 1e36f, kMaxFeature = 1e8f;

float finite_or_zero(float v) { return std::isfinite(v) ? v : 0.0f; }

void bound(Planes& planes, float lo, float hi) {
  for (float& v : planes.data) v = std::clamp(v, lo, hi);
}

/// Copies the named channels of `image` into planes, non-finite values as 0.
Planes gather(const image::Image& image, std::initializer_list<const char*> names) {
  Planes out(image.width, image.height, static_cast<int>(names.size()));
  const std::size_t stride = image.channels.size();
  int c = 0;
  for (const char* name : names) {
    const std::size_t source = static_cast<std::size_t>(image.channel_index(name));
    float* plane = out.plane(c++);
    for (std::size_t p = 0; p < out.plane_size(); ++p) plane[p] = finite_or_zero(image.pixels[p * stride + source]);
  }
  return out;
}

std::uint32_t id_bits(float id) {
  // Ids are small integers stored as floats; -1 (none) and anything else map one to one.
  if (!std::isfinite(id)) return 0xFFFFFFFEu;
  const double rounded = std::nearbyint(static_cast<double>(id));
  if (rounded < -2147483648.0 || rounded > 2147483647.0) return 0xFFFFFFFDu;
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(rounded));
}

/// Sums of `v` over the (2r+1)^2 window of each pixel, clipped to the image.
std::vector<double> window_sums(const float* v, int width, int height, int r) {
  std::vector<double> rows(std::size_t(width) * height), out(rows.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int i = std::max(0, x - r); i <= std::min(width - 1, x + r); ++i) s += v[std::size_t(y) * width + i];
      rows[std::size_t(y) * width + x] = s;
    }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int j = std::max(0, y - r); j <= std::min(height - 1, y + r); ++j) s += rows[std::size_t(j) * width + x];
      out[std::size_t(y) * width + x] = s;
    }
  return out;
}

/// The variance of a half buffer's mean, on the scale the filters compare the halves'
/// differences with. variance.* is the pixel mean's, estimated from blocks of samples
/// that are Sobol nets (helix/render/film_sums.h); the even and odd halves are less
/// well stratified and negatively correlated. So the pixel's variance is scaled, over a
/// 5x5 window, to the halves' own squared difference / 2 (for independent halves, twice
/// the pixel mean's variance).
Planes half_buffer_variance(const Planes (&half)[2], const Planes& pixel_variance) {
  constexpr int kRadius = 2;
  const int w = pixel_variance.width, h = pixel_variance.height;
  Planes out(w, h, pixel_variance.channels);
  std::vector<float> spread(out.plane_size());
  for (int c = 0; c < out.channels; ++c) {
    const float *a = half[0].plane(c), *b = half[1].plane(c), *v = pixel_variance.plane(c);
    for (std::size_t p = 0; p < spread.size(); ++p) spread[p] = 0.5f * (a[p] - b[p]) * (a[p] - b[p]);
    const std::vector<double> sum_spread = window_sums(spread.data(), w, h, kRadius);
    const std::vector<double> sum_variance = window_sums(v, w, h, kRadius);
    for (std::size_t p = 0; p < spread.size(); ++p) {
      const double ratio = sum_variance[p] > 0 ? sum_spread[p] / sum_variance[p] : 0.0;
      out.plane(c)[p] = float(std::clamp(double(v[p]) * ratio, 0.0, double(kMaxVariance)));
    }
  }
  return out;
}

}  // namespace

const std::vector<std::string>& required_channels() {
  static const std::vector<std::string> channels = {
      "R", "G", "B", "half0.R", "half0.G", "half0.B", "half1.R", "half1.G", "half1.B",
      "variance.R", "variance.G", "variance.B", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z",
      "variance.albedo", "variance.N", "variance.Z", "id.element", "id.material"};
  return channels;
}

void check_inputs(const image::Image& image, const std::string& source) {
  std::vector<Diagnostic> problems;
  if (image.width <= 0 || image.height <= 0) {
    problems.push_back({{source, 0, 0, ""}, fmt::format("image is {}x{}; nothing to denoise", image.width,
                                                        image.height)});
  }
  // One diagnostic per kind of AOV, listing its missing channels.
  std::vector<std::pair<std::string, std::vector<std::string>>> missing;  // reason, channels
  for (const std::string& channel : required_channels()) {
    if (image.has_channel(channel)) continue;
    const std::string reason = why(channel);
    if (missing.empty() || missing.back().first != reason) missing.push_back({reason, {}});
    missing.back().second.push_back(channel);
  }
  for (const auto& [reason, channels] : missing) {
    std::string list;
    for (const std::string& c : channels) list += (list.empty() ? "" : ", ") + c;
    problems.push_back({{source, 0, 0, channels.front()},
                        fmt::format("missing channel{} {}: the denoiser needs {}; render with Helix to an EXR "
                                    "(a PNG or other display image cannot be denoised)",
                                    channels.size() > 1 ? "s" : "", list, reason)});
  }
  if (problems.empty()) {
    try {
      image.check_shape();
    } catch (const std::exception& e) {
      problems.push_back({{source, 0, 0, ""}, e.what()});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

DenoiseInputs read_inputs(const image::Image& image, bool use_ids) {
  DenoiseInputs in;
  in.width = image.width;
  in.height = image.height;
  in.half[0] = gather(image, {"half0.R", "half0.G", "half0.B"});
  in.half[1] = gather(image, {"half1.R", "half1.G", "half1.B"});
  for (Planes& half : in.half) bound(half, -kMaxColour, kMaxColour);
  Planes pixel_variance = gather(image, {"variance.R", "variance.G", "variance.B"});
  bound(pixel_variance, 0.0f, kMaxVariance);
  in.half_variance = half_buffer_variance(in.half, pixel_variance);
  in.albedo = gather(image, {"albedo.R", "albedo.G", "albedo.B"});
  in.normal = gather(image, {"N.X", "N.Y", "N.Z"});
  bound(in.albedo, -kMaxFeature, kMaxFeature);
  bound(in.normal, -kMaxFeature, kMaxFeature);
  in.albedo_variance = gather(image, {"variance.albedo"});
  in.normal_variance = gather(image, {"variance.N"});
  in.depth_variance = gather(image, {"variance.Z"});
  for (Planes* v : {&in.albedo_variance, &in.normal_variance, &in.depth_variance}) bound(*v, 0.0f, kMaxVariance);

  // Depth: pixels where nothing was hit get the farthest hit depth, so that the feature
  // stays on the scale of the scene (the id guard keeps them apart from hits anyway).
  in.depth = Planes(image.width, image.height, 1);
  const std::size_t stride = image.channels.size();
  const std::size_t z = static_cast<std::size_t>(image.channel_index("Z"));
  float farthest = 0.0f;
  for (std::size_t p = 0; p < in.depth.plane_size(); ++p) {
    const float v = image.pixels[p * stride + z];
    if (std::isfinite(v) && std::fabs(v) < kNoHitDepth) farthest = std::max(farthest, std::min(std::fabs(v), kMaxFeature));
  }
  for (std::size_t p = 0; p < in.depth.plane_size(); ++p) {
    const float v = image.pixels[p * stride + z];
    const bool hit = std::isfinite(v) && std::fabs(v) < kNoHitDepth;
    in.depth.data[p] = hit ? std::clamp(v, -kMaxFeature, kMaxFeature) : farthest;
    if (!hit) in.depth_variance.data[p] = 0.0f;
  }

  in.ids.assign(in.depth.plane_size(), 0);
  if (use_ids) {
    const std::size_t element = static_cast<std::size_t>(image.channel_index("id.element"));
    const std::size_t material = static_cast<std::size_t>(image.channel_index("id.material"));
    for (std::size_t p = 0; p < in.ids.size(); ++p) {
      in.ids[p] = (static_cast<std::uint64_t>(id_bits(image.pixels[p * stride + element])) << 32) |
                  id_bits(image.pixels[p * stride + material]);
    }
  }
  return in;
}

}  // namespace helix::denoise
