#include "environment_light.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "helix/core/error.h"
#include "helix/core/frame.h"
#include "helix/core/math.h"

namespace helix::render {
namespace {

Rgb mul(const Rgb& a, const Rgb& b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }

}  // namespace

// ---------------------------------------------------------------- uplift

LinearRgbUplift::LinearRgbUplift()
    : basis_{RgbIlluminantSpectrum(Rgb{0.6f, 0.2f, 0.2f}), RgbIlluminantSpectrum(Rgb{0.2f, 0.6f, 0.2f}),
             RgbIlluminantSpectrum(Rgb{0.2f, 0.2f, 0.6f})},
      // Inverse of the basis matrix 0.2 J + 0.4 I: 2.5 I - 0.5 J.
      inverse_{{2.0f, -0.5f, -0.5f}, {-0.5f, 2.0f, -0.5f}, {-0.5f, -0.5f, 2.0f}} {}

SampledSpectrum LinearRgbUplift::operator()(const Rgb& rgb, const SampledWavelengths& lambda) const {
  const float c[3] = {rgb.r, rgb.g, rgb.b};
  SampledSpectrum out(0.0f);
  for (int k = 0; k < 3; ++k) {
    const float a = inverse_[k][0] * c[0] + inverse_[k][1] * c[1] + inverse_[k][2] * c[2];
    if (a != 0) out += basis_[k].sample(lambda) * a;
  }
  return out;
}

// ---------------------------------------------------------------- environment

EnvironmentLight::EnvironmentLight(const EnvironmentDesc& desc, const LinearRgbUplift* uplift)
    : scale_(desc.color * desc.intensity),
      rotation_rad_(float(radians(desc.rotation_deg))),
      visible_(desc.visible_to_camera),
      uniform_spectrum_(desc.color * desc.intensity),
      uplift_(uplift) {
  if (!desc.map_path.empty()) {
    auto in = OIIO::ImageInput::open(desc.map_path);
    if (!in) throw InputError(Diagnostic{{desc.map_path, 0, 0, "environment.map"},
                                         "cannot read the environment map: " + OIIO::geterror()});
    const OIIO::ImageSpec& spec = in->spec();
    const int nc = spec.nchannels;
    std::vector<float> px(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(nc));
    if (spec.width <= 0 || spec.height <= 0 || nc <= 0 ||
        !in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data()))
      throw InputError(Diagnostic{{desc.map_path, 0, 0, "environment.map"},
                                  "cannot decode the environment map: " + in->geterror()});
    in->close();
    width_ = spec.width;
    height_ = spec.height;
    texels_.resize(std::size_t(width_) * std::size_t(height_));
    for (std::size_t i = 0; i < texels_.size(); ++i) {
      const float* p = &px[i * std::size_t(nc)];
      const auto ok = [](float v) { return std::isfinite(v) && v > 0 ? v : 0.0f; };
      texels_[i] = nc >= 3 ? Rgb{ok(p[0]), ok(p[1]), ok(p[2])} : Rgb{ok(p[0]), ok(p[0]), ok(p[0])};
    }
    build_distribution();
  } else {
    average_luminance_ = luminance(scale_);
  }
}

EnvironmentLight::EnvironmentLight(std::vector<Rgb> texels, int width, int height, const EnvironmentDesc& desc,
                                   const LinearRgbUplift* uplift)
    : texels_(std::move(texels)),
      width_(width),
      height_(height),
      scale_(desc.color * desc.intensity),
      rotation_rad_(float(radians(desc.rotation_deg))),
      visible_(desc.visible_to_camera),
      uniform_spectrum_(desc.color * desc.intensity),
      uplift_(uplift) {
  if (width_ <= 0 || height_ <= 0 || texels_.size() != std::size_t(width_) * std::size_t(height_))
    throw InputError("environment: texel count does not match the size");
  build_distribution();
}

void EnvironmentLight::build_distribution() {
  std::vector<float> f(texels_.size());
  double sum = 0, weight = 0;
  for (int j = 0; j < height_; ++j) {
    const float sin_t = std::sin(kPiF * (float(j) + 0.5f) / float(height_));
    for (int i = 0; i < width_; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(width_) + std::size_t(i);
      const float lum = std::max(0.0f, luminance(mul(texels_[k], scale_)));
      f[k] = lum * sin_t;
      sum += double(lum) * sin_t;
      weight += sin_t;
    }
  }
  average_luminance_ = weight > 0 ? float(sum / weight) : 0.0f;
  distribution_ = Distribution2D(f, std::size_t(width_), std::size_t(height_));
}

Vec3f EnvironmentLight::direction_from_uv(float u, float v) const {
  const float theta = kPiF * v, phi = 2 * kPiF * u + rotation_rad_;
  const float st = std::sin(theta);
  return {st * std::cos(phi), st * std::sin(phi), std::cos(theta)};
}

void EnvironmentLight::uv_from_direction(const Vec3f& d, float* u, float* v) const {
  // atan2 rather than acos: accurate near the poles, where sin(theta) enters the pdf.
  const float theta = std::atan2(std::sqrt(d.x * d.x + d.y * d.y), d.z);
  float phi = std::atan2(d.y, d.x) - rotation_rad_;
  phi = std::fmod(phi, 2 * kPiF);
  if (phi < 0) phi += 2 * kPiF;
  *u = std::min(phi / (2 * kPiF), std::nextafter(1.0f, 0.0f));
  *v = std::min(theta / kPiF, std::nextafter(1.0f, 0.0f));
}

Rgb EnvironmentLight::emitted_rgb(const Vec3f& direction) const {
  if (texels_.empty()) return scale_;
  float u, v;
  uv_from_direction(direction, &u, &v);
  const int i = std::min(width_ - 1, int(u * float(width_)));
  const int j = std::min(height_ - 1, int(v * float(height_)));
  return mul(texels_[std::size_t(j) * std::size_t(width_) + std::size_t(i)], scale_);
}

SampledSpectrum EnvironmentLight::emitted(const Vec3f& direction, const SampledWavelengths& lambda) const {
  if (texels_.empty()) return uniform_spectrum_.sample(lambda);
  const Rgb c = emitted_rgb(direction);
  return uplift_ ? (*uplift_)(c, lambda) : SampledSpectrum(luminance(c));
}

bool EnvironmentLight::cosine_sampled(const LightSampleContext& ctx) {
  return ctx.reflection_only && length_squared(ctx.n) > 0;
}

float EnvironmentLight::importance(const LightSampleContext&) const {
  return kPiF * average_luminance_;  // the irradiance of a surface open to a uniform sky
}

std::optional<LightSample> EnvironmentLight::sample(const LightSampleContext& ctx, Sample2 u,
                                                    const SampledWavelengths& lambda) const {
  LightSample s;
  s.distance = INFINITY;
  if (texels_.empty()) {
    if (cosine_sampled(ctx)) {
      const Vec3f local = sample_cosine_hemisphere(u);
      if (!(local.z > 0)) return std::nullopt;
      s.wi = normalize(Frame3f::from_normal(ctx.n).to_world(local));
      s.pdf = local.z * kInvPiF;
    } else {
      s.wi = sample_uniform_sphere(u);
      s.pdf = kUniformSpherePdf;
    }
    s.L = uniform_spectrum_.sample(lambda);
    return s;
  }
  float mu, mv, pdf_uv;
  distribution_.sample(u.x, u.y, &mu, &mv, &pdf_uv);
  const float sin_t = std::sin(kPiF * mv);
  if (!(pdf_uv > 0) || !(sin_t > 0)) return std::nullopt;
  s.wi = direction_from_uv(mu, mv);
  s.pdf = pdf_uv / (2 * kPiF * kPiF * sin_t);
  s.L = emitted(s.wi, lambda);
  return s;
}

float EnvironmentLight::pdf(const LightSampleContext& ctx, const Vec3f& direction) const {
  if (texels_.empty()) return cosine_sampled(ctx) ? std::max(0.0f, dot(ctx.n, direction)) * kInvPiF : kUniformSpherePdf;
  float u, v;
  uv_from_direction(direction, &u, &v);
  const float sin_t = std::sin(kPiF * v);
  if (!(sin_t > 0)) return 0;
  return distribution_.pdf(u, v) / (2 * kPiF * kPiF * sin_t);
}

}  // namespace helix::render
