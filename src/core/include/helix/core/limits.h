#pragma once
// Bounds on the work and memory one input may ask for. Helix runs unattended (batch jobs,
// CI, farms), where a typo such as `count = 100000` or an image header that claims a
// billion pixels must end in an error naming the input, not in std::bad_alloc or the
// OOM killer. Commands that build geometry let the user lift the geometry bound with
// --force; the image bound is fixed.
#include <cstdint>
#include <string>

namespace helix {

/// Images read (compared, denoised, merged, environment maps) hold at most this many
/// float values, width x height x channels: 1 GiB. An 8K x 4K RGBA map is 134 M values.
inline constexpr std::uint64_t kMaxImageValues = std::uint64_t(1) << 28;

/// Throws InputError naming `file` (and `key`, if any) when an image of that size has no
/// pixels or more than kMaxImageValues values: checked on the header, before reading.
void check_image_size(const std::string& file, const std::string& key, long long width, long long height,
                      long long channels);

/// Geometry built for one render without --force: curve segments plus triangles. At
/// about 150 bytes each with Embree's BVH (helix/assembly/assemble.h), 30 M primitives
/// are 4.5 GB, far beyond any catalog shot.
inline constexpr std::uint64_t kMaxPrimitives = 30'000'000;

}  // namespace helix

namespace helix {

/// Throws InputError naming `file` (and `key`) when the file is an OpenEXR file whose
/// header is cut short or claims an attribute larger than the file: checked before the
/// OpenEXR library reads it, which allocates what a corrupt size field claims.
void check_exr_header(const std::string& file, const std::string& key);

/// The name to create an image reader from: the file's extension without the dot, in
/// lower case ("exr"), empty without one. Readers are made from it, not from the file:
/// given a file, OpenImageIO probes every other format when the extension's reader
/// refuses it, and some of them took a corrupt 357-byte .exr for a 12663 x 2053 image
/// (a fuzz timeout).
std::string image_reader_name(const std::string& file);

}  // namespace helix
