#include "helix/render/color.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace helix::render {
namespace {

#include "cie_tables.inc"

// Linear interpolation in a 5 nm table; 0 outside [360, 830] nm.
template <class Get>
float table_lookup(float lambda_nm, Get get) {
  const float x = (lambda_nm - kCieFirstNm) / kCieStepNm;
  if (!(x >= 0) || x > kCieCount - 1) return 0;
  const int i = std::min(static_cast<int>(x), kCieCount - 2);
  const float t = x - static_cast<float>(i);
  return (1 - t) * get(i) + t * get(i + 1);
}

using Matrix3 = std::array<std::array<double, 3>, 3>;

Matrix3 inverse(const Matrix3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Matrix3 r;
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return r;
}

struct ColorConstants {
  double y_integral = 0;
  double d65_luminance = 0;  // integral D65 * ybar / y_integral
  Xyz white;                 // of D65 / d65_luminance
  Matrix3 rgb_to_xyz{}, xyz_to_rgb{};
};

ColorConstants compute_constants() {
  ColorConstants c;
  double y = 0, dx = 0, dy = 0, dz = 0;
  for (int l = 360; l <= 830; ++l) {
    const float lambda = static_cast<float>(l);
    const double w = (l == 360 || l == 830) ? 0.5 : 1.0;
    y += w * cie_y(lambda);
    const double d = w * cie_d65(lambda);
    dx += d * cie_x(lambda);
    dy += d * cie_y(lambda);
    dz += d * cie_z(lambda);
  }
  c.y_integral = y;
  c.d65_luminance = dy / y;
  c.white = {static_cast<float>(dx / dy), 1.0f, static_cast<float>(dz / dy)};
  // Rec.709 primaries (ITU-R BT.709-6): chromaticities of R, G, B.
  const double xy[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
  Matrix3 p;
  for (int j = 0; j < 3; ++j) {
    p[0][j] = xy[j][0] / xy[j][1];
    p[1][j] = 1;
    p[2][j] = (1 - xy[j][0] - xy[j][1]) / xy[j][1];
  }
  // Scale the primaries so that RGB (1,1,1) is the white point.
  const Matrix3 pi = inverse(p);
  const double w[3] = {dx / dy, 1.0, dz / dy};
  double s[3];
  for (int i = 0; i < 3; ++i) s[i] = pi[i][0] * w[0] + pi[i][1] * w[1] + pi[i][2] * w[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.rgb_to_xyz[i][j] = p[i][j] * s[j];
  c.xyz_to_rgb = inverse(c.rgb_to_xyz);
  return c;
}

const ColorConstants& constants() {
  static const ColorConstants c = compute_constants();  // immutable, computed once
  return c;
}

}  // namespace

float cie_x(float l) { return table_lookup(l, [](int i) { return kCie1931[i][0]; }); }
float cie_y(float l) { return table_lookup(l, [](int i) { return kCie1931[i][1]; }); }
float cie_z(float l) { return table_lookup(l, [](int i) { return kCie1931[i][2]; }); }
float cie_d65(float l) { return table_lookup(l, [](int i) { return kCieD65[i]; }); }
float cie_y_integral() { return static_cast<float>(constants().y_integral); }
float d65_unit_luminance(float l) {
  static const float inverse_luminance = static_cast<float>(1 / constants().d65_luminance);  // computed once
  return cie_d65(l) * inverse_luminance;
}
Xyz d65_white_xyz() { return constants().white; }

SampledSpectrum sample_cie_x(const SampledWavelengths& w) { return {cie_x(w[0]), cie_x(w[1]), cie_x(w[2]), cie_x(w[3])}; }
SampledSpectrum sample_cie_y(const SampledWavelengths& w) { return {cie_y(w[0]), cie_y(w[1]), cie_y(w[2]), cie_y(w[3])}; }
SampledSpectrum sample_cie_z(const SampledWavelengths& w) { return {cie_z(w[0]), cie_z(w[1]), cie_z(w[2]), cie_z(w[3])}; }

Rgb xyz_to_linear_rec709(const Xyz& c) {
  const Matrix3& m = constants().xyz_to_rgb;
  const double v[3] = {c.x, c.y, c.z};
  float r[3];
  for (int i = 0; i < 3; ++i) r[i] = static_cast<float>(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
  return {r[0], r[1], r[2]};
}

Xyz linear_rec709_to_xyz(const Rgb& c) {
  const Matrix3& m = constants().rgb_to_xyz;
  const double v[3] = {c.r, c.g, c.b};
  float r[3];
  for (int i = 0; i < 3; ++i) r[i] = static_cast<float>(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
  return {r[0], r[1], r[2]};
}

Xyz to_xyz(const SampledSpectrum& L, const SampledWavelengths& lambda) {
  const SampledSpectrum x = sample_cie_x(lambda), y = sample_cie_y(lambda), z = sample_cie_z(lambda);
  float sx = 0, sy = 0, sz = 0;
  for (int i = 0; i < kSpectrumSamples; ++i) {
    if (lambda.pdf[i] == 0) continue;
    const float w = L[i] / lambda.pdf[i];
    sx += w * x[i];
    sy += w * y[i];
    sz += w * z[i];
  }
  const float norm = 1.0f / (kSpectrumSamples * cie_y_integral());
  return {sx * norm, sy * norm, sz * norm};
}

Rgb to_rgb(const SampledSpectrum& L, const SampledWavelengths& lambda) {
  return xyz_to_linear_rec709(to_xyz(L, lambda));
}

float luminance(const SampledSpectrum& L, const SampledWavelengths& lambda) { return to_xyz(L, lambda).y; }

// ---------------------------------------------------------------- wavelength sampling

namespace {

/// D65 x (|r| + |g| + |b|) on 1 nm bins, normalised to a pdf, with its CDF.
struct RgbWavelengthTable {
  static constexpr int kBins = int(kLambdaMax - kLambdaMin);
  static constexpr double kSensitivityWeight = 0.6;
  std::array<float, kBins> pdf{};
  std::array<double, kBins + 1> cdf{};
  RgbWavelengthTable() {
    const Matrix3& m = constants().xyz_to_rgb;
    double total = 0;
    for (int i = 0; i < kBins; ++i) {
      double f = 0;
      for (int k = 0; k < 4; ++k) {  // average over the bin
        const float l = kLambdaMin + float(i) + (float(k) + 0.5f) / 4;
        const double xyz[3] = {cie_x(l), cie_y(l), cie_z(l)};
        double sensitivity = 0;
        for (int c = 0; c < 3; ++c) sensitivity += std::abs(m[c][0] * xyz[0] + m[c][1] * xyz[1] + m[c][2] * xyz[2]);
        f += cie_d65(l) * sensitivity / 4;
      }
      pdf[std::size_t(i)] = float(f);
      total += f;
    }
    // A floor keeps the tails samplable (their contribution is bounded by it).
    const double floor = 1e-4 * total / kBins;
    total = 0;
    for (float& p : pdf) {
      p = float(std::max(double(p), floor));
      total += p;
    }
    for (int i = 0; i < kBins; ++i) {
      // Mixed with the luminance-shaped density: saturated reflectances (copper's dark
      // blue) then keep the precision of their bright channel.
      const float visible = visible_wavelength_pdf(kLambdaMin + float(i) + 0.5f);
      pdf[std::size_t(i)] = float(kSensitivityWeight * pdf[std::size_t(i)] / total + (1 - kSensitivityWeight) * visible);
      cdf[std::size_t(i) + 1] = cdf[std::size_t(i)] + pdf[std::size_t(i)];
    }
    cdf[kBins] = 1;
    build_guide();
  }
  // guide[j]: the bin holding u = j / kGuide, where a sample's search starts.
  static constexpr int kGuide = 512;
  std::array<std::uint16_t, kGuide + 1> guide{};
  void build_guide() {
    int bin = 0;
    for (int j = 0; j <= kGuide; ++j) {
      while (bin + 1 < kBins && cdf[std::size_t(bin) + 1] <= double(j) / kGuide) ++bin;
      guide[std::size_t(j)] = std::uint16_t(bin);
    }
  }
  struct Sample {
    float lambda, pdf;
  };
  Sample sample(float u) const {
    int i = guide[std::min<std::size_t>(kGuide, std::size_t(u * kGuide))];
    while (i + 1 < kBins && cdf[std::size_t(i) + 1] <= double(u)) ++i;
    const double t = (double(u) - cdf[std::size_t(i)]) / std::max(1e-30, double(pdf[std::size_t(i)]));
    const float lambda = std::clamp(kLambdaMin + float(i) + float(std::clamp(t, 0.0, 1.0)), kLambdaMin, kLambdaMax);
    // The bin's density, as rgb_wavelength_pdf(lambda) gives it (lambda = kLambdaMax
    // is in the last bin there too).
    return {lambda, pdf[std::size_t(std::min(int(lambda - kLambdaMin), kBins - 1))]};
  }
};

const RgbWavelengthTable& rgb_wavelength_table() {
  static const RgbWavelengthTable table;  // immutable, computed once
  return table;
}

}  // namespace

float rgb_wavelength_pdf(float lambda_nm) {
  if (!(lambda_nm >= kLambdaMin && lambda_nm <= kLambdaMax)) return 0;
  const int i = std::min(int(lambda_nm - kLambdaMin), RgbWavelengthTable::kBins - 1);
  return rgb_wavelength_table().pdf[std::size_t(i)];
}

SampledWavelengths sample_rgb_wavelengths(float u) {
  const RgbWavelengthTable& table = rgb_wavelength_table();
  SampledWavelengths s;
  for (int i = 0; i < kSpectrumSamples; ++i) {
    float up = u + static_cast<float>(i) / kSpectrumSamples;
    if (up >= 1) up -= 1;
    const auto [lambda, pdf] = table.sample(up);
    s.lambda[i] = lambda;
    s.pdf[i] = pdf;
  }
  return s;
}

// ---------------------------------------------------------------- RGB uplift

namespace {

float sigmoid(float x) {
  if (std::isinf(x)) return x > 0 ? 1.0f : 0.0f;
  return 0.5f + x / (2 * std::sqrt(1 + x * x));
}

float normalized_wavelength(float lambda_nm) { return (lambda_nm - kLambdaMin) / (kLambdaMax - kLambdaMin); }

// Quadrature for the fit: RGB of a reflectance s under D65 = sum_i s(t_i) w_i, with
// w_i = M_xyz->rgb * cmf(lambda_i) * D65(lambda_i) * dlambda / integral(D65 ybar).
struct FitQuadrature {
  static constexpr int kCount = 471;  // 360..830 nm, 1 nm
  std::array<float, kCount> t{};
  std::array<std::array<double, 3>, kCount> w{};
};

FitQuadrature compute_fit_quadrature() {
  FitQuadrature q;
  const ColorConstants& c = constants();
  const double norm = 1.0 / (c.y_integral * c.d65_luminance);
  for (int i = 0; i < FitQuadrature::kCount; ++i) {
    const float lambda = static_cast<float>(360 + i);
    q.t[i] = normalized_wavelength(lambda);
    const double dw = ((i == 0 || i == FitQuadrature::kCount - 1) ? 0.5 : 1.0) * cie_d65(lambda) * norm;
    const double xyz[3] = {cie_x(lambda) * dw, cie_y(lambda) * dw, cie_z(lambda) * dw};
    for (int k = 0; k < 3; ++k)
      q.w[i][k] = c.xyz_to_rgb[k][0] * xyz[0] + c.xyz_to_rgb[k][1] * xyz[1] + c.xyz_to_rgb[k][2] * xyz[2];
  }
  return q;
}

const FitQuadrature& fit_quadrature() {
  static const FitQuadrature q = compute_fit_quadrature();  // immutable, computed once
  return q;
}

// Residual rgb(c) - target and its Jacobian d rgb / d c.
void residual_and_jacobian(const std::array<double, 3>& c, const std::array<double, 3>& target,
                           double r[3], double J[3][3]) {
  const FitQuadrature& q = fit_quadrature();
  for (int k = 0; k < 3; ++k) {
    r[k] = -target[k];
    for (int j = 0; j < 3; ++j) J[k][j] = 0;
  }
  for (int i = 0; i < FitQuadrature::kCount; ++i) {
    const double t = q.t[i];
    const double x = (c[0] * t + c[1]) * t + c[2];
    const double root = std::sqrt(1 + x * x);
    const double s = 0.5 + x / (2 * root);
    const double ds = 1 / (2 * root * root * root);  // dS/dx
    const double dx[3] = {t * t, t, 1};
    for (int k = 0; k < 3; ++k) {
      r[k] += s * q.w[i][k];
      for (int j = 0; j < 3; ++j) J[k][j] += ds * dx[j] * q.w[i][k];
    }
  }
}

// Levenberg-Marquardt iterations on the 3x3 system; returns the final |residual|.
double solve_coefficients(std::array<double, 3>& c, const std::array<double, 3>& target, int max_iterations) {
  double r[3], J[3][3];
  residual_and_jacobian(c, target, r, J);
  double err = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double mu = 1e-6;
  for (int it = 0; it < max_iterations && err > 1e-7; ++it) {
    // Normal equations (J^T J + mu diag(J^T J)) delta = -J^T r.
    Matrix3 A;
    double g[3];
    for (int a = 0; a < 3; ++a) {
      g[a] = 0;
      for (int k = 0; k < 3; ++k) g[a] += J[k][a] * r[k];
      for (int b = 0; b < 3; ++b) {
        A[a][b] = 0;
        for (int k = 0; k < 3; ++k) A[a][b] += J[k][a] * J[k][b];
      }
    }
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Matrix3 Ad = A;
      for (int a = 0; a < 3; ++a) Ad[a][a] *= 1 + mu;
      const Matrix3 inv = inverse(Ad);
      std::array<double, 3> trial = c;
      for (int a = 0; a < 3; ++a) trial[a] -= inv[a][0] * g[0] + inv[a][1] * g[1] + inv[a][2] * g[2];
      double rt[3], Jt[3][3];
      residual_and_jacobian(trial, target, rt, Jt);
      const double et = std::sqrt(rt[0] * rt[0] + rt[1] * rt[1] + rt[2] * rt[2]);
      if (std::isfinite(et) && et < err) {
        c = trial;
        err = et;
        for (int k = 0; k < 3; ++k) {
          r[k] = rt[k];
          for (int j = 0; j < 3; ++j) J[k][j] = Jt[k][j];
        }
        mu = std::max(mu * 0.1, 1e-9);
        improved = true;
      } else {
        mu *= 10;
      }
    }
    if (!improved) break;
  }
  return err;
}

}  // namespace

RgbReflectanceSpectrum RgbReflectanceSpectrum::from_coefficients(const std::array<float, 3>& c) {
  RgbReflectanceSpectrum s;
  s.c_ = c;
  return s;
}

RgbReflectanceSpectrum RgbReflectanceSpectrum::fit(const Rgb& albedo) {
  const double rgb[3] = {std::clamp(double(albedo.r), 0.0, 1.0), std::clamp(double(albedo.g), 0.0, 1.0),
                         std::clamp(double(albedo.b), 0.0, 1.0)};
  if (!(rgb[0] == rgb[0]) || !(rgb[1] == rgb[1]) || !(rgb[2] == rgb[2])) return {};  // NaN input: black
  // A grey is a constant spectrum: S(c2) = m in closed form (+-inf at 0 and 1).
  auto grey_coefficient = [](double m) {
    if (m <= 0) return -double(INFINITY);
    if (m >= 1) return double(INFINITY);
    return (m - 0.5) / std::sqrt(m * (1 - m));
  };
  if (rgb[0] == rgb[1] && rgb[1] == rgb[2])
    return from_coefficients({0, 0, static_cast<float>(grey_coefficient(rgb[0]))});

  // Continuation: walk from a grey of the same mean (clamped inside (0, 1)) to the
  // target, solving at each step from the previous solution (as the paper does
  // across its table, here along one line).
  const double mean = std::clamp((rgb[0] + rgb[1] + rgb[2]) / 3, 0.02, 0.98);
  std::array<double, 3> c{0, 0, grey_coefficient(mean)};
  constexpr int kSteps = 16;
  for (int s = 1; s <= kSteps; ++s) {
    const double f = double(s) / kSteps;
    const std::array<double, 3> target{mean + f * (rgb[0] - mean), mean + f * (rgb[1] - mean),
                                       mean + f * (rgb[2] - mean)};
    solve_coefficients(c, target, s == kSteps ? 200 : 30);
  }
  return from_coefficients({static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])});
}

float RgbReflectanceSpectrum::operator()(float lambda_nm) const {
  const float t = normalized_wavelength(lambda_nm);
  return sigmoid((c_[0] * t + c_[1]) * t + c_[2]);
}

SampledSpectrum RgbReflectanceSpectrum::sample(const SampledWavelengths& lambda) const {
  SampledSpectrum s;
  for (int i = 0; i < kSpectrumSamples; ++i) s[i] = (*this)(lambda[i]);
  return s;
}

Rgb RgbReflectanceSpectrum::project() const {
  const FitQuadrature& q = fit_quadrature();
  double rgb[3] = {0, 0, 0};
  for (int i = 0; i < FitQuadrature::kCount; ++i) {
    const double t = q.t[i];
    const double s = sigmoid(static_cast<float>((c_[0] * t + c_[1]) * t + c_[2]));
    for (int k = 0; k < 3; ++k) rgb[k] += s * q.w[i][k];
  }
  return {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
}

RgbIlluminantSpectrum::RgbIlluminantSpectrum(const Rgb& rgb) {
  const float m = std::max({rgb.r, rgb.g, rgb.b, 0.0f});
  scale_ = 2 * m;
  if (scale_ > 0) shape_ = RgbReflectanceSpectrum::fit(Rgb{rgb.r / scale_, rgb.g / scale_, rgb.b / scale_});
}

float RgbIlluminantSpectrum::operator()(float lambda_nm) const {
  return scale_ * shape_(lambda_nm) * d65_unit_luminance(lambda_nm);
}

SampledSpectrum RgbIlluminantSpectrum::sample(const SampledWavelengths& lambda) const {
  SampledSpectrum s;
  for (int i = 0; i < kSpectrumSamples; ++i) s[i] = (*this)(lambda[i]);
  return s;
}

// ---------------------------------------------------------------- CIELAB, CIEDE2000

Lab xyz_to_lab(const Xyz& xyz, const Xyz& white) {
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(xyz.x / white.x), fy = f(xyz.y / white.y), fz = f(xyz.z / white.z);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double delta_e_2000(const Lab& p, const Lab& q) {
  auto deg = [](double r) { return r * 180.0 / std::numbers::pi; };
  auto rad = [](double d) { return d * std::numbers::pi / 180.0; };
  const double c1 = std::hypot(p.a, p.b), c2 = std::hypot(q.a, q.b);
  const double c_mean = (c1 + c2) / 2;
  const double c7 = std::pow(c_mean, 7);
  const double g = 0.5 * (1 - std::sqrt(c7 / (c7 + std::pow(25.0, 7))));
  const double a1 = (1 + g) * p.a, a2 = (1 + g) * q.a;
  const double cp1 = std::hypot(a1, p.b), cp2 = std::hypot(a2, q.b);
  auto hue = [&](double b, double a) {
    if (b == 0 && a == 0) return 0.0;
    double h = deg(std::atan2(b, a));
    return h < 0 ? h + 360 : h;
  };
  const double h1 = hue(p.b, a1), h2 = hue(q.b, a2);
  const double dL = q.l - p.l, dC = cp2 - cp1;
  double dh = 0;
  if (cp1 * cp2 != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double dH = 2 * std::sqrt(cp1 * cp2) * std::sin(rad(dh) / 2);
  const double L_mean = (p.l + q.l) / 2, Cp_mean = (cp1 + cp2) / 2;
  double h_mean = h1 + h2;
  if (cp1 * cp2 != 0) {
    if (std::abs(h1 - h2) <= 180) h_mean = (h1 + h2) / 2;
    else if (h1 + h2 < 360) h_mean = (h1 + h2 + 360) / 2;
    else h_mean = (h1 + h2 - 360) / 2;
  }
  const double T = 1 - 0.17 * std::cos(rad(h_mean - 30)) + 0.24 * std::cos(rad(2 * h_mean)) +
                   0.32 * std::cos(rad(3 * h_mean + 6)) - 0.20 * std::cos(rad(4 * h_mean - 63));
  const double d_theta = 30 * std::exp(-std::pow((h_mean - 275) / 25, 2));
  const double cp7 = std::pow(Cp_mean, 7);
  const double Rc = 2 * std::sqrt(cp7 / (cp7 + std::pow(25.0, 7)));
  const double l50 = (L_mean - 50) * (L_mean - 50);
  const double Sl = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  const double Sc = 1 + 0.045 * Cp_mean;
  const double Sh = 1 + 0.015 * Cp_mean * T;
  const double Rt = -std::sin(rad(2 * d_theta)) * Rc;
  return std::sqrt((dL / Sl) * (dL / Sl) + (dC / Sc) * (dC / Sc) + (dH / Sh) * (dH / Sh) +
                   Rt * (dC / Sc) * (dH / Sh));
}

}  // namespace helix::render
