#include "sampling.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

SphericalRectangle::SphericalRectangle(const Vec3f& point, const Vec3f& corner, const Vec3f& ex, const Vec3f& ey,
                                       float len_x, float len_y)
    : o_(point), x_(ex), y_(ey), z_(cross(ex, ey)) {
  // Local frame at the point: the rectangle lies in the plane z = z0 < 0.
  const Vec3f d = corner - point;
  z0_ = dot(d, z_);
  if (z0_ > 0) {
    z_ = -z_;
    z0_ = -z0_;
  }
  x0_ = dot(d, x_);
  y0_ = dot(d, y_);
  x1_ = x0_ + len_x;
  y1_ = y0_ + len_y;
  if (!(std::abs(z0_) > 1e-6f * (std::abs(x0_) + std::abs(y0_) + len_x + len_y))) return;  // in the plane
  // Normals of the four great-circle edges, and the spherical quad's interior angles.
  const Vec3f n0 = normalize(Vec3f{0, z0_, -y0_});
  const Vec3f n1 = normalize(Vec3f{-z0_, 0, x1_});
  const Vec3f n2 = normalize(Vec3f{0, -z0_, y1_});
  const Vec3f n3 = normalize(Vec3f{z0_, 0, -x0_});
  const auto angle = [](const Vec3f& a, const Vec3f& b) { return std::acos(std::clamp(-dot(a, b), -1.0f, 1.0f)); };
  const float g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
  b0_ = n0.z;
  b1_ = n2.z;
  k_ = 2 * kPiF - g2 - g3;
  solid_angle_ = std::max(0.0f, g0 + g1 - k_);
}

Vec3f SphericalRectangle::sample(Sample2 u) const {
  // Invert the area as a function of the x coordinate (a 1D problem), then sample the
  // height uniformly in the sine of the elevation along that column.
  const float au = u.x * solid_angle_ + k_;
  const float fu = (std::cos(au) * b0_ - b1_) / std::sin(au);
  const float cu = std::clamp(std::copysign(1.0f, fu) / std::sqrt(fu * fu + b0_ * b0_), -1.0f, 1.0f);
  const float xu = std::clamp(-(cu * z0_) / std::sqrt(std::max(1e-30f, 1 - cu * cu)), x0_, x1_);
  const float dist2 = xu * xu + z0_ * z0_;
  const float h0 = y0_ / std::sqrt(dist2 + y0_ * y0_);
  const float h1 = y1_ / std::sqrt(dist2 + y1_ * y1_);
  const float hv = h0 + u.y * (h1 - h0), hv2 = hv * hv;
  const float yv = hv2 < 1 - 1e-6f ? hv * std::sqrt(dist2 / (1 - hv2)) : y1_;
  return o_ + x_ * xu + y_ * std::clamp(yv, y0_, y1_) + z_ * z0_;
}

}  // namespace helix::render
