#include "feature_prefilter.h"

#include "tiles.h"

namespace helix::denoise {

Planes prefilter_feature(const Planes& feature, const Planes& variance, const IdKeys& ids, const NlmParams& params,
                         float bandwidth) {
  Planes out(feature.width, feature.height, feature.channels);
  const int r = params.window_radius;
  for_each_tile(feature.width, feature.height, [&](const Region& tile) {
    thread_local std::vector<std::vector<float>> all_weights;
    nlm_weights(feature, variance, ids, tile, params, {bandwidth}, all_weights);
    const std::vector<float>& weights = all_weights[0];
    const Planes local = extract(feature, tile.grown(r));
    const int w = tile.width(), lw = local.width;
    const std::size_t area = tile.area();
    std::vector<float> sum(area * static_cast<std::size_t>(feature.channels), 0.0f), total(area, 0.0f);
    int d = 0;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx, ++d) {
        for (int y = 0; y < tile.height(); ++y) {
          const float* __restrict wr = weights.data() + weight_index(tile, params, 0, y, d);
          float* __restrict tr = total.data() + static_cast<std::size_t>(y) * w;
          for (int x = 0; x < w; ++x) tr[x] += wr[x];
          for (int c = 0; c < feature.channels; ++c) {
            const float* __restrict q = local.plane(c) + static_cast<std::size_t>(y + r + dy) * lw + (r + dx);
            float* __restrict s = sum.data() + c * area + static_cast<std::size_t>(y) * w;
            for (int x = 0; x < w; ++x) s[x] += wr[x] * q[x];
          }
        }
      }
    }
    for (int c = 0; c < feature.channels; ++c) {
      for (int y = 0; y < tile.height(); ++y) {
        for (int x = 0; x < w; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * w + x;
          // total >= 1: the pixel's weight with itself.
          out.at(c, tile.x0 + x, tile.y0 + y) = sum[c * area + i] / total[i];
        }
      }
    }
  });
  return out;
}

}  // namespace helix::denoise
