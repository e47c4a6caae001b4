// PNG files through libpng: 8-bit RGB out, anything libpng reads in (converted to RGBA8).
#include <vca/render/image.hpp>

#include <csetjmp>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

#include <png.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include <vca/common/output_dir.hpp>

namespace vca::render {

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

namespace {

void on_png_error(png_structp png, png_const_charp message) {
  // libpng requires that this does not return; longjmp back into the caller's setjmp.
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message;
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

void write_to_ostream(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
}
void flush_ostream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

}  // namespace

// Compression level 3 with the default adaptive row filters: a 1920x1080 plot compresses to a
// few hundred KB in ~0.1 s; level 6 (zlib's default) is ~2x slower for ~10 % smaller files.
void write_png(const Image& image, std::ostream& out) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::invalid_argument("write_png: image size does not match its pixel buffer");
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (!png) throw std::runtime_error("write_png: libpng could not start");
  png_infop info = png_create_info_struct(png);
  std::vector<png_byte> row(static_cast<std::size_t>(image.width) * 3);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("write_png: " + (error.empty() ? std::string("libpng failed") : error));
  }
  png_set_write_fn(png, &out, write_to_ostream, flush_ostream);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = &image.rgba[static_cast<std::size_t>(y) * image.width * 4];
    for (int x = 0; x < image.width; ++x) {
      row[3 * x] = src[4 * x];
      row[3 * x + 1] = src[4 * x + 1];
      row[3 * x + 2] = src[4 * x + 2];
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (!out) throw std::runtime_error("write_png: the output stream failed");
}

void write_png(const Image& image, const std::filesystem::path& path) {
  write_file_atomic(path, [&](std::ostream& out) { write_png(image, out); });
}

Image read_png(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("read_png: cannot open " + path.string());
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image img;
  std::vector<png_bytep> rows;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw std::runtime_error("read_png: " + path.string() + ": " + (error.empty() ? "not a PNG" : error));
  }
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 0);
  rows.resize(img.height);
  for (int y = 0; y < img.height; ++y) rows[y] = &img.rgba[static_cast<std::size_t>(y) * img.width * 4];
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return img;
}

}  // namespace vca::render
