#include "tile_scheduler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "adaptive.h"

namespace helix::render {
namespace {

constexpr int kTileSize = 16;
// With a time limit and no threshold, every pixel gets this many samples before the
// rounds start to favour the noisy ones.
constexpr std::uint32_t kTimeLimitedPilot = 16;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

TileScheduler::TileScheduler(const PathIntegrator& integrator, const RenderSettings& settings,
                             const PixelWindow& window, const RenderCallbacks& callbacks, RayRecorder* recorder)
    : integrator_(integrator), settings_(settings), window_(window), callbacks_(callbacks), recorder_(recorder) {
  for (int ty = 0; ty < window.height; ty += kTileSize)
    for (int tx = 0; tx < window.width; tx += kTileSize)
      tiles_.push_back({tx, ty, std::min(tx + kTileSize, window.width), std::min(ty + kTileSize, window.height)});
  // A sample range is one part of a split render: it takes every sample of the range,
  // since whether a pixel has converged is a property of the merged whole.
  const bool part = settings.sample_range.has_value();
  adaptive_ = settings.noise_threshold > 0 && !part;
  time_limited_ = settings.time_limit_s > 0 && !part;
  if (part) first_sample_ = std::uint32_t(std::max(0, (*settings.sample_range)[0]));
  const int end = part ? (*settings.sample_range)[1] : settings.samples_per_pixel;
  max_spp_ = std::uint32_t(std::max(end - int(first_sample_), 1));
  min_spp_ = adaptive_ ? std::clamp<std::uint32_t>(std::uint32_t(std::max(settings.min_samples, 2)), 1, max_spp_) : max_spp_;
}

bool TileScheduler::should_stop() {
  if (stop_.load(std::memory_order_relaxed)) return true;
  if (callbacks_.cancel && callbacks_.cancel->load()) {
    cancelled_ = true;
    stop_ = true;
  } else if (time_limited_ && sampled_everywhere_.load(std::memory_order_relaxed) &&
             now_s() - start_s_ > settings_.time_limit_s) {
    stop_ = true;
  }
  return stop_;
}

void TileScheduler::report(bool done) {
  if (!callbacks_.progress) return;
  bool expected = false;
  if (!reporting_.compare_exchange_strong(expected, true)) {
    if (!done) return;
    while (reporting_.exchange(true)) {
    }
  }
  const double t = now_s();
  if (done || t - last_report_s_ >= 0.1) {
    last_report_s_ = t;
    ProgressInfo info;
    info.elapsed_s = t - start_s_;
    const double planned = double(std::max<std::size_t>(1, std::size_t(window_.width) * std::size_t(window_.height))) * max_spp_;
    const double d = double(samples_done_.load());
    info.fraction = done ? 1.0 : std::min(1.0, d / planned);
    info.samples_per_second = info.elapsed_s > 0 ? d / info.elapsed_s : 0;
    info.eta_s = info.samples_per_second > 0 && !done ? std::max(0.0, planned - d) / info.samples_per_second : 0;
    info.done = done;
    callbacks_.progress(info);
  }
  reporting_ = false;
}

void TileScheduler::record(const std::vector<RecordedRay>& rays) {
  if (!recorder_ || rays.empty()) return;
  std::lock_guard lock(recorder_->mutex);
  const std::size_t room = recorder_->capacity > recorder_->rays.size() ? recorder_->capacity - recorder_->rays.size() : 0;
  recorder_->rays.insert(recorder_->rays.end(), rays.begin(), rays.begin() + std::ptrdiff_t(std::min(room, rays.size())));
}

void TileScheduler::render_tile(const Tile& tile, std::vector<PixelSums>& pixels, std::uint32_t count) {
  TraceCounters counters;
  std::vector<RecordedRay> recorded;
  if (recorder_) {
    counters.record = &recorded;
    counters.record_stride = std::max<std::uint64_t>(1, recorder_->stride);
  }
  std::uint64_t samples = 0;
  for (int y = tile.y0; y < tile.y1 && !should_stop(); ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      const std::size_t index = std::size_t(y) * std::size_t(window_.width) + std::size_t(x);
      PixelSums& px = pixels[index];
      PixelProgress& progress = progress_[index];
      if (progress.converged || progress.resting) continue;
      const std::uint32_t end = std::min(max_spp_, px.samples + count);
      for (std::uint32_t k = px.samples; k < end; ++k, ++samples) {
        const std::uint32_t i = first_sample_ + k;
        add_sample(px, integrator_.sample(x + window_.x0, y + window_.y0, i, counters), i);
      }
      if (px.samples >= max_spp_) progress.converged = true;
    }
  samples_done_ += samples;
  rays_ += counters.rays;
  record(recorded);
  report(false);
}

RenderStats TileScheduler::run(std::vector<PixelSums>& pixels) {
  start_s_ = now_s();
  progress_.assign(pixels.size(), PixelProgress{});
  // Adaptive: everyone gets min_spp, then rounds of half that; uniform: rounds of 16.
  // A pixel takes at most one round's samples per round (one that rested does not
  // catch up), until it converges or reaches max_spp.
  // With a time limit the first round is one sample everywhere, which the clock cannot
  // interrupt (a limit shorter than one pass must not leave tiles black), and uniform
  // rounds are 4 samples, so that where the clock stops the render the tiles' sample
  // counts differ little.
  const std::uint32_t round = adaptive_ ? std::max<std::uint32_t>(4, min_spp_ / 2) : (time_limited_ ? 4 : 16);
  const std::uint32_t pilot = adaptive_ ? min_spp_ : round;  // samples before the first convergence test
  std::uint32_t done = 0;
  std::uint32_t count = time_limited_ ? 1 : pilot;
  for (;;) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles_.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t t = r.begin(); t != r.end(); ++t) render_tile(tiles_[t], pixels, count);
    });
    done += count;
    sampled_everywhere_ = true;
    if (stop_ || std::all_of(progress_.begin(), progress_.end(), [](const PixelProgress& p) { return p.converged; }))
      break;
    if (done < pilot) {
      count = pilot - done;  // finish the pilot pass first
      continue;
    }
    if (adaptive_)
      update_convergence(pixels, progress_, window_.width, window_.height, settings_.noise_threshold, min_spp_);
    else if (time_limited_ && done >= kTimeLimitedPilot)
      rest_quiet_half(pixels, progress_, window_.width, window_.height);
    count = round;
  }
  RenderStats stats;
  stats.time_s = now_s() - start_s_;
  stats.samples = samples_done_;
  stats.rays = rays_;
  stats.cancelled = cancelled_;
  stats.stopped_early = stop_.load();
  report(true);
  return stats;
}

}  // namespace helix::render
