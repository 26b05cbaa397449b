#pragma once
// Fireflies: rare paths of very high contribution that land in one half buffer. NL-means
// weights computed on the other half see nothing unusual there, so a regression would
// spread such a value over its whole window; NFOR's cross-filtering needs the outliers
// handled first. A value of one half is an outlier when its luminance exceeds
// `factor` times the larger of
//   - the other half at the same pixel (a true highlight shows in both halves), and
//   - the second largest luminance of both halves over the 3x3 neighbours (robust to a
//     second firefly nearby);
// it is then scaled down to that bound (its colour kept), and the pixel's variance, which
// the firefly inflated, is replaced by the median variance of its neighbours.
#include <cstddef>

#include "planes.h"

namespace helix::denoise {

/// Repairs both halves in place; returns how many half-buffer pixels were outliers.
std::size_t repair_fireflies(Planes (&half)[2], Planes& half_variance, float factor);

}  // namespace helix::denoise
