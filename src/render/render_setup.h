#pragma once
// Everything a render needs besides the pixels, built once from the description: the
// camera, the studio (backdrop and softboxes), the Embree scene, the lights and their
// sampler, the materials and the pixel filter.
#include <memory>
#include <vector>

#include "camera.h"
#include "embree_scene.h"
#include "environment_light.h"
#include "film.h"
#include "helix/render/bsdf.h"
#include "integrator.h"
#include "light_sampler.h"

namespace helix::render {

struct RenderSetup {
  std::unique_ptr<EmbreeScene> scene;
  std::unique_ptr<Camera> camera;
  LightSet lights;
  std::unique_ptr<LightSampler> light_sampler;
  std::vector<Material> materials;
  std::vector<Rgb> albedo;  // first-hit albedo AOV per material
  std::unique_ptr<FilterSampler> filter;

  /// The integrator's view of this setup.
  IntegratorContext context(const SceneDescription& desc) const;
};

/// Throws InputError for settings the renderer cannot honour.
void validate(const SceneDescription& desc);

RenderSetup build_setup(const SceneDescription& desc, Instancing instancing);

/// The cable and the studio's backdrop as one Embree scene (benchmarks).
std::unique_ptr<EmbreeScene> build_embree_scene(const SceneDescription& desc, const Camera& camera,
                                                Instancing instancing);

}  // namespace helix::render
