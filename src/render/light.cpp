#include "light.h"

#include <algorithm>
#include <cmath>

namespace helix::render {

float max_cosine_towards_sphere(const Vec3f& n, const Vec3f& w, float d, float radius) {
  if (!(d > radius)) return 1;  // inside the bound: every direction is possible
  const float cos_w = std::clamp(dot(n, w), -1.0f, 1.0f);
  const float sin_bound = radius / d, cos_bound = std::sqrt(std::max(0.0f, 1 - sin_bound * sin_bound));
  // cos(max(0, theta_w - theta_bound)) by the angle-difference formula.
  if (cos_w >= cos_bound) return 1;
  const float sin_w = std::sqrt(std::max(0.0f, 1 - cos_w * cos_w));
  return std::max(0.0f, cos_w * cos_bound + sin_w * sin_bound);
}

}  // namespace helix::render
