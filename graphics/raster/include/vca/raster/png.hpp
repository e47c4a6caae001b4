#pragma once
// PNG files of an Image through libpng: 8-bit RGB out (alpha dropped: our images are opaque),
// anything libpng can convert to RGBA8 in.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <span>
#include <vector>

#include <vca/raster/image.hpp>

namespace vca::raster {

/// Encode @p image into @p out. Throws std::invalid_argument for an image whose buffer does not
/// match its size, std::runtime_error if libpng or the stream fails.
void write_png(const Image& image, std::ostream& out);
/// Write @p image to @p path atomically (vca::write_file_atomic: temporary file + rename).
void write_png(const Image& image, const std::filesystem::path& path);
/// The PNG file's bytes.
std::vector<std::uint8_t> encode_png(const Image& image);

/// Decode PNG bytes (any bit depth/colour type) to RGBA8. Throws std::runtime_error.
Image decode_png(std::span<const std::uint8_t> bytes);
/// Read a PNG file. Throws std::runtime_error naming the file.
Image read_png(const std::filesystem::path& path);

}  // namespace vca::raster
