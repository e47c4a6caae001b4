#include <vca/raster/image.hpp>

#include <cstdlib>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace vca::raster {

namespace {
constexpr std::size_t kHuge = std::size_t{2} << 20;
constexpr std::size_t kHugeMin = std::size_t{4} << 20;
}  // namespace

template <class T>
T* PixelAllocator<T>::allocate(std::size_t n) {
  const std::size_t bytes = n * sizeof(T);
  if (bytes < kHugeMin) return static_cast<T*>(::operator new(bytes));
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, rounded);
  if (!p) throw std::bad_alloc();
#ifdef __linux__
  ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: ignored where THP is off
#endif
  return static_cast<T*>(p);
}

template <class T>
void PixelAllocator<T>::deallocate(T* p, std::size_t n) noexcept {
  if (n * sizeof(T) < kHugeMin) ::operator delete(p);
  else std::free(p);
}

template struct PixelAllocator<std::uint8_t>;

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = 255;
  }
}

}  // namespace vca::raster
