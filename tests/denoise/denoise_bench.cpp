// Denoiser timing at catalog size (1600x1000): run by hand, e.g.
//   build/<dir>/tests/denoise/denoise_bench --benchmark_counters_tabular=true
// Arguments: width, height, threads.
#include <benchmark/benchmark.h>

#include "helix/denoise/denoise.h"
#include "synthetic.h"

namespace helix::denoise {
namespace {

void BM_Denoise(benchmark::State& state) {
  test::Synthetic s;
  s.width = static_cast<int>(state.range(0));
  s.height = static_cast<int>(state.range(1));
  s.sigma = 0.3f;
  s.colour = [](int x, int y) { return test::Rgb{0.2f + 0.3f * float((x / 7) % 2), 0.5f, 0.1f + 1e-4f * float(y)}; };
  s.albedo = [](int x, int) { return test::Rgb{0.3f + 0.4f * float((x / 7) % 2), 0.5f, 0.5f}; };
  s.element = [](int x, int y) { return (x / 40 + y / 25) % 5; };
  const image::Image in = test::make_render(s);
  DenoiseOptions options;
  options.threads = static_cast<int>(state.range(2));
  for (auto _ : state) {
    image::Image out = denoise(in, options);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.counters["Mpixel/s"] = benchmark::Counter(double(s.width) * s.height * double(state.iterations()) / 1e6,
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Denoise)->Args({256, 160, 2})->Args({1600, 1000, 2})->Args({1600, 1000, 1})->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace helix::denoise

BENCHMARK_MAIN();
