#pragma once
// An RGBA8 raster image and its PNG file form (libpng).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <new>
#include <utility>
#include <vector>

namespace vca::render {

/// An 8-bit sRGB colour.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

/// Allocator for pixel buffers: elements are default-initialised (no zero fill: the renderer
/// writes every pixel), and buffers of >= 4 MiB are 2 MiB-aligned with a transparent-huge-page
/// hint on Linux. First touch of fresh memory is what a cold render mostly pays for on small
/// VMs (~25 us per 4 KiB page measured here: 55 ms for one 1920x1080 RGBA image).
template <class T>
struct PixelAllocator {
  using value_type = T;
  PixelAllocator() = default;
  template <class U>
  PixelAllocator(const PixelAllocator<U>&) noexcept {}
  T* allocate(std::size_t n);
  void deallocate(T* p, std::size_t n) noexcept;
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const PixelAllocator<U>&) const noexcept {
    return true;
  }
};
extern template struct PixelAllocator<std::uint8_t>;

/// RGBA8 pixels, row 0 at the TOP (image convention, unlike OpenGL's bottom-up buffer).
/// Pixel (x, y) covers [x, x+1) x [y, y+1) in continuous pixel coordinates (x right, y down).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> rgba;  ///< width * height * 4 bytes

  Image() = default;
  Image(int w, int h, Rgb8 fill = {255, 255, 255});
  Rgb8 at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2]};
  }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// Write @p image as an 8-bit RGB PNG (alpha dropped: our images are opaque).
void write_png(const Image& image, std::ostream& out);
/// Write @p image to @p path atomically (temporary file + rename). Throws std::runtime_error.
void write_png(const Image& image, const std::filesystem::path& path);
/// Read a PNG (any bit depth/colour type libpng can convert to RGBA8). Throws std::runtime_error.
Image read_png(const std::filesystem::path& path);

}  // namespace vca::render
