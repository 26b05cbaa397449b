#pragma once
// Error estimates from two parts of each pixel's samples, used by adaptive sampling and
// by the variance AOV: its newest power-of-two block of sample indices and the block
// before it (film_sums.h says why not the even and odd half buffers). A single pixel's
// difference of the two is a one-degree-of-freedom estimate, far too noisy to stop a
// pixel on; as Dammertz et al. ("A Hierarchical Automatic Stopping Condition for Monte
// Carlo Global Illumination", WSCG 2010) and Cycles do, the error is pooled over a
// window, and a pixel stops only when every pixel of its neighbourhood has converged.
//
// Where the samples go: a pixel of squared relative error e^2 after N samples loses
// about e^2 / N of it per further sample. Stopping a pixel once its error is below a
// fixed threshold spends as many samples as uniform sampling for the same mean error
// (N ~ e^2 everywhere); stopping it once that gain is below a fixed value lambda gives
// N ~ e, the allocation that minimises the image's mean squared relative error for a
// given number of samples. So the threshold tau is read as: a pixel at min_spp stops
// at relative error tau, one with k times more samples at sqrt(k) tau.
#include <vector>

#include "film.h"

namespace helix::render {

/// What the sampling loop knows of a pixel besides its sums.
struct PixelProgress {
  bool converged = false;  // takes no more samples
  bool resting = false;    // takes none in the current round (time-limited adaptivity)
};

/// Variance of a pixel's mean radiance in channel c from its split into the newest
/// block of samples (b of them, mean m_b) and those before it (a, m_a):
/// (m_a - m_b)^2 / (n (1/a + 1/b)), exact in expectation for i.i.d. samples, and for
/// Sobol points following their faster convergence.
double split_variance(const PixelSums& p, int c);

/// Expected loss of squared relative error per further sample, e^2 / N, with e^2 the
/// pixel's i.i.d. luminance variance (many degrees of freedom) scaled by the 5x5-window
/// ratio of the split estimate to it, relative to max(Y, ~0.1)^2; dilated to the
/// 3x3 neighbourhood's largest (so that no pixel rests while its neighbours are noisy).
std::vector<double> marginal_gain(const std::vector<PixelSums>& pixels, int width, int height);

/// Marks pixels converged when they have at least min_spp samples and a marginal gain
/// below threshold^2 / min_spp (see the top of the file).
void update_convergence(const std::vector<PixelSums>& pixels, std::vector<PixelProgress>& progress, int width,
                        int height, double threshold, std::uint32_t min_spp);

/// Time-limited rendering without a threshold: for the next round, rest every pixel
/// whose marginal gain is below the median, so the samples go where the error is.
void rest_quiet_half(const std::vector<PixelSums>& pixels, std::vector<PixelProgress>& progress, int width,
                     int height);

/// Per-pixel variance of the mean for channel c: the i.i.d. estimate (many degrees of
/// freedom, but too large for Owen-scrambled Sobol points) times the ratio of the
/// split estimate to it pooled over a 5x5 window (the efficiency of the sampler there).
std::vector<float> pixel_variance(const std::vector<PixelSums>& pixels, int width, int height, int c);

}  // namespace helix::render
