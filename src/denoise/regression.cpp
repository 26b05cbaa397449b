#include "regression.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "tiles.h"

namespace helix::denoise {
namespace {

constexpr int kMaxFeatures = 8;
constexpr int kMaxUnknowns = kMaxFeatures + 1;  // the constant term and the features

/// Index of (i, j), i <= j, in a packed symmetric n x n matrix.
constexpr int packed(int i, int j, int n) { return i * n - i * (i - 1) / 2 + (j - i); }

/// Solves the weighted least-squares fit of one pixel from its accumulated normal
/// equations (packed symmetric `a`, right-hand sides `b` for 3 colour channels, laid out
/// b[unknown * 3 + channel]). Writes beta the same way.
void solve_fit(const double* a, const double* b, int n, double ridge, float* beta) {
  std::array<double, kMaxUnknowns * kMaxUnknowns> m{};
  std::array<double, kMaxUnknowns> scale{};
  const double total = a[0];  // sum of weights, >= 1 (the pixel's own weight)
  for (int i = 0; i < n; ++i) {
    const double diag = a[packed(i, i, n)];
    // A feature that does not vary over the window (relative to the weight) is left out.
    scale[static_cast<std::size_t>(i)] = (i == 0 || diag > 1e-12 * total) ? 1.0 / std::sqrt(diag) : 0.0;
  }
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const double v = a[packed(i, j, n)] * scale[static_cast<std::size_t>(i)] * scale[static_cast<std::size_t>(j)];
      m[static_cast<std::size_t>(i * n + j)] = m[static_cast<std::size_t>(j * n + i)] = v;
    }
  for (int i = 1; i < n; ++i) {
    if (scale[static_cast<std::size_t>(i)] == 0.0) {
      for (int j = 0; j < n; ++j) m[static_cast<std::size_t>(i * n + j)] = m[static_cast<std::size_t>(j * n + i)] = 0.0;
      m[static_cast<std::size_t>(i * n + i)] = 1.0;
    } else {
      m[static_cast<std::size_t>(i * n + i)] += ridge;
    }
  }
  // Cholesky factorisation m = L L^T in place (lower triangle).
  bool ok = true;
  for (int j = 0; j < n && ok; ++j) {
    double s = m[static_cast<std::size_t>(j * n + j)];
    for (int k = 0; k < j; ++k) s -= m[static_cast<std::size_t>(j * n + k)] * m[static_cast<std::size_t>(j * n + k)];
    if (!(s > 1e-300)) {
      ok = false;
      break;
    }
    const double l = std::sqrt(s);
    m[static_cast<std::size_t>(j * n + j)] = l;
    for (int i = j + 1; i < n; ++i) {
      double t = m[static_cast<std::size_t>(i * n + j)];
      for (int k = 0; k < j; ++k) t -= m[static_cast<std::size_t>(i * n + k)] * m[static_cast<std::size_t>(j * n + k)];
      m[static_cast<std::size_t>(i * n + j)] = t / l;
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::array<double, kMaxUnknowns> z{};
    bool finite = ok;
    if (ok) {
      for (int i = 0; i < n; ++i) {  // L z = S b
        double t = b[i * 3 + c] * scale[static_cast<std::size_t>(i)];
        for (int k = 0; k < i; ++k) t -= m[static_cast<std::size_t>(i * n + k)] * z[static_cast<std::size_t>(k)];
        z[static_cast<std::size_t>(i)] = t / m[static_cast<std::size_t>(i * n + i)];
      }
      for (int i = n - 1; i >= 0; --i) {  // L^T u = z, beta = S u
        double t = z[static_cast<std::size_t>(i)];
        for (int k = i + 1; k < n; ++k) t -= m[static_cast<std::size_t>(k * n + i)] * z[static_cast<std::size_t>(k)];
        z[static_cast<std::size_t>(i)] = t / m[static_cast<std::size_t>(i * n + i)];
      }
      for (int i = 0; i < n; ++i) {
        const double v = z[static_cast<std::size_t>(i)] * scale[static_cast<std::size_t>(i)];
        finite = finite && std::isfinite(v) && std::fabs(v) < 1e30;
        beta[i * 3 + c] = static_cast<float>(v);
      }
    }
    if (!finite) {  // the weighted mean
      for (int i = 0; i < n; ++i) beta[i * 3 + c] = 0.0f;
      beta[c] = static_cast<float>(b[c] / total);
    }
  }
}

/// Everything one tile needs, gathered once.
struct TileFit {
  Region tile;      // the pixels written
  Region fitted;    // the pixels whose windows are fitted (tile grown by r if collaborative)
  Region local;     // fitted grown by r: every q of every window
  std::vector<float> weights;  // nlm_weights over `fitted`
  Planes features, target;     // over `local`
  std::vector<float> beta;     // fitted.area() x (n * 3), beta[(i * 3 + c) * area + p]
};

/// Accumulates the normal equations row by row (vectorised over the row) and solves them.
void fit_windows(TileFit& t, int nf, const RegressionParams& params) {
  const int r = params.weights.window_radius, n = nf + 1;
  const int w = t.fitted.width(), lw = t.local.width();
  const std::size_t area = t.fitted.area();
  const int na = n * (n + 1) / 2, nb = n * 3;
  t.beta.assign(area * static_cast<std::size_t>(nb), 0.0f);

  std::vector<float> acc_a(static_cast<std::size_t>(na) * w), acc_b(static_cast<std::size_t>(nb) * w);
  std::vector<float> wx(static_cast<std::size_t>(n) * w), xs(static_cast<std::size_t>(n) * w);
  std::vector<double> a(static_cast<std::size_t>(na)), b(static_cast<std::size_t>(nb));
  std::vector<float> beta(static_cast<std::size_t>(nb));
  for (int y = 0; y < t.fitted.height(); ++y) {
    std::fill(acc_a.begin(), acc_a.end(), 0.0f);
    std::fill(acc_b.begin(), acc_b.end(), 0.0f);
    const int ly = y + (t.fitted.y0 - t.local.y0), lx0 = t.fitted.x0 - t.local.x0;
    int d = 0;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx, ++d) {
        const float* __restrict wr = t.weights.data() + static_cast<std::size_t>(d) * area + static_cast<std::size_t>(y) * w;
        const std::size_t p0 = static_cast<std::size_t>(ly) * lw + lx0;
        const std::size_t q0 = static_cast<std::size_t>(ly + dy) * lw + lx0 + dx;
        // xs_0 = 1, xs_j = f_j(q) - f_j(p); wx = w * xs.
        for (int x = 0; x < w; ++x) {
          xs[static_cast<std::size_t>(x)] = 1.0f;
          wx[static_cast<std::size_t>(x)] = wr[x];
        }
        for (int j = 1; j < n; ++j) {
          const float* __restrict f = t.features.plane(j - 1);
          float* __restrict xj = xs.data() + static_cast<std::size_t>(j) * w;
          float* __restrict wj = wx.data() + static_cast<std::size_t>(j) * w;
          for (int x = 0; x < w; ++x) {
            xj[x] = f[q0 + x] - f[p0 + x];
            wj[x] = wr[x] * xj[x];
          }
        }
        int e = 0;
        for (int i = 0; i < n; ++i) {
          const float* __restrict wi = wx.data() + static_cast<std::size_t>(i) * w;
          for (int j = i; j < n; ++j, ++e) {
            const float* __restrict xj = xs.data() + static_cast<std::size_t>(j) * w;
            float* __restrict s = acc_a.data() + static_cast<std::size_t>(e) * w;
            for (int x = 0; x < w; ++x) s[x] += wi[x] * xj[x];
          }
          for (int c = 0; c < 3; ++c) {
            const float* __restrict yc = t.target.plane(c) + q0;
            float* __restrict s = acc_b.data() + static_cast<std::size_t>(i * 3 + c) * w;
            for (int x = 0; x < w; ++x) s[x] += wi[x] * yc[x];
          }
        }
      }
    }
    for (int x = 0; x < w; ++x) {
      for (int e = 0; e < na; ++e) a[static_cast<std::size_t>(e)] = acc_a[static_cast<std::size_t>(e) * w + x];
      for (int e = 0; e < nb; ++e) b[static_cast<std::size_t>(e)] = acc_b[static_cast<std::size_t>(e) * w + x];
      solve_fit(a.data(), b.data(), n, params.ridge, beta.data());
      const std::size_t p = static_cast<std::size_t>(y) * w + x;
      for (int e = 0; e < nb; ++e) t.beta[static_cast<std::size_t>(e) * area + p] = beta[static_cast<std::size_t>(e)];
    }
  }
}

/// Collaborative reconstruction: each pixel of the tile is the weighted mean of the
/// predictions of every fitted window that covers it.
void gather_predictions(const TileFit& t, int nf, const RegressionParams& params, Planes& out) {
  const int r = params.weights.window_radius, n = nf + 1;
  const int fw = t.fitted.width(), lw = t.local.width(), w = t.tile.width();
  const std::size_t area = t.fitted.area();
  std::vector<float> sum(static_cast<std::size_t>(3) * w), total(static_cast<std::size_t>(w));
  for (int y = t.tile.y0; y < t.tile.y1; ++y) {
    std::fill(sum.begin(), sum.end(), 0.0f);
    std::fill(total.begin(), total.end(), 0.0f);
    int d = 0;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx, ++d) {
        // q = (x, y) in the tile, p = q - d must be a fitted pixel.
        const int py = y - dy;
        if (py < t.fitted.y0 || py >= t.fitted.y1) continue;
        const int xa = std::max(t.tile.x0, t.fitted.x0 + dx), xb = std::min(t.tile.x1, t.fitted.x1 + dx);
        for (int x = xa; x < xb; ++x) {
          const std::size_t p = static_cast<std::size_t>(py - t.fitted.y0) * fw + (x - dx - t.fitted.x0);
          const float wpq = t.weights[static_cast<std::size_t>(d) * area + p];
          if (wpq == 0.0f) continue;
          const std::size_t lq = static_cast<std::size_t>(y - t.local.y0) * lw + (x - t.local.x0);
          const std::size_t lp = static_cast<std::size_t>(py - t.local.y0) * lw + (x - dx - t.local.x0);
          std::array<float, kMaxUnknowns> xs{};
          xs[0] = 1.0f;
          for (int j = 1; j < n; ++j) xs[static_cast<std::size_t>(j)] = t.features.plane(j - 1)[lq] - t.features.plane(j - 1)[lp];
          for (int c = 0; c < 3; ++c) {
            float pred = 0.0f;
            for (int i = 0; i < n; ++i) pred += t.beta[static_cast<std::size_t>(i * 3 + c) * area + p] * xs[static_cast<std::size_t>(i)];
            sum[static_cast<std::size_t>(c * w + (x - t.tile.x0))] += wpq * pred;
          }
          total[static_cast<std::size_t>(x - t.tile.x0)] += wpq;
        }
      }
    }
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        out.at(c, t.tile.x0 + x, y) = sum[static_cast<std::size_t>(c * w + x)] / total[static_cast<std::size_t>(x)];
  }
}

}  // namespace

Planes regress(const Planes& target, const Planes& features, const Planes& guide, const Planes& guide_variance,
               const IdKeys& ids, const RegressionParams& params) {
  if (features.channels > kMaxFeatures) throw std::invalid_argument("regress: too many features");
  const int width = target.width, height = target.height, nf = features.channels;
  const int r = params.weights.window_radius;
  Planes out(width, height, 3);
  for_each_tile(width, height, [&](const Region& tile) {
    TileFit t;
    t.tile = tile;
    t.fitted = params.collaborative ? tile.grown(r).clipped(width, height) : tile;
    t.local = t.fitted.grown(r);
    nlm_weights(guide, guide_variance, ids, t.fitted, params.weights, t.weights);
    t.features = extract(features, t.local);
    t.target = extract(target, t.local);
    fit_windows(t, nf, params);
    if (params.collaborative) {
      gather_predictions(t, nf, params, out);
    } else {
      const std::size_t area = t.fitted.area();
      for (int y = 0; y < tile.height(); ++y)
        for (int x = 0; x < tile.width(); ++x)
          for (int c = 0; c < 3; ++c)
            out.at(c, tile.x0 + x, tile.y0 + y) = t.beta[static_cast<std::size_t>(c) * area + static_cast<std::size_t>(y) * tile.width() + x];
    }
  });
  return out;
}

}  // namespace helix::denoise
