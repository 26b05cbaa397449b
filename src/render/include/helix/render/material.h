#pragma once
// Material: what a MaterialDesc becomes in the renderer. Built once per material at
// scene build (~1-10 ms: RGB uplift fits, albedo tables), then asked for a Bsdf at each
// hit. The tables and their formulas: src/render/material.cpp.
#include <memory>

#include "helix/render/bsdf.h"
#include "helix/render/description.h"
#include "helix/render/spectrum.h"

namespace helix::render {

/// Immutable after construction; safe to share between threads.
class Material {
 public:
  struct Options {
    bool energy_compensation = true;  // Kulla-Conty for rough metal (tests switch it off)
  };
  explicit Material(const MaterialDesc& desc) : Material(desc, Options{}) {}
  Material(const MaterialDesc& desc, const Options& options);

  // Owns tables that Bsdfs point to: not copyable by accident, but movable within a
  // std::vector (the tables live on the heap, so their addresses survive the move).
  Material(Material&&) noexcept;
  Material& operator=(Material&&) noexcept;
  ~Material();
  Material(const Material&) = delete;
  Material& operator=(const Material&) = delete;

  /// BSDF at the path's wavelengths. Takes lambda by reference because a dispersive
  /// material must terminate the secondary wavelengths (none is dispersive yet: the
  /// dielectric IOR is constant over wavelength).
  /// roughness_floor: a GGX alpha below which a conductor's microfacets are not taken
  /// (path regularization after a blurry bounce; 0 = the material as measured). The
  /// energy compensation is dropped for a roughened metal (its table is the nominal
  /// alpha's).
  Bsdf bsdf(SampledWavelengths& lambda, TransportMode mode = TransportMode::Radiance,
            float roughness_floor = 0) const;
  const MaterialDesc& desc() const { return desc_; }

  /// Spectral n, k of a conductor at a wavelength (linear interpolation, clamped ends).
  float eta_at(float lambda_nm) const;
  float k_at(float lambda_nm) const;

 private:
  struct Tables;
  Bsdf conductor_bsdf(const SampledWavelengths& lambda, float roughness_floor) const;
  Bsdf plastic_bsdf(const SampledWavelengths& lambda) const;
  MaterialDesc desc_;
  std::unique_ptr<const Tables> tables_;
};

/// Linear interpolation of a SpectralTable at a wavelength, constant beyond its ends.
float interpolate(const SpectralTable& table, float lambda_nm);

}  // namespace helix::render
