// Sampler and pixel-filter tests: stratification of the Owen-scrambled Sobol points and
// chi-square tests of filter importance sampling.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "film.h"
#include "helix/core/rng.h"
#include "sampler.h"
#include "sampling_test_util.h"

namespace helix::render {
namespace {

TEST(RenderSampler, PairsAreZeroTwoNets) {
  // The first 2^m samples of every dimension pair have exactly one point in each
  // elementary interval of shape 2^-a x 2^-(m-a) (Owen scrambling preserves this).
  const int m = 8, n = 1 << m;
  for (std::uint64_t pixel : {0ull, 17ull, 123456ull}) {
    for (int dim = 0; dim < 4; ++dim) {
      std::vector<Sample2> pts;
      for (int i = 0; i < n; ++i) {
        SobolSampler s(42, pixel, std::uint32_t(i));
        for (int d = 0; d < dim; ++d) s.get_2d();
        pts.push_back(s.get_2d());
      }
      for (int a = 0; a <= m; ++a) {
        const int nx = 1 << a, ny = 1 << (m - a);
        std::set<int> cells;
        for (const Sample2& p : pts) cells.insert(int(p.x * nx) * ny + int(p.y * ny));
        EXPECT_EQ(int(cells.size()), n) << "pixel " << pixel << " dim " << dim << " a " << a;
      }
    }
  }
}

TEST(RenderSampler, TableDimensionOneMatchesTheGeneratorMatrix) {
  // The byte-table evaluation must equal the bit-by-bit XOR of generator columns for
  // every index, including indices with the top bits set (as scrambled indices have).
  std::uint64_t state = 0x1234;
  for (int i = 0; i < 100000; ++i) {
    state = mix_bits(state + 1);
    const auto index = static_cast<std::uint32_t>(state);
    ASSERT_EQ(sobol_dimension1(index), sobol_dimension1_reference(index)) << index;
  }
  for (std::uint32_t index : {0u, 1u, 255u, 256u, 0xffffffffu, 0x80000000u})
    EXPECT_EQ(sobol_dimension1(index), sobol_dimension1_reference(index)) << index;
}

TEST(RenderSampler, ValuesAreTheNestedScramblesOfTheSobolPoints) {
  // get_1d / get_2d skip bit reversals that cancel; they must give exactly the values of
  // the definition: Owen-scrambled index, then each Sobol dimension Owen-scrambled.
  for (std::uint32_t a = 0; a < 32; ++a)
    EXPECT_EQ(reverse_bits(1u << a), 1u << (31 - a)) << a;
  std::uint64_t state = 99;
  for (int trial = 0; trial < 20000; ++trial) {
    state = mix_bits(state + 1);
    const auto index = static_cast<std::uint32_t>(state >> 7);
    SobolSampler sampler(state, state >> 32, index);
    const std::uint32_t dimension = std::uint32_t(trial % 6);
    for (std::uint32_t d = 0; d < dimension; ++d) sampler.get_1d();
    const SobolSampler::Seeds s = sampler.seeds(dimension);
    const std::uint32_t scrambled = nested_uniform_scramble(index, s.index);
    const float x = fixed_to_float(nested_uniform_scramble(sobol_dimension0(scrambled), s.x));
    const float y = fixed_to_float(nested_uniform_scramble(sobol_dimension1(scrambled), s.y));
    if (trial % 2) {
      ASSERT_EQ(sampler.get_1d(), x) << trial;
    } else {
      const Sample2 p = sampler.get_2d();
      ASSERT_EQ(p.x, x) << trial;
      ASSERT_EQ(p.y, y) << trial;
    }
    ASSERT_EQ(sobol_dimension1_reversed(scrambled), reverse_bits(sobol_dimension1(scrambled)));
  }
}

TEST(RenderSampler, DecorrelatedAcrossPixelsAndDimensions) {
  SobolSampler a(1, 10, 0), b(1, 11, 0), c(2, 10, 0);
  const float va = a.get_1d(), vb = b.get_1d(), vc = c.get_1d();
  EXPECT_NE(va, vb);
  EXPECT_NE(va, vc);
  // Dimension pairs do not repeat each other.
  SobolSampler d(1, 10, 5);
  const Sample2 p0 = d.get_2d(), p1 = d.get_2d();
  EXPECT_NE(p0.x, p1.x);
  // Mean of a dimension ~ 1/2.
  double sum = 0;
  for (int i = 0; i < 1024; ++i) {
    SobolSampler s(9, 3, std::uint32_t(i));
    s.get_2d();
    sum += s.get_1d();
  }
  EXPECT_NEAR(sum / 1024, 0.5, 0.01);
}

TEST(RenderFilter, ImportanceSamplesFollowTheProfile) {
  for (auto f : {RenderSettings::Filter::Gaussian, RenderSettings::Filter::BlackmanHarris, RenderSettings::Filter::Box}) {
    const FilterSampler filter(f, 1.5f);
    const int bins = 30, n = 100000;
    std::vector<double> obs(bins, 0), expd(bins, 0);
    Pcg32 rng(5);
    for (int i = 0; i < n; ++i) {
      const Sample2 s = filter.sample({rng.next_float(), rng.next_float()});
      ASSERT_LE(std::abs(s.x), 1.5f);
      obs[std::size_t(std::min(bins - 1, int((s.x + 1.5f) / 3.0f * bins)))] += 1;
    }
    double total = 0;
    for (int b = 0; b < bins; ++b) {
      for (int k = 0; k < 64; ++k) expd[std::size_t(b)] += filter.profile(-1.5f + 3.0f * (b + (k + 0.5f) / 64) / bins);
      total += expd[std::size_t(b)];
    }
    for (double& e : expd) e *= n / total;
    EXPECT_TRUE(chi_square_ok(obs, expd)) << int(f);
  }
}

}  // namespace
}  // namespace helix::render
