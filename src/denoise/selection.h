#pragma once
// Selection between candidate filters (NFOR section 4.3). Each candidate filtered both
// halves: a = half 0 filtered with weights from half 1, b the other way round. Since the
// halves are independent, the squared difference of a filtered half from the *other*
// unfiltered half, less that half's variance, estimates the filtered half's error:
//
//   MSE(a) ~ (a - h1)^2 - Var(h1),   MSE(b) ~ (b - h0)^2 - Var(h0).
//
// That estimate is unbiased but noisy, so it is averaged over an id-guarded 7x7
// neighbourhood before each pixel takes the candidate with the smallest error; the
// output is the mean (a + b) / 2 of the chosen candidate's two filtered halves.
#include <vector>

#include "planes.h"

namespace helix::denoise {

struct Candidate {
  Planes a, b;  // 3 channels each
};

Planes select_candidates(const std::vector<Candidate>& candidates, const Planes (&half)[2],
                         const Planes& half_variance, const IdKeys& ids);

}  // namespace helix::denoise
