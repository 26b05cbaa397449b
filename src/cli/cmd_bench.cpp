// `helix bench SCENE`: how close the path tracer runs to the hardware limit, and what
// curves and instancing cost or save. Prints ratios, not just times: path-tracer rays/s
// over Embree traversal-only rays/s for the same rays.
#include <fmt/format.h>

#include <cstdio>

#include "app.h"
#include "helix/assembly/assemble.h"
#include "command.h"
#include "helix/render/render.h"

namespace helix::cli {

Command add_bench_command(CLI::App& root) {
  struct Options {
    std::string scene;
    std::vector<std::string> overrides;
    int spp = 16;
    int width = 320, height = 200;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand("bench", "Benchmark: traversal vs path-tracer rays/s, curves vs meshes, instancing");
  app->add_option("scene", options->scene, "Scene file (.toml)")->required();
  app->add_option("--spp", options->spp, "Samples per pixel for each run (default 16; fewer measure fixed per-render costs more than tracing)")->check(CLI::PositiveNumber);
  app->add_option("--width", options->width, "Image width (default 320)")->check(CLI::Range(8, 8192));
  app->add_option("--height", options->height, "Image height (default 200)")->check(CLI::Range(8, 8192));
  add_set_option(*app, options->overrides);

  return {app, [options] {
            const LoadedCable loaded = load_cable(options->scene, options->overrides);
            struct Variant {
              const char* name;
              bool meshes;
              render::Instancing instancing;
              bool chords = true;  // round wires traced as chords, or as Embree's cubic B-splines
              bool tubes = false;  // the chords as quad tubes
            };
            using render::Instancing;
            const Variant variants[] = {{"tubes, automatic", false, Instancing::Automatic, true, true},
                                        {"curves, automatic", false, Instancing::Automatic},
                                        {"curves, instanced", false, Instancing::Instanced},
                                        {"curves, flattened", false, Instancing::Flattened},
                                        {"B-splines, automatic", false, Instancing::Automatic, false},
                                        {"meshes, instanced", true, Instancing::Instanced},
                                        {"meshes, flattened", true, Instancing::Flattened}};
            std::printf("%-20s %10s %12s %12s %14s %14s %8s %12s\n", "geometry", "build s", "embree MiB", "primitives",
                        "trace Mray/s", "path Mray/s", "ratio", "samples/s");
            for (const Variant& v : variants) {
              render::SceneDescription description = loaded.scene.description;
              description.settings.width = options->width;
              description.settings.height = options->height;
              description.settings.samples_per_pixel = options->spp;
              description.settings.min_samples = options->spp;
              description.settings.noise_threshold = 0;
              description.settings.curves_as_meshes = v.meshes;
              description.settings.curves_as_chords = v.chords;
              description.settings.curves_as_tubes = v.tubes;
              assembly::AssembleOptions assemble;
              assemble.curves_as_meshes = v.meshes;
              assembly::assemble_geometry(loaded.cables, loaded.scene, description, assemble);
              render::BenchmarkOptions bench;
              bench.instancing = v.instancing;
              const render::BenchmarkStats s = render::benchmark_render(description, bench);
              const double samples_per_s = s.render.time_s > 0 ? double(s.render.samples) / s.render.time_s : 0;
              std::printf("%-20s %10.3f %12.1f %12llu %14.2f %14.2f %8.3f %12.0f\n", v.name, s.build.build_time_s,
                          double(s.build.embree_bytes) / (1024.0 * 1024.0),
                          static_cast<unsigned long long>(s.build.primitives), s.traversal_rays_per_s * 1e-6,
                          s.path_tracer_rays_per_s * 1e-6,
                          s.traversal_rays_per_s > 0 ? s.path_tracer_rays_per_s / s.traversal_rays_per_s : 0,
                          samples_per_s);
            }
            std::printf("ratio = path-tracer rays/s / traversal-only rays/s for the same rays (1 = hardware limit)\n");
            return 0;
          }};
}

}  // namespace helix::cli
