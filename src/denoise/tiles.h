#pragma once
// The image is processed in fixed square tiles, each written by one task: the result does
// not depend on how many threads run them or in which order.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "planes.h"

namespace helix::denoise {

inline constexpr int kTileSize = 96;

template <class F>
void for_each_tile(int width, int height, F&& body) {
  const int tx = (width + kTileSize - 1) / kTileSize, ty = (height + kTileSize - 1) / kTileSize;
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty, 1), [&](const tbb::blocked_range<int>& range) {
    for (int t = range.begin(); t != range.end(); ++t) {
      const int x0 = (t % tx) * kTileSize, y0 = (t / tx) * kTileSize;
      body(Region{x0, y0, std::min(x0 + kTileSize, width), std::min(y0 + kTileSize, height)});
    }
  });
}

}  // namespace helix::denoise
