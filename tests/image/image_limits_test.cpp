// Images are checked before they are read: sizes Helix will not allocate, and OpenEXR
// headers whose size fields the file cannot hold (helix/core/limits.h).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>

#include "helix/core/error.h"
#include "helix/core/limits.h"
#include "helix/image/color_management.h"
#include "helix/image/image.h"
#include "test_util.h"

namespace helix::image {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics().front().message;
  }
  return "";
}

TEST(ImageLimits, SizesPastTheBoundOrWithoutPixelsAreRefusedNamingFileAndKey) {
  EXPECT_NO_THROW(check_image_size("a.exr", "", 8192, 4096, 4));  // 134 M values
  const std::string big = message_of([] { check_image_size("big.exr", "", 32768, 16384, 3); });
  EXPECT_NE(big.find("32768 x 16384 with 3 channels: 6.0 GiB"), std::string::npos) << big;
  EXPECT_NE(big.find("more than the 1 GiB"), std::string::npos) << big;
  // A header's product that overflows 64-bit integers is still refused.
  EXPECT_THROW(check_image_size("lie.exr", "", 1ll << 40, 1ll << 40, 1ll << 20), InputError);
  EXPECT_NE(message_of([] { check_image_size("e.exr", "", 0, 4, 3); }).find("no pixels"), std::string::npos);
  try {
    check_image_size("env.hdr", "environment.map", -1, 4, 3);
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().where.file, "env.hdr");
    EXPECT_EQ(e.diagnostics().front().where.key, "environment.map");
  }
}

TEST(ImageLimits, ExrWhoseAttributeClaimsMoreThanTheFileIsRefusedBeforeOpenExrReadsIt) {
  const fs::path dir = test::fresh_dir();
  const fs::path good = dir / "good.exr";
  write_exr(Image::filled(4, 3, {"R", "G", "B"}, 0.5f), good, {});
  EXPECT_NO_THROW(check_exr_header(good.string(), ""));
  EXPECT_EQ(read_image(good).width, 4);

  // The first attribute's size field (after the 8-byte magic and version, its name and
  // type) made 1.6 GB in a file of a few hundred bytes.
  std::ifstream in(good, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::size_t name_end = bytes.find('\0', 8), type_end = bytes.find('\0', name_end + 1);
  ASSERT_NE(type_end, std::string::npos);
  const std::string name = bytes.substr(8, name_end - 8);
  bytes.replace(type_end + 1, 4, std::string("\x00\x00\x80\x60", 4));
  const fs::path bad = dir / "bad.exr";
  std::ofstream(bad, std::ios::binary) << bytes;
  const std::string message = message_of([&] { (void)read_image(bad); });
  EXPECT_NE(message.find("not a valid OpenEXR file: attribute \"" + name + "\" claims"), std::string::npos) << message;

  // Cut inside the header.
  const fs::path cut = dir / "cut.exr";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, type_end);
  EXPECT_NE(message_of([&] { (void)read_image(cut); }).find("cut short"), std::string::npos);
  // Not OpenEXR at all: left to the image library's own error.
  const fs::path text = dir / "text.exr";
  std::ofstream(text) << "hello";
  EXPECT_NO_THROW(check_exr_header(text.string(), ""));
  EXPECT_THROW((void)read_image(text), InputError);
}

TEST(ImageLimits, ExrWhoseChunkBuffersTheFileCannotFillIsRefused) {
  // OpenEXR allocates whole chunks (16 scanlines for ZIP) before reading: one scanline
  // 458753 pixels wide claims 2.75 MB of pixels, within the bomb bound for a few hundred
  // bytes, but 44 MB a chunk buffer.
  const fs::path dir = test::fresh_dir();
  const auto one_wide_line = [&](const std::string& compression) {
    const fs::path path = dir / (compression + ".exr");
    write_exr(Image::filled(4, 1, {"R", "G", "B"}, 0.5f), path, {ExrPixelType::kHalf, compression});
    EXPECT_NO_THROW(check_exr_header(path.string(), "")) << compression;  // 4 pixels: fine
    std::ifstream in(path, std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    in.close();
    const std::size_t window = bytes.find(std::string("dataWindow\0box2i\0", 17));
    EXPECT_NE(window, std::string::npos);
    if (window != std::string::npos)  // after the name, type and size: x0, y0, then x1
      bytes.replace(window + 17 + 4 + 8, 4, std::string("\x00\x00\x07\x00", 4));  // x1 = 458752
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  };
  const fs::path zip = one_wide_line("zip");
  const std::string message = message_of([&] { check_exr_header(zip.string(), ""); });
  EXPECT_NE(message.find("one chunk of its pixels takes 44040288 bytes"), std::string::npos) << message;
  // Uncompressed, a chunk is one scanline: the same pixels pass.
  EXPECT_NO_THROW(check_exr_header(one_wide_line("none").string(), ""));
}

TEST(ImageLimits, AFileIsReadOnlyAsTheFormatItsExtensionNames) {
  // OpenImageIO's open() tries every other reader when the extension's refuses a file;
  // the fuzzer found a corrupt .exr that one of them took as a 12663 x 2053 image.
  const fs::path dir = test::fresh_dir();
  const fs::path png = dir / "small.png", exr = dir / "small.exr";
  write_display_referred(Image::filled(4, 3, {"R", "G", "B"}, 0.5f), png);
  EXPECT_EQ(read_image(png).width, 4);
  fs::copy_file(png, exr);
  const std::string message = message_of([&] { (void)read_image(exr); });
  EXPECT_NE(message.find("cannot read image"), std::string::npos) << message;
}

}  // namespace
}  // namespace helix::image
