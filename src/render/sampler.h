#pragma once
// Owen-scrambled Sobol sampler, after B. Burley, "Practical Hash-based Owen
// Scrambling", JCGT 9(4), 2020: every pair of dimensions is the 2D Sobol
// (0,2)-sequence (dimension 0 = van der Corput, dimension 1 = Sobol's second
// dimension, whose generator matrix is Pascal's triangle mod 2), Owen-scrambled by
// the Laine-Karras hash, and the sample index is itself Owen-scrambled per dimension
// pair so that different pairs are decorrelated. Everything is a pure function of
// (scene seed, pixel, sample index, dimension): no state is shared between pixels,
// so images are identical for any thread count or tile order.
#include <cstdint>

#include "helix/core/rng.h"
#include "sampling.h"

namespace helix::render {

/// Reverses the 32 bits: the bytes by one instruction, then the bits within each byte.
constexpr std::uint32_t reverse_bits(std::uint32_t x) {
  x = __builtin_bswap32(x);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
}

/// Laine-Karras style permutation (constants from Burley 2020): each output bit
/// depends only on the same and lower input bits.
constexpr std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

/// Owen scrambling of a 32-bit fixed-point number in [0, 1): bit reversal turns
/// "depends on lower bits" into "depends on higher bits".
constexpr std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

/// Sobol dimension 0 (van der Corput) and 1 as 32-bit fixed point.
constexpr std::uint32_t sobol_dimension0(std::uint32_t index) { return reverse_bits(index); }

/// Dimension 1 bit by bit: XOR of the generator column of every set index bit.
constexpr std::uint32_t sobol_dimension1_reference(std::uint32_t index) {
  std::uint32_t result = 0;
  for (std::uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}

namespace detail {
/// The generator matrix is linear over GF(2), so dimension 1 of a 32-bit index is the XOR
/// of four byte lookups. The scrambled index has all 32 bits set at random, which made
/// the bit loop above a 32-step branchy loop on every call (5% of render time). The
/// second set of tables holds the same values bit-reversed (reversal commutes with XOR),
/// which is the form the Owen scramble takes them in.
struct SobolDimension1Tables {
  std::uint32_t byte[4][256] = {};
  std::uint32_t reversed[4][256] = {};
  constexpr SobolDimension1Tables() {
    for (int b = 0; b < 4; ++b)
      for (std::uint32_t i = 0; i < 256; ++i) {
        byte[b][i] = sobol_dimension1_reference(i << (8 * b));
        reversed[b][i] = reverse_bits(byte[b][i]);
      }
  }
};
inline constexpr SobolDimension1Tables kSobolDimension1Tables{};
}  // namespace detail

constexpr std::uint32_t sobol_dimension1(std::uint32_t index) {
  const auto& t = detail::kSobolDimension1Tables.byte;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

/// reverse_bits(sobol_dimension1(index)).
constexpr std::uint32_t sobol_dimension1_reversed(std::uint32_t index) {
  const auto& t = detail::kSobolDimension1Tables.reversed;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

constexpr float fixed_to_float(std::uint32_t x) { return static_cast<float>(x >> 8) * 0x1p-24f; }

class SobolSampler {
 public:
  SobolSampler(std::uint64_t scene_seed, std::uint64_t pixel_index, std::uint32_t sample_index)
      : pixel_seed_(mix_bits(mix_bits(scene_seed + 0x9e3779b97f4a7c15ULL) ^ pixel_index)),
        reversed_index_(reverse_bits(sample_index)) {}

  // Each value is nested_uniform_scramble(sobol_dimension_k(index), seed) with index =
  // nested_uniform_scramble(sample index, s.index), written so that bit reversals that
  // cancel are not done (the sample index's own is done once, in the constructor): the
  // same bits, with three reversals a pair instead of six.
  float get_1d() {
    const Seeds s = seeds(dimension_++);
    return fixed_to_float(reverse_bits(laine_karras_permutation(scrambled_index(s), s.x)));
  }

  Sample2 get_2d() {
    const Seeds s = seeds(dimension_++);
    const std::uint32_t index = scrambled_index(s);
    return {fixed_to_float(reverse_bits(laine_karras_permutation(index, s.x))),
            fixed_to_float(reverse_bits(laine_karras_permutation(sobol_dimension1_reversed(index), s.y)))};
  }

  std::uint32_t dimension() const { return dimension_; }

  // The three scrambling seeds of a dimension pair from one 64-bit hash: its two
  // halves, and a third 32-bit mix of them.
  struct Seeds {
    std::uint32_t index, x, y;
  };
  Seeds seeds(std::uint32_t dimension) const {
    const std::uint64_t h = mix_bits(pixel_seed_ ^ (std::uint64_t(dimension) << 8));
    const auto lo = static_cast<std::uint32_t>(h), hi = static_cast<std::uint32_t>(h >> 32);
    std::uint32_t third = (lo ^ (hi >> 15)) * 0x2c1b3c6du;
    third ^= third >> 12;
    return {lo, hi, third * 0x297a2d39u};
  }

 private:
  std::uint32_t scrambled_index(const Seeds& s) const {
    return reverse_bits(laine_karras_permutation(reversed_index_, s.index));
  }

  std::uint64_t pixel_seed_;
  std::uint32_t reversed_index_;
  std::uint32_t dimension_ = 0;
};

}  // namespace helix::render
