#include "sampling.h"

#include <algorithm>
#include <cmath>

#include "helix/core/math.h"

namespace helix::render {

SphericalRectangle::SphericalRectangle(const Vec3d& point, const Vec3d& corner, const Vec3d& ex, const Vec3d& ey,
                                       double len_x, double len_y)
    : o_(point), x_(ex), y_(ey), z_(cross(ex, ey)) {
  // Local frame at the point: the rectangle lies in the plane z = z0 < 0.
  const Vec3d d = corner - point;
  z0_ = dot(d, z_);
  if (z0_ > 0) {
    z_ = -z_;
    z0_ = -z0_;
  }
  x0_ = dot(d, x_);
  y0_ = dot(d, y_);
  x1_ = x0_ + len_x;
  y1_ = y0_ + len_y;
  if (!(std::abs(z0_) > 1e-12 * (std::abs(x0_) + std::abs(y0_) + len_x + len_y))) return;  // in the plane
  // Normals of the four great-circle edges, and the spherical quad's interior angles.
  const Vec3d n0 = normalize(Vec3d{0, z0_, -y0_});
  const Vec3d n1 = normalize(Vec3d{-z0_, 0, x1_});
  const Vec3d n2 = normalize(Vec3d{0, -z0_, y1_});
  const Vec3d n3 = normalize(Vec3d{z0_, 0, -x0_});
  const auto angle = [](const Vec3d& a, const Vec3d& b) { return std::acos(std::clamp(-dot(a, b), -1.0, 1.0)); };
  const double g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
  b0_ = n0.z;
  b1_ = n2.z;
  k_ = kTwoPi - g2 - g3;
  solid_angle_ = std::max(0.0, g0 + g1 - k_);
}

Vec3d SphericalRectangle::sample(Sample2 u) const {
  // Invert the area as a function of the x coordinate (a 1D problem), then sample the
  // height uniformly in the sine of the elevation along that column.
  const double au = double(u.x) * solid_angle_ + k_;
  const double fu = (std::cos(au) * b0_ - b1_) / std::sin(au);
  double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + b0_ * b0_);
  cu = std::clamp(cu, -1.0, 1.0);
  double xu = -(cu * z0_) / std::sqrt(std::max(1e-300, 1 - cu * cu));
  xu = std::clamp(xu, x0_, x1_);
  const double dist = std::sqrt(xu * xu + z0_ * z0_);
  const double h0 = y0_ / std::sqrt(dist * dist + y0_ * y0_);
  const double h1 = y1_ / std::sqrt(dist * dist + y1_ * y1_);
  const double hv = h0 + double(u.y) * (h1 - h0), hv2 = hv * hv;
  const double yv = hv2 < 1 - 1e-12 ? hv * dist / std::sqrt(1 - hv2) : y1_;
  return o_ + x_ * xu + y_ * std::clamp(yv, y0_, y1_) + z_ * z0_;
}

}  // namespace helix::render
