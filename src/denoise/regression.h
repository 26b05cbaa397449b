#pragma once
// Weighted first-order regression (the core of NFOR). For every pixel p the colour of the
// pixels q of its window is fitted, by weighted least squares, as an affine function of
// their (prefiltered) features:
//
//   y(q) ~ beta_0(p) + sum_j beta_j(p) (f_j(q) - f_j(p)),   weights w(p, q) from NL-means
//
// The weights are "nonlinear" NL-means weights computed on the *other* half buffer
// (cross-filtering: the weights do not see the noise they average). With the
// collaborative reconstruction, every window's fit predicts all pixels it covers and a
// pixel's result is the w-weighted mean of those predictions; without it the result is
// beta_0(p). The normal equations are Jacobi-scaled, a relative ridge term keeps them
// regular, and features that do not vary in a window are left out of its fit.
#include <vector>

#include "nlm_weights.h"
#include "planes.h"

namespace helix::denoise {

struct RegressionParams {
  NlmParams window;
  std::vector<float> bandwidths = {0.5f, 0.7f};  // one result per NL-means bandwidth k
  float ridge = 1e-3f;
  bool collaborative = true;
  /// Collaborative only: windows are fitted at every stride-th pixel in x and y, and a
  /// pixel no such window covers (with its ids) gets its own.
  int stride = 2;
  bool leverage = true;  // compute Filtered::leverage (for selection); else it is 0
};

/// A filtered half: its colour and, per pixel, the leverage d out(p) / d target(p) (the
/// hat matrix's diagonal), which selection.cpp needs for its error estimate. Given the
/// weights and features, the filter is linear in the target.
struct Filtered {
  Planes colour;    // 3 channels
  Planes leverage;  // 1 channel (the same for the 3 colour channels)
};

/// The regression of `target` (3 channels) on `features` (at most 8), with weights from
/// `guide` (3 channels) and `guide_variance`: one result per bandwidth.
std::vector<Filtered> regress(const Planes& target, const Planes& features, const Planes& guide,
                              const Planes& guide_variance, const IdKeys& ids, const RegressionParams& params);

}  // namespace helix::denoise
