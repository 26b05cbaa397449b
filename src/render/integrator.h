#pragma once
// Unidirectional spectral path tracer, laid out as pbrt-v4's PathIntegrator: a camera
// ray and its first-hit AOVs, then per vertex: light reached by the ray (area lights
// hit, or the infinite lights when it escapes) weighted by MIS against the light
// sampling of the previous vertex, next-event estimation (sample_direct), BSDF sampling
// and Russian roulette. Multiple importance sampling uses the power heuristic (Veach
// 1997, ch. 9) with one weight for every light, the light choice included.
#include <cstdint>
#include <mutex>
#include <vector>

#include "camera.h"
#include "embree_scene.h"
#include "film.h"
#include "helix/render/bsdf.h"
#include "helix/render/description.h"
#include "light_sampler.h"
#include "sampler.h"

namespace helix::render {

/// Rays recorded for the traversal-only benchmark.
struct RecordedRay {
  Vec3f origin, direction;
  float t_max = INFINITY;
  bool shadow = false;
};

struct RayRecorder {
  std::size_t capacity = 0;
  /// Every stride-th ray of a tile is kept, so that the rays kept are spread over the whole
  /// render (not the first tiles' rays only) and keeping them costs the renderer little.
  std::uint64_t stride = 1;
  std::mutex mutex;
  std::vector<RecordedRay> rays;
};

/// What the integrator reads; all owned elsewhere, shared by every thread.
struct IntegratorContext {
  const EmbreeScene* scene = nullptr;
  const LightSet* lights = nullptr;
  const LightSampler* light_sampler = nullptr;
  const std::vector<Material>* materials = nullptr;
  const std::vector<Rgb>* material_albedo = nullptr;
  const Camera* camera = nullptr;
  const FilterSampler* filter = nullptr;
  RenderSettings settings;
  BackdropDesc::Mode backdrop_mode = BackdropDesc::Mode::None;
};

/// Per-thread counters and the rays it records (merged by the caller).
struct TraceCounters {
  std::uint64_t rays = 0;
  std::uint64_t rejected_samples = 0;  // non-finite radiance dropped
  std::vector<RecordedRay>* record = nullptr;
  std::uint64_t record_stride = 1;  // keep rays whose count is a multiple of this
};

class PathIntegrator {
 public:
  explicit PathIntegrator(const IntegratorContext& ctx) : ctx_(ctx) {}

  /// One camera sample of pixel (x, y) of the full image: a pure function of the
  /// scene, the seed, the pixel and the sample index.
  RadianceSample sample(int x, int y, std::uint32_t sample_index, TraceCounters& counters) const;

 private:
  class Tracer;
  struct Path;
  /// The previous scattering vertex, for the MIS weight of light the next ray reaches.
  struct Vertex {
    LightSampleContext light_ctx;
    LightDistribution light_choice;
    float bsdf_pdf = 0;
    bool specular = true;  // the camera ray counts as specular: no MIS for what it sees
  };

  float mis_weight(const Vertex& prev, std::uint32_t light, const Vec3f& wi) const;
  SampledSpectrum light_reached(const Ray& ray, float t_hit, const Vertex& prev, bool camera_ray,
                                const SampledWavelengths& lambda, RadianceSample& out) const;
  SampledSpectrum sample_direct(const SurfaceHit& hit, const Bsdf& bsdf, const Frame3f& frame, const Vec3f& wo_local,
                                const Vertex& here, SobolSampler& sampler, const SampledWavelengths& lambda,
                                Tracer& tracer) const;
  void record_first_hit(const SurfaceHit& hit, std::size_t material, RadianceSample& out) const;
  void shadow_catcher(const SurfaceHit& hit, const Bsdf& bsdf, const Frame3f& frame, const Vec3f& wo,
                      SobolSampler& sampler, const SampledWavelengths& lambda, Tracer& tracer,
                      RadianceSample& out) const;
  Rgb finish(const SampledSpectrum& L, const SampledWavelengths& lambda, TraceCounters& counters) const;
  bool compositing() const;
  /// The GGX alpha below which metals are not taken after bounces of smallest BSDF
  /// density min_bsdf_pdf (settings.filter_glossy).
  float regularized_roughness(float min_bsdf_pdf) const;

  const IntegratorContext& ctx_;
};

}  // namespace helix::render
