#pragma once
// Selection between candidate filters (NFOR chooses between filter parameters per
// pixel from an error estimate). Each candidate filtered both halves: a = half 0 with
// weights from half 1, b the other way round. Given the other half, each is linear in
// the half it filters, a = H h0, so Stein's unbiased risk estimate (SURE; as in Li, Wu
// and Chuang 2012) is exact for it:
//
//   MSE(a)(p) ~ (a(p) - h0(p))^2 - Var(h0)(p) + 2 Var(h0)(p) H_pp
//
// with the leverage H_pp from regression.cpp. (Comparing a with the other half h1
// instead, as a first version here did, is biased: a's weights were computed from h1.
// It picked the wide bandwidth far too often.) The estimate is noisy, so it is summed
// over an id-guarded 7x7 neighbourhood before each pixel takes the candidate with the
// smallest error; the output is the mean (a + b) / 2 of the chosen candidate's halves.
#include <vector>

#include "planes.h"
#include "regression.h"

namespace helix::denoise {

struct Candidate {
  Filtered a, b;
};

Planes select_candidates(const std::vector<Candidate>& candidates, const Planes (&half)[2],
                         const Planes& half_variance, const IdKeys& ids);

}  // namespace helix::denoise
