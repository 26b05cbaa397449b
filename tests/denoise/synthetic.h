#pragma once
// Synthetic Helix renders for the denoiser tests: a known true image, two independent
// noisy half buffers, their variance, and the feature and id AOVs.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>

#include "helix/core/rng.h"
#include "helix/image/image.h"

namespace helix::denoise::test {

using Rgb = std::array<float, 3>;

struct Synthetic {
  int width = 64, height = 64;
  std::function<Rgb(int, int)> colour = [](int, int) { return Rgb{0.5f, 0.5f, 0.5f}; };  // the truth
  std::function<Rgb(int, int)> albedo = [](int, int) { return Rgb{0.8f, 0.8f, 0.8f}; };
  std::function<int(int, int)> element = [](int, int) { return 0; };
  std::function<int(int, int)> material = [](int, int) { return 0; };
  float sigma = 0.1f;  // standard deviation of each half buffer's value, relative to the colour
  std::uint64_t seed = 1;
};

inline const std::vector<std::string>& synthetic_channels() {
  static const std::vector<std::string> channels = {
      "R", "G", "B", "A", "half0.R", "half0.G", "half0.B", "half1.R", "half1.G", "half1.B",
      "variance.R", "variance.G", "variance.B", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z",
      "variance.albedo", "variance.N", "variance.Z", "id.element", "id.layer", "id.material", "sample_count"};
  return channels;
}

class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  float next() {
    const double u1 = 1.0 - rng_.next_double(), u2 = rng_.next_double();
    return static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
  }

 private:
  Pcg32 rng_;
};

/// A render of `s`: half_h = colour * (1 + sigma * N(0, 1)), independent per half and
/// channel; beauty their mean, variance that of the mean.
inline image::Image make_render(const Synthetic& s) {
  image::Image img = image::Image::filled(s.width, s.height, synthetic_channels());
  Normal noise(s.seed);
  const auto set = [&](int x, int y, const char* name, float v) { img.at(x, y, img.channel_index(name)) = v; };
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const Rgb c = s.colour(x, y), a = s.albedo(x, y);
      const char* rgb[] = {"R", "G", "B"};
      const char* h0[] = {"half0.R", "half0.G", "half0.B"};
      const char* h1[] = {"half1.R", "half1.G", "half1.B"};
      const char* var[] = {"variance.R", "variance.G", "variance.B"};
      const char* alb[] = {"albedo.R", "albedo.G", "albedo.B"};
      for (int k = 0; k < 3; ++k) {
        const float sd = s.sigma * c[static_cast<std::size_t>(k)];
        const float v0 = c[static_cast<std::size_t>(k)] + sd * noise.next();
        const float v1 = c[static_cast<std::size_t>(k)] + sd * noise.next();
        set(x, y, h0[k], v0);
        set(x, y, h1[k], v1);
        set(x, y, rgb[k], 0.5f * (v0 + v1));
        set(x, y, var[k], 0.5f * sd * sd);
        set(x, y, alb[k], a[static_cast<std::size_t>(k)]);
      }
      set(x, y, "A", 1.0f);
      set(x, y, "N.Z", 1.0f);
      set(x, y, "Z", 100.0f);
      set(x, y, "id.element", static_cast<float>(s.element(x, y)));
      set(x, y, "id.material", static_cast<float>(s.material(x, y)));
      set(x, y, "sample_count", 32.0f);
    }
  }
  return img;
}

/// Sets a channel of a half buffer's pixel (and keeps the beauty the halves' mean).
inline void set_half(image::Image& img, int half, int x, int y, int channel, float value) {
  const char* names[2][3] = {{"half0.R", "half0.G", "half0.B"}, {"half1.R", "half1.G", "half1.B"}};
  const char* rgb[] = {"R", "G", "B"};
  img.at(x, y, img.channel_index(names[half][channel])) = value;
  img.at(x, y, img.channel_index(rgb[channel])) =
      0.5f * (img.at(x, y, img.channel_index(names[0][channel])) + img.at(x, y, img.channel_index(names[1][channel])));
}

}  // namespace helix::denoise::test
