// The uniform cubic B-spline basis (bspline.h): partition of unity, derivatives
// against central differences, the knot values that tie neighbouring segments
// together, and segment evaluation from float control points.
#include "helix/geometry/bspline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace helix::geometry {
namespace {

constexpr double kUs[] = {0.0, 0.05, 0.25, 1.0 / 3.0, 0.5, 0.71, 0.9, 1.0};

double sum(const std::array<double, 4>& w) { return w[0] + w[1] + w[2] + w[3]; }

TEST(BSplineBasis, IsAPartitionOfUnityOfNonNegativeWeights) {
  for (double u : kUs) {
    const auto b = cubic_bspline_basis(u);
    EXPECT_NEAR(sum(b), 1.0, 1e-15) << u;
    for (double w : b) EXPECT_GE(w, 0.0) << u;  // convex hull property
    EXPECT_NEAR(sum(cubic_bspline_basis_derivative(u)), 0.0, 1e-15) << u;
    EXPECT_NEAR(sum(cubic_bspline_basis_second_derivative(u)), 0.0, 1e-15) << u;
  }
  const auto f = cubic_bspline_basis(0.3f);
  EXPECT_NEAR(f[0] + f[1] + f[2] + f[3], 1.0f, 1e-6f);
}

TEST(BSplineBasis, DerivativesMatchCentralDifferences) {
  const double h = 1e-5;
  for (double u : {0.01, 0.2, 0.5, 0.64, 0.99}) {
    const auto b_plus = cubic_bspline_basis(u + h), b_minus = cubic_bspline_basis(u - h);
    const auto d = cubic_bspline_basis_derivative(u);
    const auto d_plus = cubic_bspline_basis_derivative(u + h), d_minus = cubic_bspline_basis_derivative(u - h);
    const auto dd = cubic_bspline_basis_second_derivative(u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(d[i], (b_plus[i] - b_minus[i]) / (2 * h), 1e-9) << "b" << i << "' at " << u;
      EXPECT_NEAR(dd[i], (d_plus[i] - d_minus[i]) / (2 * h), 1e-9) << "b" << i << "'' at " << u;
    }
  }
}

// The end of segment i is the start of segment i + 1 (weights shifted by one control
// point), in value, slope and curvature: the curve is C2.
TEST(BSplineBasis, EndpointValuesJoinSegmentsC2) {
  const auto b0 = cubic_bspline_basis(0.0), b1 = cubic_bspline_basis(1.0);
  EXPECT_DOUBLE_EQ(b0[0], 1.0 / 6);
  EXPECT_DOUBLE_EQ(b0[1], 4.0 / 6);
  EXPECT_DOUBLE_EQ(b0[2], 1.0 / 6);
  EXPECT_DOUBLE_EQ(b0[3], 0.0);
  const auto d0 = cubic_bspline_basis_derivative(0.0), d1 = cubic_bspline_basis_derivative(1.0);
  EXPECT_DOUBLE_EQ(d0[0], -0.5);
  EXPECT_DOUBLE_EQ(d0[1], 0.0);
  EXPECT_DOUBLE_EQ(d0[2], 0.5);
  EXPECT_DOUBLE_EQ(d0[3], 0.0);
  const auto s0 = cubic_bspline_basis_second_derivative(0.0), s1 = cubic_bspline_basis_second_derivative(1.0);
  EXPECT_EQ(s0, (std::array<double, 4>{1, -2, 1, 0}));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(b1[i + 1], b0[i]) << i;
    EXPECT_DOUBLE_EQ(d1[i + 1], d0[i]) << i;
    EXPECT_DOUBLE_EQ(s1[i + 1], s0[i]) << i;
  }
  EXPECT_DOUBLE_EQ(b1[0], 0.0);
  EXPECT_DOUBLE_EQ(d1[0], 0.0);
  EXPECT_DOUBLE_EQ(s1[0], 0.0);
}

// Control points on a line at equal spacing reproduce it with uniform speed (linear
// precision); the radius is blended with the same weights.
TEST(BSplineBasis, SegmentEvaluationReproducesAStraightLine) {
  std::vector<std::array<float, 4>> cps;
  for (int i = 0; i < 6; ++i) {
    const float k = static_cast<float>(i);
    cps.push_back({1.0f, 2.0f * k, 0.5f * k, 0.25f + 0.1f * k});
  }
  ASSERT_EQ(bspline_segment_count(cps), 3u);
  EXPECT_EQ(bspline_segment_count({cps.begin(), cps.begin() + 3}), 0u);
  for (std::size_t s = 0; s < 3; ++s) {
    for (double u : kUs) {
      const BSplinePoint<double> p = evaluate_bspline<double>(cps.data(), s, u);
      const double k = static_cast<double>(s) + 1 + u;  // the parameter of control point k
      EXPECT_NEAR(p.position.x, 1.0, 1e-12);
      EXPECT_NEAR(p.position.y, 2.0 * k, 1e-12);
      EXPECT_NEAR(p.position.z, 0.5 * k, 1e-12);
      EXPECT_NEAR(p.radius, 0.25 + 0.1 * k, 1e-7);
      EXPECT_NEAR(p.derivative.x, 0.0, 1e-12);
      EXPECT_NEAR(p.derivative.y, 2.0, 1e-12);
      EXPECT_NEAR(p.derivative.z, 0.5, 1e-12);
      const BSplinePoint<float> f = evaluate_bspline(cps.data(), s, static_cast<float>(u));
      EXPECT_NEAR(f.position.y, 2.0 * k, 1e-5);
    }
  }
}

/// Control points on a helix of radius 3 and pitch 10 (a wire of radius 0.5), 12 per turn.
std::vector<std::array<float, 4>> helix_control_points() {
  std::vector<std::array<float, 4>> cps;
  for (int i = 0; i < 40; ++i) {
    const double t = i * (2 * M_PI / 12);
    cps.push_back({float(3 * std::cos(t)), float(3 * std::sin(t)), float(10 * t / (2 * M_PI)), 0.5f});
  }
  return cps;
}

/// Largest distance from the curve (sampled densely) to the chord through its points at
/// u = j / chords of each segment.
double chord_deviation(const std::vector<std::array<float, 4>>& cps, std::uint32_t chords) {
  double worst = 0;
  for (std::size_t s = 0; s < bspline_segment_count(cps); ++s)
    for (std::uint32_t j = 0; j < chords; ++j) {
      const Vec3d a = evaluate_bspline<double>(cps.data(), s, double(j) / chords).position;
      const Vec3d b = evaluate_bspline<double>(cps.data(), s, double(j + 1) / chords).position;
      for (int k = 1; k < 16; ++k) {
        const Vec3d p = evaluate_bspline<double>(cps.data(), s, (j + k / 16.0) / chords).position;
        const Vec3d ab = b - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        worst = std::max(worst, length(p - (a + ab * t)));
      }
    }
  return worst;
}

TEST(BSplineChords, StayWithinTheToleranceAndScaleAsItsSquareRoot) {
  const auto cps = helix_control_points();
  for (double tolerance : {1e-2, 1e-3, 1e-4}) {
    const std::uint32_t chords = bspline_chords_per_segment(cps, tolerance);
    EXPECT_LE(chord_deviation(cps, chords), tolerance) << tolerance;
    // The bound is tight on a helix (its curvature is uniform): one chord fewer is out.
    if (chords > 1) {
      EXPECT_GT(chord_deviation(cps, chords - 1), 0.5 * tolerance) << tolerance;
    }
    // A quarter of the tolerance takes twice the chords (error ~ 1 / chords^2).
    const std::uint32_t finer = bspline_chords_per_segment(cps, tolerance / 4);
    EXPECT_GE(finer + 1, 2 * chords) << tolerance;
    EXPECT_LE(finer, 2 * chords) << tolerance;
  }
  // A straight wire needs one chord per segment.
  std::vector<std::array<float, 4>> straight;
  for (int i = 0; i < 6; ++i) straight.push_back({0, 0, float(i), 0.5f});
  EXPECT_EQ(bspline_chords_per_segment(straight, 1e-6), 1u);
}

}  // namespace
}  // namespace helix::geometry
