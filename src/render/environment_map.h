#pragma once
// A lat-long HDR environment map, looked up filtered and uplifted to spectra as every
// other colour of the renderer is.
//
// Mapping (the environment light's, unchanged): row 0 is up (+z); u = phi / (2 pi) with
// phi = atan2(y, x) - rotation, v = theta / pi. Texel (i, j) covers
// [i / W, (i + 1) / W) x [j / H, (j + 1) / H) and its value sits at the cell's centre.
//
// Filtering: bilinear between texel centres, wrapping in u (the seam phi = 0 is
// continuous) and clamping in v (constant within half a texel of the poles). Background
// pixels of the catalog renders magnify the 1024 x 512 Blender HDRIs about 10x, which is
// the case bilinear filtering fixes; a MIP pyramid (minification) would need ray
// footprints the integrator does not carry.
//
// Uplift: each texel becomes an RgbIlluminantSpectrum, scale * S(c0 t^2 + c1 t + c2) *
// D65 with scale = 2 max(r, g, b) (Jakob & Hanika 2019, see helix/render/color.h), its
// coefficients read from RgbIlluminantTable (below) instead of fitted per texel. The
// radiance between texels is the bilinear mix of the four texels' spectra with the same
// weights as rgb(): the RGB projection is linear, so the projection of radiance() is the
// bilinear mix of the texels' projections and equals rgb() up to the per-texel uplift
// error (measured in tests/render/environment_map_test.cpp).
//
// Sampling: piecewise constant over texel cells, proportional to the exact integral of
// the bilinear luminance over the cell times sin(theta) at the cell's centre. The
// filtered function is continuous and >= 0, so wherever rgb() > 0 the cell integral and
// hence pdf() are > 0 (a bright texel's light spreads half a texel into its neighbours,
// and they are sampled there).
//
// For the environment light: load(path, tint * intensity) once; then
//   emitted(d):  (u, v) = uv_from_direction(d), L = radiance(u, v, lambda);
//   sample(u2):  s = sample(u2.x, u2.y), wi = direction_from_uv(s.u, s.v),
//                pdf = solid_angle_pdf(s.pdf, s.v), L = radiance(s.u, s.v, lambda)
//                (no sample when that pdf is 0, at a pole);
//   pdf(d):      solid_angle_pdf(pdf(u, v), v);
//   power:       average_luminance() (times 4 pi for the radiant power of the sphere).
// The rotation stays in the light's uv mapping; this class only sees (u, v).
#include <array>
#include <string>
#include <vector>

#include "distribution.h"
#include "helix/core/color.h"
#include "helix/render/spectrum.h"

namespace helix::render {

/// Sigmoid-polynomial coefficients for emission colours, tabulated: the reflectance
/// shape of RgbIlluminantSpectrum(rgb) is the fit to rgb / (2 max), whose largest
/// component is 1/2, so the table is two-dimensional: for each choice of the largest
/// channel m, a kResolution^2 grid over the two ratios a = c[m+1] / c[m] and
/// b = c[m+2] / c[m] (channels mod 3), spaced as x = (k / (N - 1))^2 to resolve the
/// saturated edge where the coefficients grow fast. Solved by Levenberg-Marquardt with
/// continuation from the grey corner (a = b = 1, coefficients 0) across the grid (the
/// construction of Jakob & Hanika's table, sec. 4, here over the illuminant's 2D
/// domain), once per process, in parallel (0.1-0.4 s on 2 busy cores; load() overlaps
/// it with reading the file). Lookups interpolate the coefficients bilinearly; the
/// RGB they project to is within 2e-4 (relative to the largest component) of the
/// target, against 2e-6 for RgbReflectanceSpectrum::fit, which costs ~0.1-1 ms a colour.
class RgbIlluminantTable {
 public:
  static constexpr int kResolution = 64;
  /// The process-wide table, built on first use (thread-safe).
  static const RgbIlluminantTable& get();

  /// Coefficients (t-normalised as RgbReflectanceSpectrum's) of the shape of rgb
  /// (components clamped to >= 0; black gives the grey 1/2, which scale 0 multiplies).
  std::array<float, 3> coefficients(const Rgb& rgb) const;
  /// Largest linear-RGB residual of the solved grid points (a measure of the fit).
  float max_node_residual() const { return max_residual_; }

 private:
  RgbIlluminantTable();
  // [m][ia][ib] -> coefficients
  std::vector<std::array<float, 3>> c_;
  float max_residual_ = 0;
};

class EnvironmentMap {
 public:
  EnvironmentMap() = default;

  /// Read a lat-long map with OpenImageIO (any format it reads; 1 channel is grey, 3 or
  /// more are R, G, B). Texels are multiplied by `scale` (the light's tint * intensity)
  /// before the uplift; negative and non-finite texels become 0. Throws InputError
  /// naming `path` and the key "environment.map" if it cannot be read.
  static EnvironmentMap load(const std::string& path, const Rgb& scale = {1, 1, 1});
  /// From linear Rec.709 texels, row-major, row 0 = up (tests). Throws InputError if the
  /// count does not match width x height or a size is not positive.
  static EnvironmentMap from_texels(std::vector<Rgb> texels, int width, int height, const Rgb& scale = {1, 1, 1});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return rgb_.empty(); }
  /// Texel (i, j) after scaling and clean-up.
  Rgb texel(int i, int j) const { return rgb_[index(i, j)]; }

  /// Bilinear lookup; any u (wrapped to [0, 1)), v clamped to [0, 1].
  Rgb rgb(float u, float v) const;
  /// The uplifted radiance at (u, v) at the path's wavelengths (see the top of the file).
  SampledSpectrum radiance(float u, float v, const SampledWavelengths& lambda) const;

  struct UvSample {
    float u = 0, v = 0;
    float pdf = 0;  // density over [0, 1)^2 (du dv)
  };
  /// (u, v) from two uniform numbers in [0, 1); pdf > 0 always (an all-black map is
  /// sampled uniformly).
  UvSample sample(float u0, float u1) const;
  /// Density over [0, 1)^2 of sample().
  float pdf(float u, float v) const;

  /// The solid-angle density of a lat-long direction sampled with pdf_uv at v:
  /// d omega = 2 pi^2 sin(theta) du dv, theta = pi v. Returns 0 at the poles.
  static float solid_angle_pdf(float pdf_uv, float v);
  /// Mean luminance over the sphere, integral of Y(rgb()) d omega / (4 pi), from the
  /// cell integrals (for light selection by power).
  float average_luminance() const { return average_luminance_; }

 private:
  void build(std::vector<Rgb> texels, int width, int height, const Rgb& scale);
  void build_uplift();
  void build_distribution();
  std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(width_) + std::size_t(i); }
  struct Footprint {  // the four texels of a bilinear lookup and their weights
    std::size_t k[4];
    float w[4];
  };
  Footprint footprint(float u, float v) const;

  int width_ = 0, height_ = 0;
  std::vector<Rgb> rgb_;
  std::vector<std::array<float, 4>> spectra_;  // c0, c1, c2, scale per texel
  Distribution2D distribution_;
  float average_luminance_ = 0;
};

}  // namespace helix::render
