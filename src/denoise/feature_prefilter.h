#pragma once
// Feature prefiltering (as in NFOR): the albedo, normal and depth AOVs are averages
// of a few samples and carry noise of their own (depth of field, glossy edges, the wire
// silhouettes). Noisy features bias a regression toward the noise, so each feature is
// first smoothed by NL-means guided by itself and its variance, with the id guard.
#include "nlm_weights.h"
#include "planes.h"

namespace helix::denoise {

/// NL-means of `feature` with weights from itself and its (one-channel) variance.
Planes prefilter_feature(const Planes& feature, const Planes& variance, const IdKeys& ids, const NlmParams& params,
                         float bandwidth);

}  // namespace helix::denoise
