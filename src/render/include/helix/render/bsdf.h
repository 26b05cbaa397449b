#pragma once
// BSDFs of the wire and cable materials, in the local shading frame (z = normal, x =
// tangent along the wire, y = across it). Directions point away from the surface; wo
// is towards the camera (the path's previous vertex), wi towards the light.
//
// A Bsdf is built at each hit for the path's wavelengths (all spectral quantities are
// evaluated then) by a Material (material.h), which holds what is costly and per
// material. Bsdf is a small value type (a std::variant of the models in bsdfs/, no
// heap); it points into its Material, which must outlive it. Each model's formulas and
// references open its source file, src/render/bsdfs/<model>.cpp.
//
// Conventions (as pbrt-v4): eval() and pdf() return 0 for the delta (specular) parts;
// a specular sample has f = F / |cos wi| and pdf = probability of choosing that lobe.
// For every non-specular sample, sample().f == eval(wo, wi) and sample().pdf ==
// pdf(wo, wi). Radiance transport: refraction scales f by 1/eta^2. The
// reflection-only models (diffuse, conductor, plastic) are two-sided: for wo below the
// surface they mirror the frame (the shading normal of a wire is not always on the
// camera side).
//
// Adding a model: a header and a source in bsdfs/, one line in Variant below, one in
// src/render/CMakeLists.txt, and its case in Material.
#include <optional>
#include <type_traits>
#include <variant>

#include "helix/core/vector.h"
#include "helix/render/bsdf_sample.h"
#include "helix/render/bsdfs/conductor.h"
#include "helix/render/bsdfs/dielectric.h"
#include "helix/render/bsdfs/diffuse.h"
#include "helix/render/bsdfs/plastic.h"
#include "helix/render/spectrum.h"

namespace helix::render {

class Bsdf {
 public:
  using Variant = std::variant<DiffuseBsdf, ConductorBsdf, DielectricBsdf, PlasticBsdf>;
  Bsdf() : v_(DiffuseBsdf(SampledSpectrum(0.0f))) {}
  template <class T>
    requires(!std::is_same_v<std::remove_cvref_t<T>, Bsdf> && std::is_constructible_v<Variant, const T&>)
  Bsdf(const T& b) : v_(b) {}  // NOLINT: implicit from any concrete BSDF

  /// f(wo, wi), local frame, without the cosine. 0 for delta lobes.
  SampledSpectrum eval(const Vec3f& wo, const Vec3f& wi) const {
    return std::visit([&](const auto& b) { return b.eval(wo, wi); }, v_);
  }
  /// Sample wi given wo: uc chooses a lobe, (u0, u1) the direction.
  std::optional<BsdfSample> sample(const Vec3f& wo, float uc, float u0, float u1) const {
    return std::visit([&](const auto& b) { return b.sample(wo, uc, u0, u1); }, v_);
  }
  float pdf(const Vec3f& wo, const Vec3f& wi) const {
    return std::visit([&](const auto& b) { return b.pdf(wo, wi); }, v_);
  }
  BsdfFlags flags() const {
    return std::visit([&](const auto& b) { return b.flags(); }, v_);
  }
  /// True when every lobe is a delta (no light sampling makes sense).
  bool is_specular() const {
    const BsdfFlags f = flags();
    return has_flag(f, kBsdfSpecular) && !has_flag(f, kBsdfDiffuse) && !has_flag(f, kBsdfGlossy);
  }
  const Variant& variant() const { return v_; }

 private:
  Variant v_;
};

}  // namespace helix::render

// Re-exported while the integrator and render.cpp still include bsdf.h for Material
// (and, as before the split, for the RGB spectra): new code includes material.h and
// color.h. material.h includes this header; #pragma once makes either order work.
#include "helix/render/color.h"
#include "helix/render/material.h"
