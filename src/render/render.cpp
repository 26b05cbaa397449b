// render(): the setup (render_setup.h), the sampling loop (tile_scheduler.h) and the
// film's channels (film_channels); and the benchmarks' traversal-only re-trace.
#include "helix/render/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <array>

#include "render_setup.h"
#include "tile_scheduler.h"

namespace helix::render {

const Channel* RenderOutput::find(const std::string& name) const {
  for (const Channel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<float> RenderOutput::interleaved(const std::vector<std::string>& names) const {
  std::vector<const Channel*> cs;
  for (const std::string& n : names) {
    const Channel* c = find(n);
    if (!c) throw std::out_of_range("render output has no channel " + n);
    cs.push_back(c);
  }
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  std::vector<float> out(pixels * cs.size());
  for (std::size_t p = 0; p < pixels; ++p)
    for (std::size_t k = 0; k < cs.size(); ++k) out[p * cs.size() + k] = cs[k]->data[p];
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

PixelWindow pixel_window(const RenderSettings& settings) {
  const std::array<int, 4> w = settings.crop.value_or(std::array<int, 4>{0, 0, settings.width, settings.height});
  return {w[0], w[1], w[2] - w[0], w[3] - w[1]};
}

RenderOutput render_impl(const SceneDescription& desc, const RenderCallbacks& callbacks, Instancing instancing,
                         RayRecorder* recorder, BuildStats* build_stats) {
  validate(desc);
  const RenderSettings& settings = desc.settings;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  RenderOutput output;
  arena.execute([&] {
    const RenderSetup setup = build_setup(desc, instancing);
    if (build_stats) *build_stats = {setup.scene->build_time_s(), setup.scene->peak_bytes(), setup.scene->primitive_count()};
    const IntegratorContext ctx = setup.context(desc);
    const PathIntegrator integrator(ctx);
    const PixelWindow window = pixel_window(settings);
    std::vector<PixelSums> pixels(std::size_t(window.width) * std::size_t(window.height));
    TileScheduler scheduler(integrator, settings, window, callbacks, recorder);
    output.stats = scheduler.run(pixels);
    output.stats.build_time_s = setup.scene->build_time_s();
    output.width = window.width;
    output.height = window.height;
    output.x0 = window.x0;
    output.y0 = window.y0;
    output.full_width = settings.width;
    output.full_height = settings.height;
    output.channels = film_channels(pixels, window.width, window.height);
    if (settings.sample_range) output.film = std::move(pixels);
  });
  return output;
}

}  // namespace

RenderOutput render(const SceneDescription& scene, const RenderCallbacks& callbacks) {
  return render_impl(scene, callbacks, Instancing::Automatic, nullptr, nullptr);
}

namespace {

/// Builds the scene's acceleration structure (cable plus backdrop) inside a task arena
/// with the scene's thread count, and hands it to `use`; the benchmarks' one way of
/// building what the renderer traces.
template <class Use>
void with_benchmark_scene(const SceneDescription& scene, const BenchmarkOptions& options, Use&& use) {
  const RenderSettings& settings = scene.settings;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    const Camera camera(scene.camera, cable_world_bounds(scene), settings.width, settings.height);
    use(*build_embree_scene(scene, camera, options.instancing));
  });
}

}  // namespace

BuildStats benchmark_build(const SceneDescription& scene, const BenchmarkOptions& options) {
  validate(scene);
  BuildStats stats;
  with_benchmark_scene(scene, options, [&](const EmbreeScene& embree) {
    stats.build_time_s = embree.build_time_s();
    stats.embree_bytes = embree.peak_bytes();
    stats.primitives = embree.primitive_count();
  });
  return stats;
}

BenchmarkStats benchmark_render(const SceneDescription& scene, const BenchmarkOptions& options) {
  BenchmarkStats stats;
  RayRecorder recorder;
  recorder.capacity = options.max_recorded_rays;
  // Keep about `capacity` rays spread over the whole render: a path takes a few rays per
  // sample (6 is generous, so the budget is rarely reached before the last tiles).
  const double expected_rays = 6.0 * double(scene.settings.width) * double(scene.settings.height) *
                               double(std::max(scene.settings.samples_per_pixel, 1));
  recorder.stride = std::max<std::uint64_t>(1, std::uint64_t(expected_rays / double(std::max<std::size_t>(recorder.capacity, 1))));
  const RenderOutput out = render_impl(scene, {}, options.instancing, &recorder, &stats.build);
  stats.render = out.stats;
  stats.path_tracer_rays_per_s = out.stats.time_s > 0 ? double(out.stats.rays) / out.stats.time_s : 0;

  // Re-trace the recorded rays with Embree alone, in parallel like the renderer.
  with_benchmark_scene(scene, options, [&](const EmbreeScene& embree) {
    const auto& rays = recorder.rays;
    std::atomic<std::uint64_t> hits{0};
    const auto start = Clock::now();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
      std::uint64_t local = 0;
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const RecordedRay& ray = rays[i];
        if (ray.shadow) local += embree.occluded(ray.origin, ray.direction, ray.t_max);
        else local += embree.intersect({ray.origin, ray.direction}, ray.t_max).has_value();
      }
      hits += local;
    });
    const double t = seconds_since(start);
    stats.traversal_rays = rays.size();
    stats.traversal_rays_per_s = t > 0 ? double(rays.size()) / t : 0;
  });
  return stats;
}

}  // namespace helix::render
