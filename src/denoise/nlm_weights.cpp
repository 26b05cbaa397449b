#include "nlm_weights.h"

#include <algorithm>

#include "fast_exp.h"

namespace helix::denoise {

HELIX_DENOISE_HOT void nlm_weights(const Planes& guide, const Planes& variance, const IdKeys& ids, const Region& region,
                 const NlmParams& params, const std::vector<float>& bandwidths,
                 std::vector<std::vector<float>>& weights) {
  const int r = params.window_radius, f = params.patch_radius;
  const int channels = guide.channels;
  const int w = region.width(), h = region.height();
  const std::size_t area = region.area();
  weights.resize(bandwidths.size());
  for (std::vector<float>& w_k : weights) w_k.resize(area * static_cast<std::size_t>(window_size(params)));
  if (area == 0) return;
  std::vector<float> scale;  // 1 / k^2 over the channels and the patch


  // Local copies with clamped coordinates, so that the inner loops need no bounds tests.
  const Region local = region.grown(r + f);
  thread_local Planes g, v;
  extract_into(guide, local, g);
  extract_into(variance, local, v);
  const int lw = local.width();

  // The patch-distance image covers region grown by f (the patch), then a box filter of
  // (2f+1)^2 takes it back to the region.
  const int pw = w + 2 * f, ph = h + 2 * f;
  thread_local std::vector<float> dist, rows, patch, mask;
  dist.resize(static_cast<std::size_t>(pw) * ph);
  rows.resize(static_cast<std::size_t>(w) * ph);
  patch.resize(static_cast<std::size_t>(w));
  mask.resize(static_cast<std::size_t>(w));
  constexpr float kEps = 1e-10f, kMaxTerm = 1e20f;
  const float norm = 1.0f / (static_cast<float>(channels) * static_cast<float>((2 * f + 1) * (2 * f + 1)));
  for (const float k : bandwidths) scale.push_back(norm / (k * k));

  int d = 0;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx, ++d) {
      // Pixels of the region whose q = p + d lies in the image, per row: [xa, xb).
      const int xa = std::max(0, -dx - region.x0), xb = std::min(w, guide.width - dx - region.x0);
      if (xa >= xb) {  // every q outside the image
        for (std::vector<float>& w_k : weights)
          for (int y = 0; y < h; ++y) std::fill_n(w_k.data() + weight_index(region, params, 0, y, d), w, 0.0f);
        continue;
      }

      std::fill(dist.begin(), dist.end(), 0.0f);
      for (int c = 0; c < channels; ++c) {
        const float* gc = g.plane(c);
        const float* vc = v.plane(v.channels == channels ? c : 0);
        for (int y = 0; y < ph; ++y) {
          // Local coordinates of p (offset r from the local origin) and of q = p + d.
          const std::size_t rp = static_cast<std::size_t>(y + r) * lw + r;
          const std::size_t rq = static_cast<std::size_t>(y + r + dy) * lw + (r + dx);
          const float* __restrict up = gc + rp;
          const float* __restrict uq = gc + rq;
          const float* __restrict vp = vc + rp;
          const float* __restrict vq = vc + rq;
          float* __restrict row = dist.data() + static_cast<std::size_t>(y) * pw;
          for (int x = 0; x < pw; ++x) {
            const float diff = up[x] - uq[x];
            const float num = diff * diff - (vp[x] + std::min(vp[x], vq[x]));
            const float den = kEps + (vp[x] + vq[x]);
            row[x] += std::min(num / den, kMaxTerm);
          }
        }
      }
      // Box filter: horizontal sums of 2f+1, then vertical (loops ordered to vectorise).
      for (int y = 0; y < ph; ++y) {
        const float* __restrict src = dist.data() + static_cast<std::size_t>(y) * pw;
        float* __restrict dst = rows.data() + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) dst[x] = src[x];
        for (int i = 1; i <= 2 * f; ++i)
          for (int x = 0; x < w; ++x) dst[x] += src[x + i];
      }
      for (int y = 0; y < h; ++y) {
        const int qy = region.y0 + y + dy;
        if (qy < 0 || qy >= guide.height) {
          for (std::vector<float>& w_k : weights) std::fill_n(w_k.data() + weight_index(region, params, 0, y, d), w, 0.0f);
          continue;
        }
        float* __restrict sum = patch.data();
        const float* __restrict first = rows.data() + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) sum[x] = first[x];
        for (int j = 1; j <= 2 * f; ++j) {
          const float* __restrict row = rows.data() + static_cast<std::size_t>(y + j) * w;
          for (int x = 0; x < w; ++x) sum[x] += row[x];
        }
        for (int x = 0; x < w; ++x) sum[x] = std::max(sum[x], 0.0f);
        // The id guard and the image border: mask 1 where q is in the image and has p's key.
        const std::size_t pi = static_cast<std::size_t>(region.y0 + y) * guide.width + region.x0;
        const std::size_t qi = static_cast<std::size_t>(qy) * guide.width + region.x0 + dx;
        float* __restrict keep = mask.data();
        std::fill(mask.begin(), mask.end(), 0.0f);
        for (int x = xa; x < xb; ++x) keep[x] = ids[pi + x] == ids[qi + x] ? 1.0f : 0.0f;
        for (std::size_t i = 0; i < bandwidths.size(); ++i) {
          float* __restrict o = weights[i].data() + weight_index(region, params, 0, y, d);
          const float sk = scale[i];
          for (int x = 0; x < w; ++x) o[x] = keep[x] * exp_nonpositive(-sum[x] * sk);
        }
      }
    }
  }
}

}  // namespace helix::denoise
