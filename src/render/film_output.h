#pragma once
// The film's pixels as the named channels of a RenderOutput (beauty, AOVs, half
// buffers and variances; see helix/render/render.h for their meaning and order).
#include <vector>

#include "film.h"
#include "helix/render/render.h"

namespace helix::render {

std::vector<Channel> film_channels(const std::vector<PixelState>& pixels, int width, int height);

}  // namespace helix::render
