#include "selection.h"

#include <limits>

#include "tiles.h"

namespace helix::denoise {
namespace {

constexpr int kErrorRadius = 3;

/// The per-pixel error estimate of one candidate, summed over the colour channels.
Planes error_estimate(const Candidate& candidate, const Candidate& first, const Planes (&half)[2],
                      const Planes& half_variance) {
  Planes error(half[0].width, half[0].height, 1);
  for (std::size_t p = 0; p < error.plane_size(); ++p) {
    float e = 0.0f;
    for (int c = 0; c < 3; ++c) {
      const float v = half_variance.plane(c)[p];
      const float da = candidate.a.colour.plane(c)[p] - half[0].plane(c)[p];
      const float db = candidate.b.colour.plane(c)[p] - half[1].plane(c)[p];
      // Relative to the colour (as relMSE is: dark regions count as much as highlights).
      const float m = 0.5f * (first.a.colour.plane(c)[p] + first.b.colour.plane(c)[p]);
      e += (da * da + db * db - 2.0f * v + 2.0f * v * (candidate.a.leverage.data[p] + candidate.b.leverage.data[p])) /
           (m * m + 0.01f);
    }
    error.data[p] = e;
  }
  return error;
}

}  // namespace

Planes select_candidates(const std::vector<Candidate>& candidates, const Planes (&half)[2],
                         const Planes& half_variance, const IdKeys& ids) {
  const int width = half[0].width, height = half[0].height;
  std::vector<Planes> errors;
  if (candidates.size() > 1)
    for (const Candidate& c : candidates) errors.push_back(error_estimate(c, candidates[0], half, half_variance));
  Planes out(width, height, 3);
  for_each_tile(width, height, [&](const Region& tile) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        std::size_t best = 0;
        if (candidates.size() > 1) {
          const std::size_t p = static_cast<std::size_t>(y) * width + x;
          double best_error = std::numeric_limits<double>::infinity();
          for (std::size_t k = 0; k < candidates.size(); ++k) {
            double sum = 0.0;
            for (int ny = std::max(0, y - kErrorRadius); ny <= std::min(height - 1, y + kErrorRadius); ++ny)
              for (int nx = std::max(0, x - kErrorRadius); nx <= std::min(width - 1, x + kErrorRadius); ++nx) {
                const std::size_t q = static_cast<std::size_t>(ny) * width + nx;
                if (ids[q] == ids[p]) sum += errors[k].data[q];
              }
            if (sum < best_error) {  // ties (and NaN, which finite input cannot give) keep the first
              best_error = sum;
              best = k;
            }
          }
        }
        for (int c = 0; c < 3; ++c)
          out.at(c, x, y) = 0.5f * (candidates[best].a.colour.at(c, x, y) + candidates[best].b.colour.at(c, x, y));
      }
    }
  });
  return out;
}

}  // namespace helix::denoise
