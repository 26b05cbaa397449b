#pragma once
// exp(x) for x <= 0, branch-free so that loops over it vectorise: x = (n + f) ln 2 with
// integer n and f in [0, 1), 2^f by its Taylor series to degree 6 (relative error below
// 2e-5), 2^n written into the exponent bits. Below e^-80 it returns exactly 0.
#include <algorithm>
#include <bit>
#include <cstdint>

namespace helix::denoise {

inline float exp_nonpositive(float x) {
  const float keep = x > -80.0f ? 1.0f : 0.0f;
  x = std::min(std::max(x, -80.0f), 0.0f);
  const float t = x * 1.44269504f;                      // x / ln 2, in [-115.5, 0]
  const std::int32_t truncated = static_cast<std::int32_t>(t);  // toward zero
  const std::int32_t n = truncated - static_cast<std::int32_t>(static_cast<float>(truncated) > t);  // floor
  const float f = (t - static_cast<float>(n)) * 0.69314718f;      // in [0, ln 2)
  const float p =
      1.0f + f * (1.0f + f * (0.5f + f * (1.0f / 6 + f * (1.0f / 24 + f * (1.0f / 120 + f * (1.0f / 720))))));
  const float scale = std::bit_cast<float>(static_cast<std::uint32_t>(n + 127) << 23);
  return keep * (p * scale);
}

}  // namespace helix::denoise
