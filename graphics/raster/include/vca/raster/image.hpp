#pragma once
// An RGBA8 raster image (row 0 at the top) and source-over blending onto it. The renderer copies
// OSMesa's RGBA buffer into it directly; the CPU chart and text drawing write into it too.
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace vca::raster {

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
/// Images are opaque: alpha is 255 everywhere (PNG files are written as RGB).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> rgba;  ///< width * height * 4 bytes

  Image() = default;
  Image(int w, int h, Rgb8 fill = {255, 255, 255});
  Rgb8 at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2]};
  }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// Source-over of colour @p c with opacity @p a (0..255) onto pixel (x, y), rounded to nearest:
/// p' = (p (255 - a) + c a + 127) / 255. Pixels outside the image are left alone.
inline void blend(Image& img, int x, int y, Rgb8 c, std::uint8_t a) {
  if (!a || !img.contains(x, y)) return;
  std::uint8_t* p = img.pixel(x, y);
  const int w = a;
  p[0] = static_cast<std::uint8_t>((p[0] * (255 - w) + c.r * w + 127) / 255);
  p[1] = static_cast<std::uint8_t>((p[1] * (255 - w) + c.g * w + 127) / 255);
  p[2] = static_cast<std::uint8_t>((p[2] * (255 - w) + c.b * w + 127) / 255);
}

}  // namespace vca::raster
