#pragma once
// The channels of a Helix render that the denoiser reads, as planar buffers.
#include <string>

#include "helix/image/image.h"
#include "planes.h"

namespace helix::denoise {

struct DenoiseInputs {
  int width = 0, height = 0;
  Planes half[2];         // 3 channels each: the means of the even and odd samples
  Planes half_variance;   // 3 channels: variance of one half's mean (from their difference)
  Planes albedo, normal;  // 3 channels each
  Planes depth;           // 1 channel; where nothing was hit, the farthest hit depth
  Planes albedo_variance, normal_variance, depth_variance;  // 1 channel each
  IdKeys ids;             // element and material id packed (all equal without the guard)
};

/// Reads the contract channels (check_inputs first). Values that are not finite are read
/// as 0, so that nothing downstream sees NaN or Inf.
DenoiseInputs read_inputs(const image::Image& image, bool use_ids);

}  // namespace helix::denoise
