#include "film_layout.h"

#include <bit>
#include <type_traits>

namespace helix::farm {
namespace {

/// Calls visit(name, field) for every field of the pixel, in the one order that names,
/// encoding and decoding share.
template <class Pixel, class Visit>
void visit_fields(Pixel& p, Visit&& visit) {
  static constexpr const char* kRadianceSum[3] = {"film.radiance.sum.R", "film.radiance.sum.G", "film.radiance.sum.B"};
  static constexpr const char* kRadianceSq[3] = {"film.radiance.sum_sq.R", "film.radiance.sum_sq.G",
                                                 "film.radiance.sum_sq.B"};
  static constexpr const char* kEven[3] = {"film.even.R", "film.even.G", "film.even.B"};
  static constexpr const char* kAlbedoSum[3] = {"film.albedo.sum.R", "film.albedo.sum.G", "film.albedo.sum.B"};
  static constexpr const char* kAlbedoSq[3] = {"film.albedo.sum_sq.R", "film.albedo.sum_sq.G", "film.albedo.sum_sq.B"};
  static constexpr const char* kNormalSum[3] = {"film.normal.sum.X", "film.normal.sum.Y", "film.normal.sum.Z"};
  static constexpr const char* kNormalSq[3] = {"film.normal.sum_sq.X", "film.normal.sum_sq.Y", "film.normal.sum_sq.Z"};
  for (int c = 0; c < 3; ++c) visit(kRadianceSum[c], p.radiance.sum[c]);
  for (int c = 0; c < 3; ++c) visit(kRadianceSq[c], p.radiance.sum_sq[c]);
  for (int c = 0; c < 3; ++c) visit(kEven[c], p.even[c]);
  visit("film.even_samples", p.even_samples);
  static constexpr const char* kBlock[3] = {"film.block.R", "film.block.G", "film.block.B"};
  for (int c = 0; c < 3; ++c) visit(kBlock[c], p.block[c]);
  visit("film.block_samples", p.block_samples);
  visit("film.block_log2", p.block_log2);
  visit("film.alpha", p.alpha);
  for (int c = 0; c < 3; ++c) visit(kAlbedoSum[c], p.albedo.sum[c]);
  for (int c = 0; c < 3; ++c) visit(kAlbedoSq[c], p.albedo.sum_sq[c]);
  for (int c = 0; c < 3; ++c) visit(kNormalSum[c], p.normal.sum[c]);
  for (int c = 0; c < 3; ++c) visit(kNormalSq[c], p.normal.sum_sq[c]);
  visit("film.depth.sum", p.depth.sum[0]);
  visit("film.depth.sum_sq", p.depth.sum_sq[0]);
  visit("film.catcher.unoccluded", p.catcher_unoccluded);
  visit("film.catcher.visible", p.catcher_visible);
  visit("film.catcher.count", p.catcher_count);
  visit("film.first.depth", p.first_depth);
  visit("film.first.element", p.element);
  visit("film.first.layer", p.layer);
  visit("film.first.material", p.material);
  visit("film.samples", p.samples);
}

}  // namespace

const std::vector<std::string>& film_channel_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    render::PixelSums p;
    visit_fields(p, [&](const char* name, auto& field) {
      if constexpr (sizeof(field) == 8) {
        names.push_back(std::string(name) + ".hi");
        names.push_back(std::string(name) + ".lo");
      } else {
        names.push_back(name);
      }
    });
    return names;
  }();
  return kNames;
}

void encode_pixel(const render::PixelSums& pixel, std::vector<std::uint32_t>& words) {
  visit_fields(pixel, [&](const char*, const auto& field) {
    if constexpr (sizeof(field) == 8) {
      const auto bits = std::bit_cast<std::uint64_t>(field);
      words.push_back(std::uint32_t(bits >> 32));
      words.push_back(std::uint32_t(bits));
    } else {
      words.push_back(std::bit_cast<std::uint32_t>(field));
    }
  });
}

render::PixelSums decode_pixel(const std::uint32_t* words) {
  render::PixelSums pixel;
  visit_fields(pixel, [&](const char*, auto& field) {
    using T = std::remove_reference_t<decltype(field)>;
    if constexpr (sizeof(field) == 8) {
      field = std::bit_cast<T>((std::uint64_t(words[0]) << 32) | words[1]);
      words += 2;
    } else {
      field = std::bit_cast<T>(*words++);
    }
  });
  return pixel;
}

}  // namespace helix::farm
