#pragma once
// A feature-guided Monte Carlo denoiser for Helix renders: NFOR, after Bitterli, Rousselle,
// Moon, Iglesias-Guitian, Adler, Mitchell, Jarosz and Novak, "Nonlinearly Weighted
// First-order Regression for Denoising Monte Carlo Renderings", Computer Graphics Forum
// 35(4), 2016 (EGSR). Written here from the paper.
//
// The pipeline (one file each in src/denoise):
//   inputs.cpp            read and check the channels of a Helix EXR (the contract below)
//   outliers.cpp          find fireflies in each half buffer against the other half and
//                         the neighbourhood, and repair them before any filtering
//   feature_prefilter.cpp NL-means on albedo, normal and depth with their variances
//   nlm_weights.cpp       the NL-means weights (Rousselle et al. 2012 patch distance) that
//                         the prefilter and the regression share, with the id guard
//   regression.cpp        weighted first-order regression on the features, cross-filtered:
//                         half 0 with weights from half 1 and the other way round
//   selection.cpp         per-pixel choice between filter bandwidths by Stein's unbiased
//                         risk estimate, from the regression's leverage
//
// Where this differs from the paper: the features have no half buffers of their own, so
// they are prefiltered by plain (not cross) NL-means; the regression window is 11x11 and
// windows are fitted at every second pixel in x and y (DenoiseOptions::fit_stride) to
// meet the time budget at 1600x1000; the normal equations get a small relative ridge;
// the error estimate for selection is SURE, which is exact for a filter that is linear
// in the half it filters; fireflies are repaired before filtering (outliers.h).
//
// Input channels (all required unless marked):
//   R G B [A]                           beauty (mean of all samples), linear Rec.709
//   half0.R half0.G half0.B             mean of the even-indexed samples
//   half1.R half1.G half1.B             mean of the odd-indexed samples
//   variance.R variance.G variance.B    variance of the pixel mean
//   albedo.R albedo.G albedo.B, N.X N.Y N.Z, Z (1e10 where nothing is hit)
//   variance.albedo variance.N variance.Z   scalar variance of each feature's mean
//   id.element id.material              first-hit ids, -1 = none
// Weights between two pixels whose id.element or id.material differ are exactly zero, so
// nothing is blended across a wire boundary or a change of material.
//
// Output: R G B = denoised, A = the input's alpha, noisy.R noisy.G noisy.B noisy.A = the
// input's beauty; every other channel and the metadata are kept. Deterministic: the
// result is bit-identical for any number of threads.
#include <string>
#include <vector>

#include "helix/image/image.h"

namespace helix::denoise {

struct DenoiseOptions {
  int threads = 0;               // worker threads; 0 = all cores
  int window_radius = 5;         // regression window: (2r+1)^2 pixels
  int patch_radius = 3;          // NL-means patch: (2f+1)^2 pixels
  /// NL-means bandwidths k of the candidate filters; selection.cpp chooses per pixel.
  /// (Measured on scenes/default.toml: 0.5 and 0.7 beat 0.5 and 1.0, whose wider filter
  /// blurs wire detail, and either one alone.)
  std::vector<float> bandwidths = {0.5f, 0.7f};
  /// Each prediction is averaged over every regression window that covers the pixel
  /// (the collaborative reconstruction NFOR takes from Moon et al. 2014).
  bool collaborative = true;
  /// With collaborative reconstruction, fit windows at every stride-th pixel in x and y
  /// only (each pixel is still predicted by about (2r+1)^2 / stride^2 windows); 1 = all.
  int fit_stride = 2;
  /// Ridge term of the regression, relative to the (Jacobi-scaled) normal equations.
  float ridge = 1e-3f;
  /// A half-buffer value is a firefly when its luminance exceeds this many times the
  /// larger of the other half at the pixel and the robust maximum of its neighbourhood.
  float firefly_factor = 4.0f;
  // Switches for tests and negative controls; leave them on.
  bool use_ids = true;        // zero weight across id.element / id.material boundaries
  bool repair_fireflies = true;
  bool prefilter_features = true;  // NL-means on albedo, normal and depth first
};

struct DenoiseStats {
  std::size_t fireflies = 0;   // half-buffer pixels repaired as outliers
  double time_s = 0.0;
};

/// The channels the denoiser reads (beauty alpha is optional and not listed).
const std::vector<std::string>& required_channels();

/// Throws helix::InputError naming `source` (the file) and every required channel the
/// image lacks, or a size of zero.
void check_inputs(const image::Image& image, const std::string& source);

/// Denoises a Helix render (see the channel contract above). Throws helix::InputError
/// through check_inputs. Never produces NaN or Inf from finite input.
image::Image denoise(const image::Image& image, const DenoiseOptions& options = {},
                     const std::string& source = "image", DenoiseStats* stats = nullptr);

}  // namespace helix::denoise
