#include "regression.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "tiles.h"

namespace helix::denoise {
namespace {

constexpr int kMaxFeatures = 8;
constexpr int kMaxUnknowns = kMaxFeatures + 1;  // the constant term and the features
constexpr int kLanes = 8;                       // partial sums of the dot products
/// A pixel whose covering windows weigh less than this in all (less than half a pixel
/// like it) is predicted by its own window instead.
constexpr float kMinCoverage = 0.5f;

/// One window's solved fit: the coefficients, and what the leverage of a pixel needs
/// (the scaled Cholesky factor, the Jacobi scales).
struct Fit {
  float beta[kMaxUnknowns][3];
  double l[kMaxUnknowns][kMaxUnknowns];
  double s[kMaxUnknowns];
  double total = 0;  // the sum of the window's weights
  bool ok = false;   // false: beta is the weighted mean
};

/// Weighted least squares for one window: solves (A + ridge) beta = b for the 3 colour
/// channels, with A (n x n, row-major, symmetric) and b (n x 3) its normal equations.
/// Jacobi scaling makes the ridge relative; features that do not vary over the window
/// are left out; if the system is singular anyway, beta is the weighted mean.
template <int N>
void solve_fit(const double (&a)[kMaxUnknowns][kMaxUnknowns], const double (&b)[kMaxUnknowns][3], double ridge,
               Fit& fit) {
  double (&s)[kMaxUnknowns] = fit.s;
  double (&m)[kMaxUnknowns][kMaxUnknowns] = fit.l;
  auto& beta = fit.beta;
  const double total = a[0][0];  // sum of weights, > 0
  fit.total = total;
  for (int i = 0; i < N; ++i) s[i] = (i == 0 || a[i][i] > 1e-12 * total) ? 1.0 / std::sqrt(a[i][i]) : 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) m[i][j] = a[i][j] * s[i] * s[j];
  for (int i = 1; i < N; ++i) {
    if (s[i] == 0.0) {
      for (int j = 0; j < N; ++j) m[i][j] = m[j][i] = 0.0;
      m[i][i] = 1.0;
    } else {
      m[i][i] += ridge;
    }
  }
  bool ok = true;
  fit.ok = false;
  for (int j = 0; j < N; ++j) {  // Cholesky m = L L^T, L in the lower triangle
    double d = m[j][j];
    for (int k = 0; k < j; ++k) d -= m[j][k] * m[j][k];
    if (!(d > 1e-300)) {
      ok = false;
      break;
    }
    const double l = std::sqrt(d), inv = 1.0 / l;
    m[j][j] = l;
    for (int i = j + 1; i < N; ++i) {
      double t = m[i][j];
      for (int k = 0; k < j; ++k) t -= m[i][k] * m[j][k];
      m[i][j] = t * inv;
    }
  }
  fit.ok = ok;
  for (int c = 0; c < 3; ++c) {
    bool finite = ok;
    if (ok) {
      double z[N];
      for (int i = 0; i < N; ++i) {
        double t = b[i][c] * s[i];
        for (int k = 0; k < i; ++k) t -= m[i][k] * z[k];
        z[i] = t / m[i][i];
      }
      for (int i = N - 1; i >= 0; --i) {
        double t = z[i];
        for (int k = i + 1; k < N; ++k) t -= m[k][i] * z[k];
        z[i] = t / m[i][i];
      }
      for (int i = 0; i < N; ++i) {
        const double v = z[i] * s[i];
        finite = finite && std::isfinite(v) && std::fabs(v) < 1e20;  // predictions stay far from overflow
        beta[i][c] = static_cast<float>(v);
      }
    }
    if (!finite) {
      for (int i = 0; i < N; ++i) beta[i][c] = 0.0f;
      beta[0][c] = static_cast<float>(b[0][c] / total);
      fit.ok = false;
    }
  }
}

void solve(int n, const double (&a)[kMaxUnknowns][kMaxUnknowns], const double (&b)[kMaxUnknowns][3], double ridge,
           Fit& beta) {
  switch (n) {
    case 1: return solve_fit<1>(a, b, ridge, beta);
    case 2: return solve_fit<2>(a, b, ridge, beta);
    case 3: return solve_fit<3>(a, b, ridge, beta);
    case 4: return solve_fit<4>(a, b, ridge, beta);
    case 5: return solve_fit<5>(a, b, ridge, beta);
    case 6: return solve_fit<6>(a, b, ridge, beta);
    case 7: return solve_fit<7>(a, b, ridge, beta);
    case 8: return solve_fit<8>(a, b, ridge, beta);
    default: return solve_fit<9>(a, b, ridge, beta);
  }
}

/// What one tile needs, gathered once.
struct TileFit {
  Region tile;    // the pixels written
  Region fitted;  // the pixels whose windows may be fitted (the tile grown by r if collaborative)
  Region local;   // fitted grown by r: every q of every window
  Planes features, target;  // over `local`
};

/// One fitted window as columns over its offsets d (padded with zero weight to a
/// multiple of kLanes): cols = 1, f_j(q) - f_j(p) for each feature, then the 3 target
/// colours; wcols = w * cols for the first n.
struct Window {
  std::vector<float> w, cols, wcols;
  int padded = 0;
  const float* col(int i) const { return cols.data() + static_cast<std::size_t>(i) * padded; }
  const float* wcol(int i) const { return wcols.data() + static_cast<std::size_t>(i) * padded; }
};

/// Sum of a[i] * b[i], i < len (a multiple of kLanes), in kLanes partial sums that are
/// added in a fixed order: vectorises, and gives the same bits on any machine.
inline double dot(const float* __restrict a, const float* __restrict b, int len) {
  float part[kLanes] = {};
  for (int i = 0; i < len; i += kLanes)
    for (int l = 0; l < kLanes; ++l) part[l] += a[i + l] * b[i + l];
  double s = 0.0;
  for (int l = 0; l < kLanes; ++l) s += part[l];
  return s;
}

/// Loads the window of fitted pixel (ex, ey) (coordinates in t.fitted).
HELIX_DENOISE_HOT void load_window(const TileFit& t, const std::vector<float>& weights, const NlmParams& params,
                                   int ex, int ey, int n, Window& win) {
  const int r = params.window_radius, nd = window_size(params);
  win.padded = (nd + kLanes - 1) / kLanes * kLanes;
  win.w.resize(static_cast<std::size_t>(win.padded));
  win.cols.resize(static_cast<std::size_t>(win.padded) * (n + 3));
  for (int d = nd; d < win.padded; ++d) {  // the padding: zero weight and values
    win.w[static_cast<std::size_t>(d)] = 0.0f;
    for (int j = 0; j < n + 3; ++j) win.cols[static_cast<std::size_t>(j) * win.padded + d] = 0.0f;
  }
  win.wcols.resize(static_cast<std::size_t>(win.padded) * n);
  const int lw = t.local.width();
  const int lx = ex + (t.fitted.x0 - t.local.x0), ly = ey + (t.fitted.y0 - t.local.y0);
  const std::size_t lp = static_cast<std::size_t>(ly) * lw + lx;
  const float* wrow = weights.data() + weight_index(t.fitted, params, ex, ey, 0);
  const std::size_t stride = static_cast<std::size_t>(t.fitted.width());
  for (int d = 0; d < nd; ++d) win.w[static_cast<std::size_t>(d)] = wrow[static_cast<std::size_t>(d) * stride];
  for (int d = 0; d < nd; ++d) win.cols[static_cast<std::size_t>(d)] = 1.0f;
  for (int j = 1; j < n + 3; ++j) {
    const bool feature = j < n;
    const float* plane = feature ? t.features.plane(j - 1) : t.target.plane(j - n);
    const float centre = feature ? plane[lp] : 0.0f;
    float* col = win.cols.data() + static_cast<std::size_t>(j) * win.padded;
    int d = 0;
    for (int dy = -r; dy <= r; ++dy) {
      const float* row = plane + static_cast<std::size_t>(ly + dy) * lw + (lx - r);
      for (int k = 0; k <= 2 * r; ++k, ++d) col[d] = row[k] - centre;
    }
  }
  for (int i = 0; i < n; ++i) {
    const float* __restrict c = win.col(i);
    float* __restrict wc = win.wcols.data() + static_cast<std::size_t>(i) * win.padded;
    for (int d = 0; d < win.padded; ++d) wc[d] = win.w[static_cast<std::size_t>(d)] * c[d];
  }
}

/// The normal equations of a loaded window, solved.
HELIX_DENOISE_HOT void fit_window(const Window& win, int n, double ridge, Fit& beta) {
  double a[kMaxUnknowns][kMaxUnknowns] = {}, b[kMaxUnknowns][3] = {};
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) a[i][j] = a[j][i] = dot(win.wcol(i), win.col(j), win.padded);
    for (int c = 0; c < 3; ++c) b[i][c] = dot(win.wcol(i), win.col(n + c), win.padded);
  }
  solve(n, a, b, ridge, beta);
}

/// d pred(q) / d y(q) / w(p, q): the leverage of pixel q = p + d in window p's fit,
/// x^T (A + ridge)^-1 x with x = (1, f(q) - f(p)), from the scaled Cholesky factor.
float leverage(const Fit& fit, const Window& win, int n, int d) {
  if (!fit.ok) return static_cast<float>(1.0 / fit.total);  // the weighted mean
  double z[kMaxUnknowns], sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double t = fit.s[i] * static_cast<double>(win.col(i)[d]);
    for (int k = 0; k < i; ++k) t -= fit.l[i][k] * z[k];
    z[i] = t / fit.l[i][i];
    sum += z[i] * z[i];
  }
  return static_cast<float>(sum);
}

/// Collaborative reconstruction: the fit of window p predicts every q of the window,
/// and adds w(p, q) * prediction to q's sums if q is in the tile (and w^2 * leverage to
/// its hat-matrix diagonal when `with_leverage`). Predictions and leverages are
/// computed for the whole window at once, vectorised over the offsets.
HELIX_DENOISE_HOT void scatter_predictions(const TileFit& t, const Window& win, int n, const Fit& fit,
                                           const NlmParams& params, bool with_leverage, int px, int py,
                                           std::vector<float>& sum, std::vector<float>& total,
                                           std::vector<float>& hat) {
  const int r = params.window_radius, tw = t.tile.width(), len = win.padded;
  thread_local std::vector<float> pred, lev, z;
  pred.resize(static_cast<std::size_t>(3) * len);
  lev.assign(static_cast<std::size_t>(len), 0.0f);
  for (int c = 0; c < 3; ++c) {
    float* __restrict pc = pred.data() + static_cast<std::size_t>(c) * len;
    const float b0 = fit.beta[0][c];
    for (int d = 0; d < len; ++d) pc[d] = b0;
    for (int i = 1; i < n; ++i) {
      const float bi = fit.beta[i][c];
      const float* __restrict xi = win.col(i);
      for (int d = 0; d < len; ++d) pc[d] += bi * xi[d];
    }
  }
  if (with_leverage && !fit.ok) {
    std::fill(lev.begin(), lev.end(), static_cast<float>(1.0 / fit.total));  // the weighted mean
  } else if (with_leverage) {
    // z = L^-1 S x for every offset at once; leverage = |z|^2.
    z.resize(static_cast<std::size_t>(n) * len);
    for (int i = 0; i < n; ++i) {
      float* __restrict zi = z.data() + static_cast<std::size_t>(i) * len;
      const float si = static_cast<float>(fit.s[i]), inv = static_cast<float>(1.0 / fit.l[i][i]);
      const float* __restrict xi = win.col(i);
      for (int d = 0; d < len; ++d) zi[d] = si * xi[d];
      for (int k = 0; k < i; ++k) {
        const float lik = static_cast<float>(fit.l[i][k]);
        const float* __restrict zk = z.data() + static_cast<std::size_t>(k) * len;
        for (int d = 0; d < len; ++d) zi[d] -= lik * zk[d];
      }
      float* __restrict l = lev.data();
      for (int d = 0; d < len; ++d) {
        zi[d] *= inv;
        l[d] += zi[d] * zi[d];
      }
    }
  }
  // The window rows and columns that fall in the tile.
  const int ya = std::max(-r, t.tile.y0 - py), yb = std::min(r, t.tile.y1 - 1 - py);
  const int xa = std::max(-r, t.tile.x0 - px), xb = std::min(r, t.tile.x1 - 1 - px);
  const std::size_t area = t.tile.area();
  for (int dy = ya; dy <= yb; ++dy) {
    const int d0 = (dy + r) * (2 * r + 1) + r;  // offset index of (0, dy)
    const std::size_t q0 = static_cast<std::size_t>(py + dy - t.tile.y0) * tw + (px - t.tile.x0);
    for (int dx = xa; dx <= xb; ++dx) {
      const std::size_t d = static_cast<std::size_t>(d0 + dx), q = q0 + static_cast<std::size_t>(dx);
      const float w = win.w[d];
      for (int c = 0; c < 3; ++c) sum[static_cast<std::size_t>(c) * area + q] += w * pred[static_cast<std::size_t>(c) * len + d];
      total[q] += w;
      hat[q] += w * w * lev[d];
    }
  }
}

void regress_tile(const TileFit& t, const std::vector<float>& weights, int n, const RegressionParams& params,
                  Filtered& out) {
  thread_local Window win;
  thread_local std::vector<float> sum, total, hat;
  const std::size_t area = t.tile.area();
  Fit beta;
  const int centre = window_size(params.window) / 2;  // d = 0
  const int stride = params.collaborative ? std::max(1, params.stride) : 1;
  if (!params.collaborative) {
    for (int y = t.tile.y0; y < t.tile.y1; ++y)
      for (int x = t.tile.x0; x < t.tile.x1; ++x) {
        load_window(t, weights, params.window, x - t.fitted.x0, y - t.fitted.y0, n, win);
        fit_window(win, n, params.ridge, beta);
        for (int c = 0; c < 3; ++c) out.colour.at(c, x, y) = beta.beta[0][c];
        out.leverage.at(0, x, y) = params.leverage ? leverage(beta, win, n, centre) : 0.0f;
      }
    return;
  }
  sum.assign(area * 3, 0.0f);
  total.assign(area, 0.0f);
  hat.assign(area, 0.0f);
  // Windows are fitted at every stride-th pixel of the image in x and y (fixed
  // positions, so that neighbouring tiles fit the same windows).
  const int y0 = (t.fitted.y0 + stride - 1) / stride * stride, x0 = (t.fitted.x0 + stride - 1) / stride * stride;
  for (int y = y0; y < t.fitted.y1; y += stride)
    for (int x = x0; x < t.fitted.x1; x += stride) {
      load_window(t, weights, params.window, x - t.fitted.x0, y - t.fitted.y0, n, win);
      fit_window(win, n, params.ridge, beta);
      scatter_predictions(t, win, n, beta, params.window, params.leverage, x, y, sum, total, hat);
    }
  for (int y = t.tile.y0; y < t.tile.y1; ++y)
    for (int x = t.tile.x0; x < t.tile.x1; ++x) {
      const std::size_t q = static_cast<std::size_t>(y - t.tile.y0) * t.tile.width() + (x - t.tile.x0);
      if (total[q] >= kMinCoverage) {
        for (int c = 0; c < 3; ++c) out.colour.at(c, x, y) = sum[static_cast<std::size_t>(c) * area + q] / total[q];
        out.leverage.at(0, x, y) = hat[q] / total[q];
      } else {
        // No fitted window that looks like this pixel covers it (a thin wire between
        // the fitted rows and columns, a pixel unlike its neighbours): its own fit.
        load_window(t, weights, params.window, x - t.fitted.x0, y - t.fitted.y0, n, win);
        fit_window(win, n, params.ridge, beta);
        for (int c = 0; c < 3; ++c) out.colour.at(c, x, y) = beta.beta[0][c];
        out.leverage.at(0, x, y) = params.leverage ? leverage(beta, win, n, centre) : 0.0f;
      }
    }
}

}  // namespace

std::vector<Filtered> regress(const Planes& target, const Planes& features, const Planes& guide,
                              const Planes& guide_variance, const IdKeys& ids, const RegressionParams& params) {
  if (features.channels > kMaxFeatures) throw std::invalid_argument("regress: too many features");
  const int width = target.width, height = target.height, n = features.channels + 1;
  const int r = params.window.window_radius;
  std::vector<Filtered> out(params.bandwidths.size(), Filtered{Planes(width, height, 3), Planes(width, height, 1)});
  for_each_tile(width, height, [&](const Region& tile) {
    thread_local TileFit t;
    t.tile = tile;
    t.fitted = params.collaborative ? tile.grown(r).clipped(width, height) : tile;
    t.local = t.fitted.grown(r);
    thread_local std::vector<std::vector<float>> weights;
    nlm_weights(guide, guide_variance, ids, t.fitted, params.window, params.bandwidths, weights);
    extract_into(features, t.local, t.features);
    extract_into(target, t.local, t.target);
    for (std::size_t k = 0; k < params.bandwidths.size(); ++k) regress_tile(t, weights[k], n, params, out[k]);
  });
  return out;
}

}  // namespace helix::denoise
