#pragma once
// exp(x) for x <= 0, branch-free so that loops over it vectorise: x = (n + f) ln 2 with
// integer n and f in [0, 1), 2^f by its Taylor series to degree 6 (relative error below
// 2e-5), 2^n written into the exponent bits. Results below 2^-125 are returned as about
// that (the weights it makes are then negligible, never NaN).
#include <bit>
#include <cstdint>

namespace helix::denoise {

inline float exp_nonpositive(float x) {
  x = x < -86.0f ? -86.0f : (x > 0.0f ? 0.0f : x);
  const float t = x * 1.44269504f;                   // x / ln 2, in [-124.1, 0]
  int n = static_cast<int>(t);                        // truncates toward zero
  n -= (static_cast<float>(n) > t) ? 1 : 0;           // floor
  const float f = (t - static_cast<float>(n)) * 0.69314718f;  // in [0, ln 2)
  const float p =
      1.0f + f * (1.0f + f * (0.5f + f * (1.0f / 6 + f * (1.0f / 24 + f * (1.0f / 120 + f * (1.0f / 720))))));
  const float scale = std::bit_cast<float>(static_cast<std::uint32_t>(n + 127) << 23);
  return p * scale;
}

}  // namespace helix::denoise
