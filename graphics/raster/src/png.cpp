// PNG through libpng: 8-bit RGB out, anything libpng reads in (converted to RGBA8).
#include <vca/raster/png.hpp>

#include <csetjmp>
#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <png.h>

#include <vca/common/output_dir.hpp>

namespace vca::raster {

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

struct MemoryReader {
  std::span<const std::uint8_t> bytes;
  std::size_t pos = 0;
};
void read_from_memory(png_structp png, png_bytep data, png_size_t n) {
  auto* in = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (n > in->bytes.size() - in->pos) png_error(png, "truncated PNG data");
  std::memcpy(data, in->bytes.data() + in->pos, n);
  in->pos += n;
}

// @p what prefixes the error messages ("decode_png", "read_png: FILE").
Image decode(std::span<const std::uint8_t> bytes, const std::string& what) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) throw std::runtime_error(what + ": not a PNG");
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  MemoryReader reader{bytes, 0};
  Image img;
  std::vector<png_bytep> rows;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(what + ": " + (error.empty() ? "libpng failed" : error));
  }
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 0);
  rows.resize(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) rows[static_cast<std::size_t>(y)] = img.pixel(0, y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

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
  common::write_file_atomic(path, [&](std::ostream& out) { write_png(image, out); });
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  std::ostringstream out(std::ios::binary);
  write_png(image, out);
  const std::string s = std::move(out).str();
  return {s.begin(), s.end()};
}

Image decode_png(std::span<const std::uint8_t> bytes) { return decode(bytes, "decode_png"); }

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("read_png: cannot open " + path.string());
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return decode(bytes, "read_png: " + path.string());
}

}  // namespace vca::raster
