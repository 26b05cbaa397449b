#include "environment_map.h"

#include <OpenImageIO/imageio.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>

#include "helix/core/error.h"
#include "helix/core/limits.h"
#include "helix/core/math.h"
#include "helix/render/color.h"

namespace helix::render {
namespace {

constexpr float kPiF = float(kPi);
constexpr int kN = RgbIlluminantTable::kResolution;

// ---------------------------------------------------------------- the fit

// RGB of a reflectance s under D65 = sum_i s(t_i) w_i (1 nm trapezoid over 360-830 nm),
// w_i = M_xyz->rgb cmf(lambda_i) D65(lambda_i) / integral(D65 ybar): the target of
// RgbReflectanceSpectrum::fit and of RgbIlluminantSpectrum's shape.
struct Quadrature {
  static constexpr int kCount = 471;
  std::array<double, kCount> t{};
  std::array<std::array<double, 3>, kCount> w{};
};

Quadrature make_quadrature() {
  Quadrature q;
  // xyz -> rgb is linear: its columns are the images of the unit vectors.
  const Rgb mx = xyz_to_linear_rec709({1, 0, 0}), my = xyz_to_linear_rec709({0, 1, 0}),
            mz = xyz_to_linear_rec709({0, 0, 1});
  const double m[3][3] = {{mx.r, my.r, mz.r}, {mx.g, my.g, mz.g}, {mx.b, my.b, mz.b}};
  const double norm = 1.0 / cie_y_integral();
  for (int i = 0; i < Quadrature::kCount; ++i) {
    const float lambda = kLambdaMin + float(i);
    q.t[std::size_t(i)] = (double(lambda) - kLambdaMin) / (kLambdaMax - kLambdaMin);
    const double dw = ((i == 0 || i == Quadrature::kCount - 1) ? 0.5 : 1.0) * d65_unit_luminance(lambda) * norm;
    const double xyz[3] = {cie_x(lambda) * dw, cie_y(lambda) * dw, cie_z(lambda) * dw};
    for (int k = 0; k < 3; ++k)
      q.w[std::size_t(i)][std::size_t(k)] = m[k][0] * xyz[0] + m[k][1] * xyz[1] + m[k][2] * xyz[2];
  }
  return q;
}

using Vec3 = std::array<double, 3>;

// Residual rgb(c) - target and its Jacobian d rgb / d c.
double residual(const Quadrature& q, const Vec3& c, const Vec3& target, Vec3& r, double J[3][3]) {
  r = {-target[0], -target[1], -target[2]};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) J[k][j] = 0;
  for (std::size_t i = 0; i < Quadrature::kCount; ++i) {
    const double t = q.t[i];
    const double x = (c[0] * t + c[1]) * t + c[2];
    const double inv_root = 1 / std::sqrt(1 + x * x);
    const double s = 0.5 + 0.5 * x * inv_root;
    const double ds = 0.5 * inv_root * inv_root * inv_root;
    const double dx[3] = {t * t, t, 1};
    for (std::size_t k = 0; k < 3; ++k) {
      r[k] += s * q.w[i][k];
      for (std::size_t j = 0; j < 3; ++j) J[k][j] += ds * dx[j] * q.w[i][k];
    }
  }
  return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
}

// Solve A x = b for a 3x3 A by Cramer's rule; false if singular.
bool solve3(const double A[3][3], const double b[3], double x[3]) {
  auto det = [](const double M[3][3]) {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const double d = det(A);
  if (!(std::abs(d) > 0) || !std::isfinite(d)) return false;
  for (int col = 0; col < 3; ++col) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == col ? b[i] : A[i][j];
    x[col] = det(M) / d;
  }
  return true;
}

// Levenberg-Marquardt from c (the neighbouring grid point's solution); returns |residual|.
double fit(const Quadrature& q, Vec3& c, const Vec3& target) {
  Vec3 r;
  double J[3][3];
  double err = residual(q, c, target, r, J);
  double mu = 1e-4;
  for (int it = 0; it < 100 && err > 1e-7; ++it) {
    double A[3][3], g[3];
    for (int a = 0; a < 3; ++a) {
      g[a] = 0;
      for (int k = 0; k < 3; ++k) g[a] -= J[k][a] * r[std::size_t(k)];
      for (int b = 0; b < 3; ++b) {
        A[a][b] = 0;
        for (int k = 0; k < 3; ++k) A[a][b] += J[k][a] * J[k][b];
      }
    }
    bool improved = false;
    for (int attempt = 0; attempt < 16 && !improved; ++attempt) {
      double Ad[3][3], delta[3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) Ad[a][b] = A[a][b] * (a == b ? 1 + mu : 1.0);
      if (solve3(Ad, g, delta)) {
        const Vec3 trial{c[0] + delta[0], c[1] + delta[1], c[2] + delta[2]};
        Vec3 rt;
        double Jt[3][3];
        const double et = residual(q, trial, target, rt, Jt);
        if (std::isfinite(et) && et < err) {
          c = trial;
          err = et;
          r = rt;
          for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) J[k][j] = Jt[k][j];
          mu = std::max(mu * 0.1, 1e-12);
          improved = true;
          continue;
        }
      }
      mu *= 10;
    }
    if (!improved) break;
  }
  return err;
}

// Grid coordinate x_k = (k / (N - 1))^2 and its inverse.
double grid_value(int k) { return std::pow(double(k) / (kN - 1), 2); }
float grid_coordinate(float x) { return std::sqrt(std::clamp(x, 0.0f, 1.0f)) * float(kN - 1); }

std::size_t table_index(int m, int ia, int ib) { return (std::size_t(m) * kN + std::size_t(ia)) * kN + std::size_t(ib); }

float sigmoid(float x) { return 0.5f + 0.5f * x / std::sqrt(1 + x * x); }

Diagnostic map_error(const std::string& path, const std::string& message) {
  return Diagnostic{{path, 0, 0, "environment.map"}, message};
}

// R, G, B of every pixel (one channel: grey; two: grey from the first).
std::vector<Rgb> read_texels(const std::string& path, int* width, int* height) {
  check_exr_header(path, "environment.map");
  // Only the reader the extension names (helix/core/limits.h).
  auto in = OIIO::ImageInput::create(image_reader_name(path));
  OIIO::ImageSpec spec;
  if (!in || !in->open(path, spec))
    throw InputError(map_error(path, "cannot read the environment map: " + (in ? in->geterror() : OIIO::geterror())));
  const int nc = std::min(spec.nchannels, 3);
  check_image_size(path, "environment.map", spec.width, spec.height, nc > 0 ? 3 : 0);  // stored as RGB
  static_assert(sizeof(Rgb) == 3 * sizeof(float));
  std::vector<Rgb> texels(std::size_t(spec.width) * std::size_t(spec.height));
  const OIIO::stride_t xstride = sizeof(Rgb), ystride = xstride * spec.width;
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, &texels.front().r, xstride, ystride))
    throw InputError(map_error(path, "cannot decode the environment map: " + in->geterror()));
  in->close();
  if (nc < 3)
    for (Rgb& c : texels) c.g = c.b = c.r;
  *width = spec.width;
  *height = spec.height;
  return texels;
}

}  // namespace

// ---------------------------------------------------------------- RgbIlluminantTable

RgbIlluminantTable::RgbIlluminantTable() : c_(std::size_t(3) * kN * kN) {
  const Quadrature q = make_quadrature();
  // Target of the grid point (m, ia, ib): 1/2 in channel m, a/2 and b/2 in the next two.
  auto target = [](int m, int ia, int ib) {
    Vec3 t{};
    t[std::size_t(m)] = 0.5;
    t[std::size_t((m + 1) % 3)] = 0.5 * grid_value(ia);
    t[std::size_t((m + 2) % 3)] = 0.5 * grid_value(ib);
    return t;
  };
  std::vector<double> err(c_.size(), 0.0);
  // Continuation: down the column b = 1 from the grey corner (exactly 0), then along
  // every row from that column, the rows in parallel. Isolated: a thread waiting here
  // must not pick up an outside task that could ask for this table again.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(0, 3, [&](int m) {
      std::vector<Vec3> column(kN);
      Vec3 c{0, 0, 0};
      column[kN - 1] = c;
      for (int ia = kN - 2; ia >= 0; --ia) {
        err[table_index(m, ia, kN - 1)] = fit(q, c, target(m, ia, kN - 1));
        column[std::size_t(ia)] = c;
      }
      tbb::parallel_for(0, kN, [&](int ia) {
        Vec3 cr = column[std::size_t(ia)];
        c_[table_index(m, ia, kN - 1)] = {float(cr[0]), float(cr[1]), float(cr[2])};
        for (int ib = kN - 2; ib >= 0; --ib) {
          err[table_index(m, ia, ib)] = fit(q, cr, target(m, ia, ib));
          c_[table_index(m, ia, ib)] = {float(cr[0]), float(cr[1]), float(cr[2])};
        }
      });
    });
  });
  max_residual_ = float(*std::max_element(err.begin(), err.end()));
}

const RgbIlluminantTable& RgbIlluminantTable::get() {
  static const RgbIlluminantTable table;  // immutable after construction
  return table;
}

std::array<float, 3> RgbIlluminantTable::coefficients(const Rgb& rgb) const {
  const float c[3] = {std::max(rgb.r, 0.0f), std::max(rgb.g, 0.0f), std::max(rgb.b, 0.0f)};
  const int m = c[0] >= c[1] && c[0] >= c[2] ? 0 : (c[1] >= c[2] ? 1 : 2);
  if (!(c[m] > 0) || !std::isfinite(c[m])) return {0, 0, 0};
  const float x = grid_coordinate(c[(m + 1) % 3] / c[m]), y = grid_coordinate(c[(m + 2) % 3] / c[m]);
  const int ia = std::min(int(x), kN - 2), ib = std::min(int(y), kN - 2);
  const float fa = x - float(ia), fb = y - float(ib);
  const auto& c00 = c_[table_index(m, ia, ib)];
  const auto& c01 = c_[table_index(m, ia, ib + 1)];
  const auto& c10 = c_[table_index(m, ia + 1, ib)];
  const auto& c11 = c_[table_index(m, ia + 1, ib + 1)];
  std::array<float, 3> out{};
  for (std::size_t k = 0; k < 3; ++k)
    out[k] = (1 - fa) * ((1 - fb) * c00[k] + fb * c01[k]) + fa * ((1 - fb) * c10[k] + fb * c11[k]);
  return out;
}

// ---------------------------------------------------------------- EnvironmentMap

EnvironmentMap EnvironmentMap::load(const std::string& path, const Rgb& scale) {
  // The first map of a process also builds the uplift table: overlap it with the read
  // (and wait for it on every path, so that no exception cancels it half-built).
  tbb::task_group table;
  table.run([] { (void)RgbIlluminantTable::get(); });
  int width = 0, height = 0;
  std::vector<Rgb> texels;
  try {
    texels = read_texels(path, &width, &height);
  } catch (...) {
    table.wait();
    throw;
  }
  table.wait();
  EnvironmentMap map;
  map.build(std::move(texels), width, height, scale);
  return map;
}

EnvironmentMap EnvironmentMap::from_texels(std::vector<Rgb> texels, int width, int height, const Rgb& scale) {
  if (width <= 0 || height <= 0 || texels.size() != std::size_t(width) * std::size_t(height))
    throw InputError("environment map: " + std::to_string(texels.size()) + " texels do not make " +
                     std::to_string(width) + " x " + std::to_string(height));
  EnvironmentMap map;
  map.build(std::move(texels), width, height, scale);
  return map;
}

void EnvironmentMap::build(std::vector<Rgb> texels, int width, int height, const Rgb& scale) {
  width_ = width;
  height_ = height;
  rgb_ = std::move(texels);
  const auto clean = [](float v) { return std::isfinite(v) && v > 0 ? v : 0.0f; };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rgb_.size(), 1 << 14), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      Rgb& c = rgb_[k];
      c = {clean(c.r * scale.r), clean(c.g * scale.g), clean(c.b * scale.b)};
    }
  });
  build_uplift();
  build_distribution();
}

void EnvironmentMap::build_uplift() {
  const RgbIlluminantTable& table = RgbIlluminantTable::get();
  spectra_.resize(rgb_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rgb_.size(), 1 << 14), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      const Rgb& c = rgb_[k];
      const float s = 2 * std::max({c.r, c.g, c.b});
      const std::array<float, 3> co = table.coefficients(c);
      spectra_[k] = {co[0], co[1], co[2], s};
    }
  });
}

void EnvironmentMap::build_distribution() {
  // Luminance per texel, then the mean of the bilinear function over each cell: in one
  // dimension the hat functions of texels i-1, i, i+1 cover cell i with weights 1/8,
  // 6/8, 1/8 (also at a clamped edge, with the index clamped).
  // Y of the renderer's own RGB -> XYZ matrix (the Rec.709 weights to 4 digits).
  const Xyz wr = linear_rec709_to_xyz({1, 0, 0}), wg = linear_rec709_to_xyz({0, 1, 0}),
            wb = linear_rec709_to_xyz({0, 0, 1});
  const auto y_of = [&](const Rgb& c) { return wr.y * c.r + wg.y * c.g + wb.y * c.b; };
  std::vector<float> lum(rgb_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rgb_.size(), 1 << 14), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) lum[k] = y_of(rgb_[k]);
  });
  std::vector<float> f(rgb_.size());
  std::vector<double> row_sum(std::size_t(height_), 0.0);
  constexpr float kW[3] = {0.125f, 0.75f, 0.125f};
  tbb::parallel_for(0, height_, [&](int j) {
    const float sin_t = std::sin(kPiF * (float(j) + 0.5f) / float(height_));
    double sum = 0;
    for (int i = 0; i < width_; ++i) {
      float mean = 0;
      for (int dj = -1; dj <= 1; ++dj) {
        const int jj = std::clamp(j + dj, 0, height_ - 1);
        for (int di = -1; di <= 1; ++di) {
          const int ii = (i + di + width_) % width_;
          mean += kW[dj + 1] * kW[di + 1] * lum[index(ii, jj)];
        }
      }
      f[index(i, j)] = mean * sin_t;
      sum += double(mean) * sin_t;
    }
    row_sum[std::size_t(j)] = sum;
  });
  double total = 0;
  for (double s : row_sum) total += s;
  // Integral of Y d omega = sum of cell means * solid angle of the cell, which is
  // (2 pi / W) (cos theta_j - cos theta_j+1) = (2 pi / W) 2 sin(theta_centre) sin(pi / 2H).
  const double row_weight = 2 * std::sin(kPi / (2 * height_));
  average_luminance_ = float(total * (2 * kPi / width_) * row_weight / (4 * kPi));
  distribution_ = Distribution2D(f, std::size_t(width_), std::size_t(height_));
}

EnvironmentMap::Footprint EnvironmentMap::footprint(float u, float v) const {
  const float x = (u - std::floor(u)) * float(width_) - 0.5f;
  const float y = std::clamp(v, 0.0f, 1.0f) * float(height_) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  int i0 = int(x0) % width_;
  if (i0 < 0) i0 += width_;
  const int i1 = (i0 + 1) % width_;
  const int j0 = std::clamp(int(y0), 0, height_ - 1), j1 = std::clamp(int(y0) + 1, 0, height_ - 1);
  return {{index(i0, j0), index(i1, j0), index(i0, j1), index(i1, j1)},
          {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy}};
}

Rgb EnvironmentMap::rgb(float u, float v) const {
  if (rgb_.empty()) return {};
  const Footprint fp = footprint(u, v);
  Rgb out;
  for (int n = 0; n < 4; ++n) out = out + rgb_[fp.k[n]] * fp.w[n];
  return out;
}

SampledSpectrum EnvironmentMap::radiance(float u, float v, const SampledWavelengths& lambda) const {
  if (rgb_.empty()) return SampledSpectrum(0.0f);
  const Footprint fp = footprint(u, v);
  float t[kSpectrumSamples];
  for (int i = 0; i < kSpectrumSamples; ++i) t[i] = (lambda[i] - kLambdaMin) / (kLambdaMax - kLambdaMin);
  SampledSpectrum shape(0.0f);
  for (int n = 0; n < 4; ++n) {
    const std::array<float, 4>& s = spectra_[fp.k[n]];
    const float w = fp.w[n] * s[3];
    if (w == 0) continue;
    for (int i = 0; i < kSpectrumSamples; ++i) shape[i] += w * sigmoid((s[0] * t[i] + s[1]) * t[i] + s[2]);
  }
  for (int i = 0; i < kSpectrumSamples; ++i) shape[i] *= d65_unit_luminance(lambda[i]);
  return shape;
}

EnvironmentMap::UvSample EnvironmentMap::sample(float u0, float u1) const {
  UvSample s;
  if (distribution_.empty()) return s;
  distribution_.sample(u0, u1, &s.u, &s.v, &s.pdf);
  return s;
}

float EnvironmentMap::pdf(float u, float v) const {
  if (distribution_.empty()) return 0;
  return distribution_.pdf(u - std::floor(u), std::clamp(v, 0.0f, std::nextafter(1.0f, 0.0f)));
}

float EnvironmentMap::solid_angle_pdf(float pdf_uv, float v) {
  const float sin_t = std::sin(kPiF * v);
  return sin_t > 0 ? pdf_uv / (2 * kPiF * kPiF * sin_t) : 0.0f;
}

}  // namespace helix::render
