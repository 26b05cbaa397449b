#include "render_setup.h"

#include <fmt/format.h>

#include "area_light.h"
#include "distant_light.h"
#include "helix/core/error.h"
#include "studio.h"

namespace helix::render {
namespace {

/// First-hit albedo for the AOV: base colour, or the normal-incidence Fresnel
/// reflectance of a conductor at representative R/G/B wavelengths.
Rgb material_albedo(const Material& m) {
  const MaterialDesc& d = m.desc();
  if (d.model != MaterialModel::Conductor) return d.base_color;
  if (d.perfect_mirror_fresnel) return {1, 1, 1};
  const auto f0 = [&](float lambda) {
    const float n = m.eta_at(lambda), k = m.k_at(lambda);
    const float r = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    return std::clamp(r * d.reflectance_scale, 0.0f, 1.0f);
  };
  return {f0(610), f0(550), f0(465)};
}

std::unique_ptr<Light> make_area_light(const AreaLightDesc& l) {
  const Rgb radiance = l.color * l.intensity;
  if (l.shape == AreaLightDesc::Shape::Disk) return std::make_unique<DiskLight>(l, radiance);
  return std::make_unique<RectLight>(l, radiance);
}

}  // namespace

void validate(const SceneDescription& s) {
  // The keys named are the scene file's (scene::parse_output / parse_render), with the
  // scene parser's limits: a description built in code is held to the same rules.
  const RenderSettings& r = s.settings;
  constexpr int kMaxSide = 32768;
  if (r.width <= 0 || r.width > kMaxSide)
    throw InputError(Diagnostic{{"", 0, 0, "output.width"}, fmt::format("must be 1..{} pixels", kMaxSide)});
  if (r.height <= 0 || r.height > kMaxSide)
    throw InputError(Diagnostic{{"", 0, 0, "output.height"}, fmt::format("must be 1..{} pixels", kMaxSide)});
  if (r.crop) {
    const auto& c = *r.crop;
    if (c[0] < 0 || c[1] < 0 || c[2] > r.width || c[3] > r.height || c[0] >= c[2] || c[1] >= c[3])
      throw InputError(Diagnostic{{"", 0, 0, "output.crop"}, "crop must satisfy 0 <= x0 < x1 <= width, 0 <= y0 < y1 <= height"});
  }
  if (r.samples_per_pixel <= 0) throw InputError(Diagnostic{{"", 0, 0, "render.spp"}, "samples must be positive"});
  if (r.sample_range) {
    const auto& [first, end] = *r.sample_range;
    if (first < 0 || first >= end || end > r.samples_per_pixel)
      throw InputError(Diagnostic{{"", 0, 0, "--samples"},
                                  "sample range A:B must satisfy 0 <= A < B <= samples per pixel"});
  }
  if (s.backdrop.mode != BackdropDesc::Mode::None && !s.materials.empty() && s.backdrop.material >= s.materials.size())
    throw InputError(Diagnostic{{"", 0, 0, "backdrop.material"}, "backdrop material index out of range"});
}

namespace {

std::unique_ptr<EmbreeScene> make_scene(const SceneDescription& desc, std::optional<WorldMesh> backdrop,
                                        Instancing instancing) {
  std::vector<WorldMesh> world;
  if (backdrop) world.push_back(std::move(*backdrop));
  return std::make_unique<EmbreeScene>(desc, std::move(world),
                                       EmbreeScene::Options{instancing, desc.settings.curves_as_meshes, desc.settings.curves_as_chords,
                                                            desc.settings.curves_as_tubes});
}

}  // namespace

std::unique_ptr<EmbreeScene> build_embree_scene(const SceneDescription& desc, const Camera& camera,
                                                Instancing instancing) {
  return make_scene(desc, build_studio(desc, cable_world_bounds(desc), camera.forward()).backdrop, instancing);
}

RenderSetup build_setup(const SceneDescription& desc, Instancing instancing) {
  RenderSetup s;
  const RenderSettings& settings = desc.settings;
  const Bounds3d bounds = cable_world_bounds(desc);
  s.camera = std::make_unique<Camera>(desc.camera, bounds, settings.width, settings.height);
  StudioSetup studio = build_studio(desc, bounds, s.camera->forward());
  s.scene = make_scene(desc, std::move(studio.backdrop), instancing);
  for (const AreaLightDesc& l : desc.area_lights) s.lights.add(make_area_light(l));
  for (const AreaLightDesc& l : studio.softboxes) s.lights.add(make_area_light(l));
  for (const DistantLightDesc& l : desc.distant_lights) s.lights.add(std::make_unique<DistantLight>(l));
  if (desc.environment) s.lights.add(std::make_unique<EnvironmentLight>(*desc.environment));
  const Vec3f centre = bounds.empty() ? Vec3f(0, 0, 0) : Vec3f(bounds.center());
  s.light_sampler = std::make_unique<LightSampler>(s.lights, centre);
  if (desc.materials.empty()) s.materials.emplace_back(MaterialDesc{});
  for (const MaterialDesc& m : desc.materials) s.materials.emplace_back(m);
  for (const Material& m : s.materials) s.albedo.push_back(material_albedo(m));
  s.filter = std::make_unique<FilterSampler>(settings.filter, settings.filter_radius);
  return s;
}

IntegratorContext RenderSetup::context(const SceneDescription& desc) const {
  IntegratorContext ctx;
  ctx.scene = scene.get();
  ctx.lights = &lights;
  ctx.light_sampler = light_sampler.get();
  ctx.materials = &materials;
  ctx.material_albedo = &albedo;
  ctx.camera = camera.get();
  ctx.filter = filter.get();
  ctx.settings = desc.settings;
  ctx.backdrop_mode = desc.backdrop.mode;
  return ctx;
}

}  // namespace helix::render
