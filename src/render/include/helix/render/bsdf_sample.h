#pragma once
// What every BSDF model returns (as pbrt-v4's base/bxdf.h): the lobe flags, the sample
// record and the transport mode a BSDF is evaluated for. The models are in bsdfs/, the
// Bsdf that holds any of them in bsdf.h.
#include <cstdint>

#include "helix/core/vector.h"
#include "helix/render/spectrum.h"

namespace helix::render {

enum class TransportMode { Radiance, Importance };

enum BsdfFlags : std::uint8_t {
  kBsdfNone = 0,
  kBsdfReflection = 1 << 0,
  kBsdfTransmission = 1 << 1,
  kBsdfDiffuse = 1 << 2,
  kBsdfGlossy = 1 << 3,
  kBsdfSpecular = 1 << 4,
};
constexpr BsdfFlags operator|(BsdfFlags a, BsdfFlags b) { return BsdfFlags(std::uint8_t(a) | std::uint8_t(b)); }
constexpr bool has_flag(BsdfFlags f, BsdfFlags bit) { return (std::uint8_t(f) & std::uint8_t(bit)) != 0; }

struct BsdfSample {
  SampledSpectrum f;   // BSDF value (not multiplied by the cosine)
  Vec3f wi;            // sampled direction, local frame, unit length
  float pdf = 0;       // solid-angle density; for specular: discrete probability
  BsdfFlags flags = kBsdfNone;
  float eta = 1;       // relative IOR crossed by a transmission (1 otherwise)

  bool is_specular() const { return has_flag(flags, kBsdfSpecular); }
  bool is_transmission() const { return has_flag(flags, kBsdfTransmission); }
  bool is_reflection() const { return has_flag(flags, kBsdfReflection); }
};

}  // namespace helix::render
