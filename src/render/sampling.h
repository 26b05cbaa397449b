#pragma once
// The warps and weights that several parts of the renderer share (as pbrt-v4's
// util/sampling.h): uniform samples in [0,1)^2 -> disks, hemispheres, spheres and
// spherical rectangles, and the multiple-importance-sampling weight.
#include <cmath>
#include <numbers>

#include "helix/core/vector.h"

namespace helix::render {

inline constexpr float kPiF = std::numbers::pi_v<float>;
inline constexpr float kInvPiF = std::numbers::inv_pi_v<float>;

struct Sample2 {
  float x = 0, y = 0;
};

/// Shirley & Chiu 1997, "A Low Distortion Map Between Disk and Square": [0,1)^2 -> unit
/// disk, area preserving (density 1/pi), strata kept compact.
inline Sample2 sample_concentric_disk(Sample2 u) {
  const float a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return {0, 0};
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (kPiF / 4) * (b / a);
  } else {
    r = b;
    phi = kPiF / 2 - (kPiF / 4) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

/// Cosine-weighted hemisphere about +z (Malley's method): density cos(theta) / pi.
inline Vec3f sample_cosine_hemisphere(Sample2 u) {
  const Sample2 d = sample_concentric_disk(u);
  return {d.x, d.y, std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y))};
}

/// Uniform direction on the unit sphere: density 1 / (4 pi).
inline Vec3f sample_uniform_sphere(Sample2 u) {
  const float z = 1 - 2 * u.x, r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPiF * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline constexpr float kUniformSpherePdf = 1 / (4 * kPiF);

/// Veach 1997, section 9.2.4: the power heuristic with beta = 2 for a sample drawn from
/// the strategy of density pdf_taken, combined with one of density pdf_other.
inline float power_heuristic(float pdf_taken, float pdf_other) {
  const float a = pdf_taken * pdf_taken, b = pdf_other * pdf_other;
  if (!(a > 0)) return 0;
  if (std::isinf(a)) return 1;
  return a / (a + b);
}

/// The rectangle {corner + a ex + b ey : 0 <= a <= len_x, 0 <= b <= len_y} seen from a
/// point, sampled uniformly in solid angle: J. Urena, M. Fajardo, A. King, "An
/// Area-Preserving Parametrization for Spherical Rectangles", EGSR 2013 (section 4 and
/// the algorithm in its figure 7). In single precision: the solid angle is a difference
/// of angles near 2 pi that keeps about 1e-6 sr absolute, so callers area-sample
/// rectangles smaller than kMinSolidAngle (where area sampling is uniform in solid angle
/// to within the light's extent over its distance anyway).
class SphericalRectangle {
 public:
  static constexpr float kMinSolidAngle = 1e-3f;
  /// ex, ey orthonormal; lengths > 0.
  SphericalRectangle(const Vec3f& point, const Vec3f& corner, const Vec3f& ex, const Vec3f& ey, float len_x,
                     float len_y);
  /// Solid angle subtended (0 when the point lies in the rectangle's plane).
  float solid_angle() const { return solid_angle_; }
  /// The point on the rectangle for u in [0,1)^2; the density in solid angle is
  /// 1 / solid_angle() everywhere on the rectangle.
  Vec3f sample(Sample2 u) const;

 private:
  Vec3f o_, x_, y_, z_;
  float x0_ = 0, y0_ = 0, z0_ = 0, x1_ = 0, y1_ = 0;
  float b0_ = 0, b1_ = 0, k_ = 0, solid_angle_ = 0;
};

}  // namespace helix::render
