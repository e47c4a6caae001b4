// PNG: encode/decode round trip of every pixel, the file's header (8-bit RGB), the atomic file
// write, and errors for missing, truncated and non-PNG input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include <vca/raster/png.hpp>

using namespace vca::raster;
namespace fs = std::filesystem;

namespace {
// Every channel value and many combinations appear: r = x, g = y, b = (x * y) mod 256.
Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x), p[1] = static_cast<std::uint8_t>(y), p[2] = static_cast<std::uint8_t>(x * y);
    }
  return img;
}
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("vca_raster_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t i) {
  return (std::uint32_t{b[i]} << 24) | (std::uint32_t{b[i + 1]} << 16) | (std::uint32_t{b[i + 2]} << 8) | b[i + 3];
}
}  // namespace

TEST(Png, EncodeDecodeRoundTripIsExact) {
  for (auto [w, h] : {std::pair{256, 256}, {1, 1}, {301, 7}}) {
    const Image img = pattern(w, h);
    const auto bytes = encode_png(img);
    // Signature, then IHDR: width, height, bit depth 8, colour type 2 (RGB: alpha dropped).
    ASSERT_GT(bytes.size(), 33u);
    EXPECT_EQ(bytes[0], 0x89);
    EXPECT_EQ(bytes[1], 'P');
    EXPECT_EQ(be32(bytes, 16), static_cast<std::uint32_t>(w));
    EXPECT_EQ(be32(bytes, 20), static_cast<std::uint32_t>(h));
    EXPECT_EQ(bytes[24], 8);
    EXPECT_EQ(bytes[25], 2);
    const Image back = decode_png(bytes);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    ASSERT_EQ(back.rgba.size(), img.rgba.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < img.rgba.size(); ++i) differing += back.rgba[i] != img.rgba[i];
    EXPECT_EQ(differing, 0u) << w << "x" << h;
  }
}

TEST(Png, FileWriteIsAtomicAndReadsBack) {
  const fs::path dir = temp_dir("file");
  const fs::path file = dir / "a.png";
  const Image img = pattern(64, 32);
  write_png(img, file);
  const Image back = read_png(file);
  EXPECT_EQ(back.width, 64);
  EXPECT_TRUE(back.rgba == img.rgba);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary left behind
  EXPECT_THROW(write_png(img, dir / "missing" / "b.png"), std::exception);
  fs::remove_all(dir);
}

TEST(Png, BadInputThrows) {
  EXPECT_THROW(read_png("/nonexistent/x.png"), std::runtime_error);
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'};
  EXPECT_THROW(decode_png(text), std::runtime_error);
  auto bytes = encode_png(pattern(40, 40));
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(decode_png(bytes), std::runtime_error);
  Image broken(4, 4);
  broken.rgba.resize(7);
  EXPECT_THROW(encode_png(broken), std::invalid_argument);
}
