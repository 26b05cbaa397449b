#pragma once
// The uniform cubic B-spline: the basis Embree's round B-spline curves evaluate
// (RTC_GEOMETRY_TYPE_ROUND_BSPLINE_CURVE), its derivatives in the segment parameter u,
// and a segment of (x, y, z, r) control points evaluated with it. The one home for
// the curve fit (sweep.cpp) and the renderer (cut clipping, exact wire tangents).
//   b0 = (1-u)^3 / 6,  b1 = (3u^3 - 6u^2 + 4) / 6,  b2 = (-3u^3 + 3u^2 + 3u + 1) / 6,  b3 = u^3 / 6
// Segment i uses control points i..i+3; at a knot (u = 0) the weights are 1/6, 4/6,
// 1/6, which is what makes a curve through given knots a tridiagonal system.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "helix/core/vector.h"

namespace helix::geometry {

/// The four basis weights at u in [0, 1]; they sum to 1 (partition of unity).
template <class T>
constexpr std::array<T, 4> cubic_bspline_basis(T u) {
  const T v = 1 - u, u2 = u * u, u3 = u2 * u;
  return {v * v * v / 6, (3 * u3 - 6 * u2 + 4) / 6, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6, u3 / 6};
}

/// d/du of the basis weights (they sum to 0).
template <class T>
constexpr std::array<T, 4> cubic_bspline_basis_derivative(T u) {
  const T v = 1 - u, u2 = u * u;
  return {-v * v / 2, (3 * u2 - 4 * u) / 2, (-3 * u2 + 2 * u + 1) / 2, u2 / 2};
}

/// d^2/du^2 of the basis weights (they sum to 0; 1, -2, 1, 0 at a knot).
template <class T>
constexpr std::array<T, 4> cubic_bspline_basis_second_derivative(T u) {
  return {1 - u, 3 * u - 2, 1 - 3 * u, u};
}

/// A point of a round B-spline segment.
template <class T>
struct BSplinePoint {
  Vector3<T> position;
  T radius = 0;
  Vector3<T> derivative;  // d position / du
};

/// Segment `segment` (control points segment..segment+3, each x, y, z, r) at u in
/// [0, 1], computed in precision T (float, as Embree does, unless asked otherwise).
template <class T = float>
BSplinePoint<T> evaluate_bspline(const std::array<float, 4>* control_points, std::size_t segment,
                                 std::type_identity_t<T> u) {
  const std::array<T, 4> b = cubic_bspline_basis(u), d = cubic_bspline_basis_derivative(u);
  BSplinePoint<T> p;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::array<float, 4>& c = control_points[segment + i];
    const Vector3<T> x{static_cast<T>(c[0]), static_cast<T>(c[1]), static_cast<T>(c[2])};
    p.position += x * b[i];
    p.radius += static_cast<T>(c[3]) * b[i];
    p.derivative += x * d[i];
  }
  return p;
}

/// Chords per segment that keep a polyline through the curve at u = j / n within
/// `tolerance` of it: a chord over du deviates at most du^2 / 8 max|P''|, and P'' of a
/// segment is linear in u, so its largest magnitude is at an end, |P0 - 2P1 + P2| or
/// |P1 - 2P2 + P3|. One count for the whole curve (its largest), so that chord k is
/// segment k / n.
inline std::uint32_t bspline_chords_per_segment(const std::vector<std::array<float, 4>>& control_points,
                                                double tolerance) {
  double max_second = 0;
  for (std::size_t i = 0; i + 2 < control_points.size(); ++i) {
    const auto& a = control_points[i];
    const auto& b = control_points[i + 1];
    const auto& c = control_points[i + 2];
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = double(a[k]) - 2 * double(b[k]) + double(c[k]);
      s += d * d;
    }
    max_second = s > max_second ? s : max_second;
  }
  const double chords = tolerance > 0 ? std::ceil(std::sqrt(std::sqrt(max_second) / (8 * tolerance))) : 1;
  return chords < 1 ? 1u : chords > 64 ? 64u : static_cast<std::uint32_t>(chords);
}

/// Segments of a uniform cubic B-spline with these control points (count - 3).
inline std::uint32_t bspline_segment_count(const std::vector<std::array<float, 4>>& control_points) {
  return control_points.size() >= 4 ? static_cast<std::uint32_t>(control_points.size() - 3) : 0u;
}

}  // namespace helix::geometry
