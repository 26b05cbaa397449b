#pragma once
// Non-local means weights between a pixel p and every pixel q = p + d of its window,
// with the variance-aware patch distance of Rousselle, Knaus and Zwicker, "Robust
// Denoising using Feature and Color Information" / "Adaptive Rendering with Non-Local
// Means Filtering" (2012), which NFOR uses for its regression weights:
//
//   d2_c(p, q) = [(u_c(p) - u_c(q))^2 - (Var_c(p) + min(Var_c(p), Var_c(q)))]
//                / [k^2 (eps + Var_c(p) + Var_c(q))]
//   D2(p, q)   = mean of d2_c over the channels c and over the patch pairs (p+o, q+o)
//   w(p, q)    = exp(-max(0, D2(p, q)))
//
// and the id guard: w(p, q) = 0 when p and q have different id keys (or q lies outside
// the image). w(p, p) = 1.
#include <vector>

#include "planes.h"

namespace helix::denoise {

struct NlmParams {
  int window_radius = 5;  // r: offsets d in [-r, r]^2
  int patch_radius = 3;   // f: patches of (2f+1)^2 pixels
};

inline int window_size(const NlmParams& p) { return (2 * p.window_radius + 1) * (2 * p.window_radius + 1); }

inline std::size_t weight_index(const Region& region, const NlmParams& p, int x, int y, int d) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(window_size(p)) + static_cast<std::size_t>(d)) *
             static_cast<std::size_t>(region.width()) +
         static_cast<std::size_t>(x);
}

/// Weights for every pixel p of `region` (inside the image) and every offset d, one set
/// per bandwidth k (larger k blends more), laid out row by row as
/// weights[i][weight_index(region, params, x - x0, y - y0, d)], with d running over dy
/// then dx from -r to r (a row's whole window is contiguous). The patch distance is computed once: D2 at bandwidth k
/// is D2 at k = 1 divided by k^2. `variance` has the guide's channel count or one
/// channel (used for all of them).
void nlm_weights(const Planes& guide, const Planes& variance, const IdKeys& ids, const Region& region,
                 const NlmParams& params, const std::vector<float>& bandwidths,
                 std::vector<std::vector<float>>& weights);

}  // namespace helix::denoise
