#pragma once
// Colour science for the spectral renderer: the CIE 1931 2-degree standard observer,
// the CIE D65 illuminant, XYZ <-> linear Rec.709, the Monte Carlo estimator that turns a
// path's SampledSpectrum into RGB, and RGB -> spectrum uplift by the sigmoid-polynomial
// method of Jakob & Hanika, "A Low-Dimensional Function Space for Efficient Spectral
// Upsampling", Computer Graphics Forum 38(2) (Eurographics 2019).
//
// Data tables (color.cpp): CIE 015:2018 "Colorimetry", 4th ed. — CIE 1931 2-degree
// colour-matching functions and the D65 relative spectral power distribution, 360-830 nm
// at 5 nm (as distributed by the CIE and the CVRL database, cvrl.org). Values between
// table entries are linearly interpolated; outside 360-830 nm they are 0.
#include <array>

#include "helix/core/color.h"
#include "helix/render/spectrum.h"

namespace helix::render {

struct Xyz {
  float x = 0, y = 0, z = 0;
};

/// CIE 1931 2-degree colour-matching functions and the D65 SPD (normalised to 100 at 560 nm).
float cie_x(float lambda_nm);
float cie_y(float lambda_nm);
float cie_z(float lambda_nm);
float cie_d65(float lambda_nm);
/// Integral of the y colour-matching function over 360-830 nm (of the interpolated table).
float cie_y_integral();
/// D65 scaled so that its luminance Y (= integral of D65 * ybar / cie_y_integral) is 1.
float d65_unit_luminance(float lambda_nm);

SampledSpectrum sample_cie_x(const SampledWavelengths& lambda);
SampledSpectrum sample_cie_y(const SampledWavelengths& lambda);
SampledSpectrum sample_cie_z(const SampledWavelengths& lambda);

/// Linear Rec.709 (sRGB primaries) <-> CIE XYZ. The matrix is built from the Rec.709
/// primary chromaticities and the white point of the D65 table above integrated against
/// the observer, so d65_unit_luminance maps exactly to RGB (1, 1, 1).
Rgb xyz_to_linear_rec709(const Xyz& xyz);
Xyz linear_rec709_to_xyz(const Rgb& rgb);
/// XYZ of d65_unit_luminance (Y = 1).
Xyz d65_white_xyz();

/// Monte Carlo estimate of the XYZ of radiance L carried at the path's wavelengths:
/// mean over i of L_i * cmf(lambda_i) / pdf_i, divided by cie_y_integral(). Wavelengths
/// with pdf 0 (terminated) contribute nothing.
Xyz to_xyz(const SampledSpectrum& L, const SampledWavelengths& lambda);
Rgb to_rgb(const SampledSpectrum& L, const SampledWavelengths& lambda);
/// Luminance Y of one sample (for Russian roulette, clamping, adaptive sampling).
float luminance(const SampledSpectrum& L, const SampledWavelengths& lambda);

/// Wavelengths for an RGB image: drawn from the mixture 0.6 p_rgb + 0.4 p_visible, where
/// p_rgb ~ D65(lambda) (|r(lambda)| + |g(lambda)| + |b(lambda)|) is the illuminant of
/// every light times the total sensitivity of the Rec.709 colour-matching functions
/// (r g b = CIE 1931 x y z mapped by xyz_to_linear_rec709), and p_visible is
/// visible_wavelength_pdf (luminance-shaped). Under D65 light each channel's estimate
/// L cmf / pdf then varies little; the luminance-shaped part keeps saturated colours
/// precise. Measured (spectrum_test, per-sample RGB variance): D65 white 0.083 against
/// 0.36 with p_visible alone, a copper-like reflectance 0.032 against 0.078.
/// Piecewise constant over 1 nm bins of [360, 830] nm; hero wavelength from u, the
/// others at the rotations u + i/N as in SampledWavelengths::sample_visible.
SampledWavelengths sample_rgb_wavelengths(float u);
float rgb_wavelength_pdf(float lambda_nm);

/// Reference projection by quadrature (1 nm steps over 360-830 nm):
/// XYZ = integral of s(lambda) * illuminant(lambda) * cmf / cie_y_integral.
template <class Spectrum>
Xyz integrate_xyz(const Spectrum& s);

// ---------------------------------------------------------------- RGB uplift

/// Sigmoid-polynomial spectrum s(lambda) = S(c0 t^2 + c1 t + c2), t = (lambda - 360) /
/// (830 - 360), S(x) = 1/2 + x / (2 sqrt(1 + x^2)) — always in (0, 1) (or exactly 0 / 1
/// for black / white, stored as the infinite limit).
class RgbReflectanceSpectrum {
 public:
  RgbReflectanceSpectrum() = default;  // black
  /// Fit the 3 coefficients to an albedo (clamped to [0, 1]) by Gauss-Newton
  /// (Levenberg-Marquardt damped) minimisation of the linear-RGB residual of the spectrum
  /// seen under D65, with continuation from the equal-energy grey of the same mean
  /// (solved in closed form) to the target. Exact per colour; costs ~0.1-1 ms, so call it
  /// once per material colour (Material does), not per shading point.
  static RgbReflectanceSpectrum fit(const Rgb& albedo);
  /// Construct from known coefficients (t-normalised, see above).
  static RgbReflectanceSpectrum from_coefficients(const std::array<float, 3>& c);

  float operator()(float lambda_nm) const;
  SampledSpectrum sample(const SampledWavelengths& lambda) const;
  const std::array<float, 3>& coefficients() const { return c_; }
  /// RGB of this reflectance under D65 (the fit's target), by quadrature.
  Rgb project() const;

 private:
  std::array<float, 3> c_{0, 0, -INFINITY};
};

/// Emission spectrum of an RGB colour: scale * reflectance-shape * D65 (unit luminance),
/// scale = 2 max(r, g, b), so that to_rgb of it returns the RGB (an RGB (1,1,1) light is
/// D65 and renders white).
class RgbIlluminantSpectrum {
 public:
  RgbIlluminantSpectrum() = default;
  explicit RgbIlluminantSpectrum(const Rgb& rgb);

  float operator()(float lambda_nm) const;
  SampledSpectrum sample(const SampledWavelengths& lambda) const;
  float scale() const { return scale_; }

 private:
  float scale_ = 0;
  RgbReflectanceSpectrum shape_;
};

// ---------------------------------------------------------------- colour difference

struct Lab {
  double l = 0, a = 0, b = 0;
};
/// CIE 1976 L*a*b* relative to a white (default: D65 with Y = 1).
Lab xyz_to_lab(const Xyz& xyz, const Xyz& white = d65_white_xyz());
/// CIEDE2000 colour difference, Sharma, Wu & Dalal, "The CIEDE2000 Color-Difference
/// Formula: Implementation Notes, Supplementary Test Data, and Mathematical
/// Observations", Color Res. Appl. 30(1), 2005 (kL = kC = kH = 1).
double delta_e_2000(const Lab& lab1, const Lab& lab2);

// ---------------------------------------------------------------- template

template <class Spectrum>
Xyz integrate_xyz(const Spectrum& s) {
  double x = 0, y = 0, z = 0;
  for (int l = 360; l <= 830; ++l) {
    const float lambda = static_cast<float>(l);
    const double w = (l == 360 || l == 830) ? 0.5 : 1.0;  // trapezoid rule, 1 nm
    const double v = w * s(lambda);
    x += v * cie_x(lambda);
    y += v * cie_y(lambda);
    z += v * cie_z(lambda);
  }
  const double norm = 1.0 / cie_y_integral();
  return {static_cast<float>(x * norm), static_cast<float>(y * norm), static_cast<float>(z * norm)};
}

}  // namespace helix::render
