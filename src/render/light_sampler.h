#pragma once
// Choosing the light for next-event estimation in proportion to what it is expected
// to contribute at the shading point: each light's importance (its unoccluded
// irradiance estimate, Light::importance, the measure a light tree evaluates at its
// leaves: Conty Estevez & Kulla, "Importance Sampling of Many Lights with Adaptive
// Tree Splitting", HPG 2018) is evaluated for every light, which is exact and cheap for
// the handful of lights of a studio. Past kMaxAdaptiveLights the choice falls back to
// the lights' importance from the scene centre, a fixed power-like distribution.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "light.h"

namespace helix::render {

/// All lights of a scene, owned, with the lists the integrator walks.
class LightSet {
 public:
  void add(std::unique_ptr<Light> light);
  std::size_t size() const { return lights_.size(); }
  const Light& operator[](std::size_t i) const { return *lights_[i]; }
  /// Indices of the lights a ray can hit (area lights) and of those reached by rays
  /// that escape (environment, distant cones).
  const std::vector<std::uint32_t>& finite() const { return finite_; }
  const std::vector<std::uint32_t>& infinite() const { return infinite_; }

 private:
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<std::uint32_t> finite_, infinite_;
};

inline constexpr std::size_t kMaxAdaptiveLights = 16;

/// The light-choice distribution at one shading point (kept on the path vertex so
/// that the MIS weight of a later BSDF-sampled hit uses the same probabilities).
class LightDistribution {
 public:
  struct Choice {
    std::uint32_t light = 0;
    float pmf = 0;
  };
  std::optional<Choice> sample(float u) const;
  float pmf(std::uint32_t light) const;

 private:
  friend class LightSampler;
  std::array<float, kMaxAdaptiveLights> weight_{};  // adaptive case
  const std::vector<float>* fixed_ = nullptr;       // many lights: fixed weights
  std::size_t count_ = 0;
  float total_ = 0;
  float weight(std::size_t i) const { return fixed_ ? (*fixed_)[i] : weight_[i]; }
};

class LightSampler {
 public:
  /// `centre`: a point in the middle of the scene, for the many-lights fallback.
  LightSampler(const LightSet& lights, const Vec3f& centre);
  LightDistribution distribution(const LightSampleContext& ctx) const;

 private:
  const LightSet* lights_;
  std::vector<float> fixed_;
};

}  // namespace helix::render
