#include "integrator.h"

#include <algorithm>
#include <cmath>

#include "helix/core/frame.h"
#include "helix/render/color.h"

namespace helix::render {
namespace {

// Russian roulette (Arvo & Kirk 1990) plays only for paths whose throughput is below
// this, with survival throughput / kRouletteThroughput. pbrt's survival = throughput
// (1 here) cost 8% of the efficiency 1 / (relMSE x time) on the bench rope of
// tests/bench/side_by_side, where light that bounces between metal wires keeps a
// sizeable part of the image beyond four bounces; 1/4 takes 10% off its error for about
// 4% more time.
constexpr float kRouletteThroughput = 0.25f;

bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// The shading point as the light sampler sees it: the normal on the side of wo, and
/// whether light from below it could matter (only through a transmitting BSDF).
LightSampleContext light_context(const SurfaceHit& hit, const Vec3f& wo, const Bsdf& bsdf) {
  const bool transmits = has_flag(bsdf.flags(), kBsdfTransmission);
  return {hit.p, dot(wo, hit.ns) >= 0 ? hit.ns : -hit.ns, !transmits};
}

}  // namespace

/// Traces rays for one camera sample, counting and (for the benchmark) recording them.
class PathIntegrator::Tracer {
 public:
  Tracer(const IntegratorContext& ctx, TraceCounters& counters) : ctx_(ctx), counters_(counters) {}
  std::optional<SurfaceHit> intersect(const Ray& ray) {
    count(ray.origin, ray.direction, INFINITY, false);
    return ctx_.scene->intersect(ray);
  }
  bool occluded(const Vec3f& o, const Vec3f& d, float t_max) {
    count(o, d, t_max, true);
    return ctx_.scene->occluded(o, d, t_max);
  }

 private:
  void count(const Vec3f& o, const Vec3f& d, float t_max, bool shadow) {
    ++counters_.rays;
    if (counters_.record && counters_.rays % counters_.record_stride == 0)
      counters_.record->push_back({o, d, t_max, shadow});
  }
  const IntegratorContext& ctx_;
  TraceCounters& counters_;
};

float PathIntegrator::regularized_roughness(float min_bsdf_pdf) const {
  const float filter = ctx_.settings.filter_glossy;
  if (!(filter > 0) || !std::isfinite(min_bsdf_pdf)) return 0;
  const float blur_pdf = min_bsdf_pdf / filter;
  return blur_pdf < 1 ? 0.5f * std::sqrt(1 - blur_pdf) : 0.0f;
}

bool PathIntegrator::compositing() const {
  return ctx_.backdrop_mode == BackdropDesc::Mode::Transparent ||
         ctx_.backdrop_mode == BackdropDesc::Mode::ShadowCatcher;
}

float PathIntegrator::mis_weight(const Vertex& prev, std::uint32_t light, const Vec3f& wi) const {
  if (prev.specular) return 1;
  const float light_pdf = prev.light_choice.pmf(light) * (*ctx_.lights)[light].pdf(prev.light_ctx, wi);
  return power_heuristic(prev.bsdf_pdf, light_pdf);
}

SampledSpectrum PathIntegrator::light_reached(const Ray& ray, float t_hit, const Vertex& prev, bool camera_ray,
                                              const SampledWavelengths& lambda, RadianceSample& out) const {
  const LightSet& lights = *ctx_.lights;
  SampledSpectrum L(0.0f);
  for (std::uint32_t i : lights.finite()) {
    const Light& light = lights[i];
    if (camera_ray && !light.visible_to_camera()) continue;
    if (!light.intersect(ray.origin, ray.direction, t_hit)) continue;
    const SampledSpectrum Le = light.emitted(ray.direction, lambda);
    if (!Le.is_black()) L += Le * mis_weight(prev, i, ray.direction);
  }
  if (std::isfinite(t_hit)) return L;
  for (std::uint32_t i : lights.infinite()) {
    const Light& light = lights[i];
    if (camera_ray && (!light.visible_to_camera() || compositing())) continue;
    const SampledSpectrum Le = light.emitted(ray.direction, lambda);
    if (camera_ray) out.alpha = 1;
    if (!Le.is_black()) L += Le * mis_weight(prev, i, ray.direction);
  }
  return L;
}

SampledSpectrum PathIntegrator::sample_direct(const SurfaceHit& hit, const Bsdf& bsdf, const Frame3f& frame,
                                              const Vec3f& wo_local, const Vertex& here, SobolSampler& sampler,
                                              const SampledWavelengths& lambda, Tracer& tracer) const {
  const float u_light = sampler.get_1d();
  const Sample2 u = sampler.get_2d();
  if (bsdf.is_specular()) return SampledSpectrum(0.0f);
  const auto choice = here.light_choice.sample(u_light);
  if (!choice) return SampledSpectrum(0.0f);
  const Light& light = (*ctx_.lights)[choice->light];
  const auto ls = light.sample(here.light_ctx, u, lambda);
  if (!ls || !(ls->pdf > 0) || ls->L.is_black()) return SampledSpectrum(0.0f);
  const Vec3f wi_local = frame.to_local(ls->wi);
  const SampledSpectrum f = bsdf.eval(wo_local, wi_local) * std::abs(wi_local.z);
  if (f.is_black()) return SampledSpectrum(0.0f);
  if (tracer.occluded(spawn_origin(hit, ls->wi), ls->wi, ls->distance)) return SampledSpectrum(0.0f);
  const float light_pdf = choice->pmf * ls->pdf;
  const float w = ls->delta ? 1.0f : power_heuristic(light_pdf, bsdf.pdf(wo_local, wi_local));
  return f * ls->L * (w / light_pdf);
}

void PathIntegrator::record_first_hit(const SurfaceHit& hit, std::size_t material, RadianceSample& out) const {
  out.albedo = (*ctx_.material_albedo)[material];
  out.normal = hit.ns;
  out.depth = hit.t;
  out.element = hit.element_id;
  out.layer = hit.layer_id;
  out.material = std::int32_t(material);
  out.alpha = 1;
}

void PathIntegrator::shadow_catcher(const SurfaceHit& hit, const Bsdf& bsdf, const Frame3f& frame, const Vec3f& wo,
                                    SobolSampler& sampler, const SampledWavelengths& lambda, Tracer& tracer,
                                    RadianceSample& out) const {
  // Shadow ratio from one light sample: the light the floor would receive without the
  // cable against what it does receive.
  out.alpha = 0;
  out.radiance = {0, 0, 0};
  if (ctx_.backdrop_mode != BackdropDesc::Mode::ShadowCatcher) return;
  const LightSampleContext lctx = light_context(hit, wo, bsdf);
  const auto choice = ctx_.light_sampler->distribution(lctx).sample(sampler.get_1d());
  const Sample2 u = sampler.get_2d();
  if (!choice) return;
  const auto ls = (*ctx_.lights)[choice->light].sample(lctx, u, lambda);
  if (!ls) return;
  const Vec3f wi_local = frame.to_local(ls->wi);
  const SampledSpectrum f = bsdf.eval(frame.to_local(wo), wi_local) * std::abs(wi_local.z);
  const float unoccluded = luminance(f * ls->L, lambda) / ((ls->delta ? 1.0f : ls->pdf) * choice->pmf);
  if (!(std::isfinite(unoccluded) && unoccluded > 0 && dot(ls->wi, hit.ng) > 0)) return;
  const bool blocked = tracer.occluded(spawn_origin(hit, ls->wi), ls->wi, ls->distance);
  out.on_catcher = true;
  out.catcher_unoccluded = unoccluded;
  out.catcher_visible = blocked ? 0.0f : unoccluded;
}

Rgb PathIntegrator::finish(const SampledSpectrum& L, const SampledWavelengths& lambda, TraceCounters& counters) const {
  Rgb rgb = to_rgb(L, lambda);
  if (!(std::isfinite(rgb.r) && std::isfinite(rgb.g) && std::isfinite(rgb.b))) {
    ++counters.rejected_samples;
    return {0, 0, 0};
  }
  const float clamp = ctx_.settings.clamp;
  if (clamp > 0 && luminance(rgb) > clamp) rgb = rgb * (clamp / luminance(rgb));
  return rgb;
}

RadianceSample PathIntegrator::sample(int x, int y, std::uint32_t sample_index, TraceCounters& counters) const {
  const RenderSettings& settings = ctx_.settings;
  const std::uint64_t pixel = std::uint64_t(y) * std::uint64_t(std::max(settings.width, 1)) + std::uint64_t(x);
  SobolSampler sampler(settings.seed, pixel, sample_index);
  Tracer tracer(ctx_, counters);

  const Sample2 film = ctx_.filter->sample(sampler.get_2d());
  const Sample2 lens = sampler.get_2d();
  SampledWavelengths lambda = sample_rgb_wavelengths(sampler.get_1d());
  Ray ray = ctx_.camera->generate_ray(x + 0.5 + film.x, y + 0.5 + film.y, lens);

  RadianceSample out;
  SampledSpectrum L(0.0f), beta(1.0f);
  Vertex prev;
  float min_bsdf_pdf = INFINITY;  // over the path's non-specular bounces (regularization)
  const int max_depth = std::max(settings.max_depth, 1);
  for (int depth = 0;; ++depth) {
    const std::optional<SurfaceHit> hit = tracer.intersect(ray);
    L += beta * light_reached(ray, hit ? hit->t : INFINITY, prev, depth == 0, lambda, out);
    if (!hit) break;

    const std::size_t material_index = std::min<std::size_t>(hit->material, ctx_.materials->size() - 1);
    const Material& material = (*ctx_.materials)[material_index];
    const Frame3f frame = Frame3f::from_normal_and_tangent(hit->ns, hit->tangent);
    const Vec3f wo = -ray.direction, wo_local = frame.to_local(wo);
    const Bsdf bsdf = material.bsdf(lambda, TransportMode::Radiance, regularized_roughness(min_bsdf_pdf));
    if (depth == 0) {
      record_first_hit(*hit, material_index, out);
      if (hit->backdrop && compositing()) {
        shadow_catcher(*hit, bsdf, frame, wo, sampler, lambda, tracer, out);
        return out;
      }
    }
    if (depth + 1 > max_depth || bsdf.flags() == kBsdfNone) break;

    Vertex here;
    here.light_ctx = light_context(*hit, wo, bsdf);
    // A specular vertex samples no light, and light its ray reaches counts in full.
    if (!bsdf.is_specular()) here.light_choice = ctx_.light_sampler->distribution(here.light_ctx);
    L += beta * sample_direct(*hit, bsdf, frame, wo_local, here, sampler, lambda, tracer);

    // Continue the path by sampling the BSDF.
    const float uc = sampler.get_1d();
    const Sample2 ub = sampler.get_2d();
    const float u_rr = sampler.get_1d();
    const auto bs = bsdf.sample(wo_local, uc, ub.x, ub.y);
    if (!bs || !(bs->pdf > 0) || bs->f.is_black()) break;
    const Vec3f wi = normalize(frame.to_world(bs->wi));
    if (!finite(wi)) break;
    beta *= bs->f * (std::abs(bs->wi.z) / bs->pdf);
    if (!beta.is_finite() || beta.is_black()) break;
    here.bsdf_pdf = bs->pdf;
    here.specular = bs->is_specular();
    if (!here.specular) min_bsdf_pdf = std::min(min_bsdf_pdf, bs->pdf);
    prev = here;

    if (depth + 1 >= settings.russian_roulette_depth) {
      const float survive = std::min(1.0f, beta.max_component() / kRouletteThroughput);
      if (u_rr >= survive) break;
      beta /= survive;
    }
    ray = {spawn_origin(*hit, wi), wi};
  }
  out.radiance = finish(L, lambda, counters);
  return out;
}

}  // namespace helix::render
