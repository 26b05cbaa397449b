// The film layout of part files: every field of a pixel's sums survives the words.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "film_layout.h"

namespace helix::farm {
namespace {

/// A pixel whose every field holds a distinct value, some not representable in float.
render::PixelSums odd_pixel() {
  render::PixelSums p;
  double v = 0.1;
  const auto next = [&] { return v = v * 1.37 + 1.0 / 3.0; };
  for (int c = 0; c < 3; ++c) {
    p.radiance.sum[c] = next();
    p.radiance.sum_sq[c] = next();
    p.even[c] = next();
    p.block[c] = next();
    p.albedo.sum[c] = next();
    p.albedo.sum_sq[c] = next();
    p.normal.sum[c] = -next();
    p.normal.sum_sq[c] = next();
  }
  p.depth.sum[0] = next();
  p.depth.sum_sq[0] = 1e300;
  p.even_samples = 7;
  p.block_samples = 5;
  p.block_log2 = 3;
  p.samples = 13;
  p.alpha = 0.3f;
  p.catcher_unoccluded = 1.5f;
  p.catcher_visible = 0.25f;
  p.catcher_count = 4;
  p.first_depth = 1e10f;
  p.element = -1;
  p.layer = 2;
  p.material = 2147483647;
  return p;
}

TEST(FilmLayout, EveryFieldComesBackBitForBit) {
  const render::PixelSums p = odd_pixel();
  std::vector<std::uint32_t> words;
  encode_pixel(p, words);
  ASSERT_EQ(words.size(), film_channel_names().size());
  const render::PixelSums q = decode_pixel(words.data());
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(q.radiance.sum[c], p.radiance.sum[c]);
    EXPECT_EQ(q.radiance.sum_sq[c], p.radiance.sum_sq[c]);
    EXPECT_EQ(q.even[c], p.even[c]);
    EXPECT_EQ(q.block[c], p.block[c]);
    EXPECT_EQ(q.albedo.sum[c], p.albedo.sum[c]);
    EXPECT_EQ(q.albedo.sum_sq[c], p.albedo.sum_sq[c]);
    EXPECT_EQ(q.normal.sum[c], p.normal.sum[c]);
    EXPECT_EQ(q.normal.sum_sq[c], p.normal.sum_sq[c]);
  }
  EXPECT_EQ(q.depth.sum[0], p.depth.sum[0]);
  EXPECT_EQ(q.depth.sum_sq[0], p.depth.sum_sq[0]);
  EXPECT_EQ(q.even_samples, p.even_samples);
  EXPECT_EQ(q.block_samples, p.block_samples);
  EXPECT_EQ(q.block_log2, p.block_log2);
  EXPECT_EQ(q.samples, p.samples);
  EXPECT_EQ(q.alpha, p.alpha);
  EXPECT_EQ(q.catcher_unoccluded, p.catcher_unoccluded);
  EXPECT_EQ(q.catcher_visible, p.catcher_visible);
  EXPECT_EQ(q.catcher_count, p.catcher_count);
  EXPECT_EQ(q.first_depth, p.first_depth);
  EXPECT_EQ(q.element, p.element);
  EXPECT_EQ(q.layer, p.layer);
  EXPECT_EQ(q.material, p.material);
}

TEST(FilmLayout, NamesAreUniqueAndDoublesTakeTwoWords) {
  const auto& names = film_channel_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // 26 doubles (two words each), 4 floats, 4 unsigned and 4 signed counters / ids.
  EXPECT_EQ(names.size(), 26u * 2 + 4 + 4 + 4);
  EXPECT_EQ(names.front(), "film.radiance.sum.R.hi");
  EXPECT_EQ(names[1], "film.radiance.sum.R.lo");
}

}  // namespace
}  // namespace helix::farm
