#pragma once
// Error estimates from the two half buffers (even- and odd-indexed samples of each
// pixel), used by adaptive sampling and by the variance AOV. A single pixel's
// half-buffer difference is a one-degree-of-freedom estimate, far too noisy to stop a
// pixel on; as Dammertz et al. ("A Hierarchical Automatic Stopping Condition for Monte
// Carlo Global Illumination", WSCG 2010) and Cycles do, the error is pooled over a
// window, and a pixel stops only when every pixel of its neighbourhood has converged.
#include <vector>

#include "film.h"

namespace helix::render {

/// Variance of a pixel's mean radiance in channel c from its half buffers:
/// (m_even - m_odd)^2 / (n (1/n_even + 1/n_odd)), exact in expectation for i.i.d.
/// samples, and following the faster convergence of stratified ones.
double half_buffer_variance(const PixelState& p, int c);

/// Relative standard error of a pixel's luminance, relative to max(Y, ~0.1): dark
/// tones are judged by their absolute error (they hide noise on a display).
double relative_error(const PixelState& p);

/// Marks pixels converged when they have at least min_spp samples and the windowed
/// error of every pixel in their 3x3 neighbourhood is below threshold.
void update_convergence(std::vector<PixelState>& pixels, int width, int height, double threshold,
                        std::uint32_t min_spp);

/// Per-pixel variance of the mean for channel c: the i.i.d. estimate (many degrees of
/// freedom, but too large for Owen-scrambled Sobol points) times the ratio of the
/// half-buffer estimate to it pooled over a 5x5 window (the efficiency of the sampler
/// there).
std::vector<float> pixel_variance(const std::vector<PixelState>& pixels, int width, int height, int c);

}  // namespace helix::render
