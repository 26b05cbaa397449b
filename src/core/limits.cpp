#include "helix/core/limits.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

#include "helix/core/error.h"

namespace helix {

void check_image_size(const std::string& file, const std::string& key, long long width, long long height,
                      long long channels) {
  if (width <= 0 || height <= 0 || channels <= 0)
    throw InputError(Diagnostic{{file, 0, 0, key}, fmt::format("the image has no pixels ({} x {}, {} channels)",
                                                                 width, height, channels)});
  // In floating point: a lying header may overflow the integer product.
  const double values = double(width) * double(height) * double(channels);
  if (values > double(kMaxImageValues))
    throw InputError(Diagnostic{
        {file, 0, 0, key},
        fmt::format("the image is {} x {} with {} channels: {:.1f} GiB as float, more than the {} GiB Helix reads; "
                    "scale it down (e.g. oiiotool --resize)",
                    width, height, channels, values * 4 / double(1 << 30), kMaxImageValues * 4 >> 30)});
}

}  // namespace helix

namespace helix {

namespace {

// Reads a NUL-terminated name of at most 255 bytes (OpenEXR's limit, 31 in old files).
bool read_name(std::ifstream& in, std::string& name) {
  name.clear();
  for (char c; in.get(c);) {
    if (c == '\0') return true;
    if (name.size() == 255) return false;
    name += c;
  }
  return false;
}

// Bytes of an OpenEXR attribute type that OpenEXR reads by a fixed layout; -1 for types
// whose size field is their size (string, stringvector, opaque types) or that carry
// their own (chlist, preview: checked apart).
int natural_size(const std::string& type) {
  static const std::pair<const char*, int> kSizes[] = {
      {"box2i", 16},  {"box2f", 16},         {"v2i", 8},        {"v2f", 8},         {"v2d", 16},
      {"v3i", 12},    {"v3f", 12},           {"v3d", 24},       {"int", 4},         {"float", 4},
      {"double", 8},  {"compression", 1},    {"lineOrder", 1},  {"envmap", 1},      {"deepImageState", 1},
      {"m33f", 36},   {"m33d", 72},          {"m44f", 64},      {"m44d", 128},      {"chromaticities", 32},
      {"tiledesc", 9}, {"keycode", 28},      {"timecode", 8},   {"rational", 8}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  return -1;
}

// Scanlines in one chunk of a scanline file, by OpenEXR's compression code (OpenEXR's
// technical introduction, "Scan Lines"): none, RLE, ZIPS 1; ZIP, PXR24 16; PIZ, B44,
// B44A, DWAA 32; DWAB 256.
int scanlines_per_chunk(int compression) {
  static constexpr int kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression >= 0 && compression < int(std::size(kLines)) ? kLines[compression] : 1;
}

// A little-endian 32-bit integer, as OpenEXR stores them.
std::int64_t read_int32(std::ifstream& in) {
  unsigned char b[4] = {};
  in.read(reinterpret_cast<char*>(b), 4);
  return std::int32_t(std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                      std::uint32_t(b[3]) << 24);
}

}  // namespace

void check_exr_header(const std::string& file, const std::string& key) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;  // the image library reports unreadable files
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  unsigned char magic[8] = {};
  if (!in.read(reinterpret_cast<char*>(magic), 8) || magic[0] != 0x76 || magic[1] != 0x2f || magic[2] != 0x31 ||
      magic[3] != 0x01)
    return;  // not OpenEXR (or shorter than its magic number): for the image library
  const auto corrupt = [&](const std::string& why) {
    throw InputError(Diagnostic{{file, 0, 0, key}, "not a valid OpenEXR file: " + why});
  };
  // The (first) header: attributes `name\0 type\0 size:int32 value[size]`, ended by an empty name.
  double pixels = 0, width = 0, bytes_per_pixel = 0;
  int compression = 0;
  double tile_pixels = 0;  // a tiled file's tile, x size times y size
  for (std::string name, type;;) {
    if (!read_name(in, name)) corrupt("the header is cut short");
    if (name.empty()) break;
    if (!read_name(in, type)) corrupt("the header is cut short");
    const std::int64_t length = read_int32(in);
    if (!in) corrupt("the header is cut short");
    if (length < 0 || length > size - std::int64_t(in.tellg()))
      corrupt(fmt::format("attribute \"{}\" claims {} bytes, more than the file holds", name, length));
    const std::streamoff value = in.tellg();
    // OpenEXR reads a known type by its own layout, whatever the size field says: where
    // the two disagree its reading goes out of step with the file and later size fields
    // are read from the wrong bytes (unchecked). So they must agree.
    if (const int natural = natural_size(type); natural >= 0 && natural != length)
      corrupt(fmt::format("attribute \"{}\" of type {} has {} bytes, not {}", name, type, length, natural));
    if (name == "dataWindow" && type == "box2i") {
      const double x0 = double(read_int32(in)), y0 = double(read_int32(in));
      const double x1 = double(read_int32(in)), y1 = double(read_int32(in));
      width = x1 - x0 + 1;
      pixels = width * (y1 - y0 + 1);
    } else if (name == "compression" && type == "compression") {
      compression = in.get();
    } else if (name == "tiles" && type == "tiledesc") {
      tile_pixels = double(std::uint32_t(read_int32(in)));
      tile_pixels *= double(std::uint32_t(read_int32(in)));
    } else if (type == "chlist") {
      // name\0, pixel type (0 uint, 1 half, 2 float), 12 more bytes; ended by an empty name.
      std::string channel;
      for (;;) {
        if (!read_name(in, channel)) corrupt("the channel list is cut short");
        if (channel.empty()) break;
        const std::int64_t pixel_type = read_int32(in);
        in.seekg(12, std::ios::cur);
        if (name == "channels") bytes_per_pixel += pixel_type == 1 ? 2 : 4;
      }
      if (in.tellg() != value + length)
        corrupt(fmt::format("attribute \"{}\" (chlist) has {} bytes, not the {} its channels take", name, length,
                            std::int64_t(in.tellg() - value)));
    } else if (type == "preview") {  // width, height, then 4 bytes a pixel
      const double w = double(std::uint32_t(read_int32(in))), h = double(std::uint32_t(read_int32(in)));
      if (8 + 4 * w * h != double(length))
        corrupt(fmt::format("attribute \"{}\" (preview) has {} bytes, not the {:.0f} of its {:.0f} x {:.0f} pixels",
                            name, length, 8 + 4 * w * h, w, h));
    }
    in.seekg(value + length);
  }
  // A decompression bomb: no OpenEXR codec packs pixels 16384:1 (deflate's limit is
  // about 1032:1), so a file that claims more is corrupt, and reading it would only
  // allocate and fail.
  const double allowed = 16384.0 * double(size) + double(4 << 20);
  const double claimed = pixels * bytes_per_pixel;
  if (claimed > allowed)
    corrupt(fmt::format("its {:.0f} pixels of {:.0f} bytes cannot come from {} bytes of file", pixels,
                        bytes_per_pixel, size));
  // OpenEXR allocates buffers for whole chunks (a tile, or all the scanlines of one)
  // before it reads a pixel, even where the image is smaller than a chunk: a 603-byte
  // ZIP file one scanline of 458753 pixels high took 44 MB a buffer (3.5 s under ASan).
  const double chunk = (tile_pixels > 0 ? tile_pixels : width * scanlines_per_chunk(compression)) * bytes_per_pixel;
  if (chunk > allowed)
    corrupt(fmt::format("one chunk of its pixels takes {:.0f} bytes, more than {} bytes of file can hold", chunk,
                        size));
}

std::string image_reader_name(const std::string& file) {
  std::string name = std::filesystem::path(file).extension().string();
  if (!name.empty()) name.erase(0, 1);
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));  // ".Exr" is an EXR
  return name;
}

}  // namespace helix
