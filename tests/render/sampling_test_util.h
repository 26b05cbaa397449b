#pragma once
// Goodness-of-fit helpers for the sampling tests: a chi-square test of observed
// against expected counts, and of sampled directions against a solid-angle pdf.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "helix/core/frame.h"
#include "helix/core/math.h"
#include "helix/core/rng.h"
#include "sampling.h"

namespace helix::render {

// Chi-square goodness of fit; bins with expected count < 5 are pooled. Returns true
// when the fit is accepted at significance ~1e-4 (Wilson-Hilferty approximation).
inline ::testing::AssertionResult chi_square_ok(const std::vector<double>& observed, const std::vector<double>& expected) {
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  int dof = -1;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5) {
      pooled_obs += observed[i];
      pooled_exp += expected[i];
      continue;
    }
    chi2 += sqr(observed[i] - expected[i]) / expected[i];
    ++dof;
  }
  if (pooled_exp >= 5) {
    chi2 += sqr(pooled_obs - pooled_exp) / pooled_exp;
    ++dof;
  } else if (pooled_obs > 5 + 5 * pooled_exp) {
    return ::testing::AssertionFailure() << pooled_obs << " samples where the pdf expects " << pooled_exp;
  }
  if (dof < 1) return ::testing::AssertionFailure() << "too few bins";
  const double k = dof;
  const double z = (std::cbrt(chi2 / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
  if (z > 3.8) return ::testing::AssertionFailure() << "chi2 " << chi2 << " dof " << dof << " z " << z;
  return ::testing::AssertionSuccess() << "chi2 " << chi2 << " dof " << dof;
}

// Histogram of directions in (cos theta, phi) about `axis` vs the integral of pdf().
inline void direction_chi_square(const std::function<std::optional<Vec3f>(Sample2)>& sample,
                          const std::function<float(Vec3f)>& pdf, const Vec3f& axis, float cos_min, int n, int sub = 8) {
  const int nt = 16, np = 32;
  const Frame3f frame = Frame3f::from_normal(axis);
  std::vector<double> obs(nt * np, 0), expd(nt * np, 0);
  Pcg32 rng(11);
  int produced = 0;
  for (int i = 0; i < n; ++i) {
    const auto d = sample({rng.next_float(), rng.next_float()});
    if (!d) continue;
    ++produced;
    const Vec3f l = frame.to_local(*d);
    ASSERT_GE(l.z, cos_min - 1e-4f);
    const int it = std::min(nt - 1, std::max(0, int((l.z - cos_min) / (1 - cos_min) * nt)));
    float phi = std::atan2(l.y, l.x);
    if (phi < 0) phi += float(kTwoPi);
    const int ip = std::min(np - 1, int(phi / kTwoPi * np));
    obs[std::size_t(it * np + ip)] += 1;
  }
  double integral = 0;
  for (int it = 0; it < nt; ++it)
    for (int ip = 0; ip < np; ++ip) {
      double s = 0;
      for (int a = 0; a < sub; ++a)
        for (int b = 0; b < sub; ++b) {
          const double z = cos_min + (1 - cos_min) * (it + (a + 0.5) / sub) / nt;
          const double phi = kTwoPi * (ip + (b + 0.5) / sub) / np;
          const double r = std::sqrt(std::max(0.0, 1 - z * z));
          s += pdf(frame.to_world(Vec3f(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z))));
        }
      const double cell = (1 - cos_min) / nt * kTwoPi / np;  // solid angle of the cell
      expd[std::size_t(it * np + ip)] = s / (sub * sub) * cell * n;
      integral += s / (sub * sub) * cell;
    }
  EXPECT_NEAR(integral, double(produced) / n, 0.02) << "pdf integral vs sample yield";
  EXPECT_TRUE(chi_square_ok(obs, expd));
}

}  // namespace helix::render
