#include "helix/image/image.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <stdexcept>

#include "helix/core/error.h"
#include "helix/core/limits.h"
#include "helix/image/atomic_file.h"
#include "helix/image/file_kinds.h"

namespace helix::image {

namespace fs = std::filesystem;

Image Image::filled(int width, int height, std::vector<std::string> channels, float fill) {
  if (width < 0 || height < 0) throw std::invalid_argument("image size must not be negative");
  Image image;
  image.width = width;
  image.height = height;
  image.channels = std::move(channels);
  image.pixels.assign(image.num_pixels() * image.channels.size(), fill);
  return image;
}

int Image::channel_index(std::string_view name) const {
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c] == name) return static_cast<int>(c);
  }
  return -1;
}

void Image::check_shape() const {
  if (width < 0 || height < 0 || pixels.size() != num_pixels() * channels.size()) {
    throw std::invalid_argument(fmt::format("image of {}x{} with {} channels holds {} values", width, height,
                                            channels.size(), pixels.size()));
  }
}

Image select_channels(const Image& image, const std::vector<std::string>& names) {
  std::vector<int> source;
  for (const std::string& name : names) {
    const int c = image.channel_index(name);
    if (c < 0) throw std::invalid_argument(fmt::format("image has no channel '{}'", name));
    source.push_back(c);
  }
  Image out = Image::filled(image.width, image.height, names);
  out.metadata = image.metadata;
  const std::size_t n_in = image.channels.size(), n_out = names.size();
  for (std::size_t p = 0; p < image.num_pixels(); ++p) {
    for (std::size_t c = 0; c < n_out; ++c) {
      out.pixels[p * n_out + c] = image.pixels[p * n_in + static_cast<std::size_t>(source[c])];
    }
  }
  return out;
}

void set_render_metadata(Image& image, const RenderMetadata& info) {
  image.metadata[metadata_key::kSceneFile] = info.scene_file;
  image.metadata[metadata_key::kSceneHash] = info.scene_hash;
  image.metadata[metadata_key::kVersion] = info.version;
  image.metadata[metadata_key::kSamples] = fmt::format("{}", info.samples);
  image.metadata[metadata_key::kRenderTime] = fmt::format("{:.3f}", info.render_time_s);
  image.metadata[metadata_key::kSeed] = fmt::format("{}", info.seed);
}

Image read_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(Diagnostic{{path.string(), 0, 0, ""}, "no such image file"});
  }
  check_exr_header(path.string(), "");
  // Values as stored: no premultiplication of PNG / TIFF colour by its alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // Only the reader the extension names (helix/core/limits.h).
  auto input = OIIO::ImageInput::create(image_reader_name(path.string()));
  OIIO::ImageSpec spec;
  if (!input || !input->open(path.string(), spec, config)) {
    const std::string why = input ? input->geterror() : OIIO::geterror();
    throw InputError(Diagnostic{{path.string(), 0, 0, ""}, "cannot read image: " + why});
  }
  check_image_size(path.string(), "", spec.width, spec.height, spec.nchannels);
  Image image = Image::filled(spec.width, spec.height, {});
  for (int c = 0; c < spec.nchannels; ++c) image.channels.push_back(spec.channel_name(c));
  image.pixels.assign(image.num_pixels() * image.channels.size(), 0.0f);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw InputError(Diagnostic{{path.string(), 0, 0, ""}, "cannot read pixels: " + input->geterror()});
  }
  for (const OIIO::ParamValue& attribute : spec.extra_attribs) {
    if (attribute.type() == OIIO::TypeDesc::STRING) {
      image.metadata[attribute.name().string()] = attribute.get_string();
    }
  }
  input->close();
  return image;
}

namespace {

/// Throws helix::InputError naming the path when OIIO cannot write its extension.
std::unique_ptr<OIIO::ImageOutput> create_output(const fs::path& path) {
  auto output = OIIO::ImageOutput::create(path.string());
  if (!output) {
    throw InputError(Diagnostic{{path.string(), 0, 0, ""},
                                fmt::format("cannot write images with extension '{}'", path.extension().string())});
  }
  return output;
}

}  // namespace

void write_exr(const Image& image, const fs::path& path, const ExrOptions& options) {
  image.check_shape();
  if (image.channels.empty() || image.width == 0 || image.height == 0) {
    throw std::invalid_argument(fmt::format("cannot write '{}': empty image", path.string()));
  }
  if (!is_exr_file(path)) {
    throw InputError(Diagnostic{{path.string(), 0, 0, ""}, "an OpenEXR file name must end in .exr"});
  }
  OIIO::ImageSpec spec(image.width, image.height, image.num_channels(),
                       options.pixel_type == ExrPixelType::kHalf ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  spec.alpha_channel = image.channel_index("A");
  const int z = image.channel_index("Z");
  spec.z_channel = z;
  spec.attribute("compression", options.compression);
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);

  write_atomically(path, [&](const fs::path& temporary) {
    auto output = create_output(path);
    if (!output->open(temporary.string(), spec)) {
      throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), output->geterror()));
    }
    if (!output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !output->close()) {
      throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), output->geterror()));
    }
  });
}

}  // namespace helix::image
