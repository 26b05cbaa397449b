#pragma once
// Non-local means weights between a pixel p and every pixel q = p + d of its window,
// with the variance-aware patch distance of Rousselle, Knaus and Zwicker, "Robust
// Denoising using Feature and Color Information" / "Adaptive Rendering with Non-Local
// Means Filtering" (2012), which NFOR uses for its regression weights:
//
//   d2_c(p, q) = [(u_c(p) - u_c(q))^2 - (Var_c(p) + min(Var_c(p), Var_c(q)))]
//                / [eps + k^2 (Var_c(p) + Var_c(q))]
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
  float k = 0.5f;         // bandwidth: larger k blends more
};

inline int window_size(const NlmParams& p) { return (2 * p.window_radius + 1) * (2 * p.window_radius + 1); }

/// Weights for every pixel p of `region` (inside the image) and every offset d, laid out
/// as weights[d * region.area() + (y - y0) * region.width() + (x - x0)] with d running
/// over dy then dx from -r to r. `variance` has the guide's channel count or one channel
/// (used for all of them).
void nlm_weights(const Planes& guide, const Planes& variance, const IdKeys& ids, const Region& region,
                 const NlmParams& params, std::vector<float>& weights);

}  // namespace helix::denoise
