// The OpenGL back end of vca_render, built as the MODULE library vca_render_gl and loaded with
// dlopen on the first frame (gl_device.hpp, gl_context.cpp): an OSMesa (software OpenGL,
// llvmpipe) context, no GPU, no display, no X server. Everything that calls OSMesa or gl* is
// in this file.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#define GL_GLEXT_PROTOTYPES  // before any GL header: osmesa.h includes gl.h, which includes glext.h
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "gl_device.hpp"

namespace vca::render::detail {

namespace {

// Draws are cut into batches of this many triangles with a glFlush() after each: llvmpipe then
// bins and rasterises one batch while the next is submitted and recycles its scene memory,
// instead of binning ~40 MB for a 200k-triangle frame (first touch of fresh memory is the main
// cost of a cold render on small VMs, docs/performance.md).
constexpr std::size_t kBatch = 8192;

class OsMesaCanvas final : public GlCanvas {
 public:
  OsMesaCanvas(int w, int h) : h_(h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // y down: pixel row j (top = 0) covers y in [j, j+1); GL's window row H-1-j.
    glOrtho(0, w, h, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glEnable(GL_BLEND);
    // Colour: source-over; alpha: stays 1 (opaque image).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(1, &texture_);
    glEnableClientState(GL_VERTEX_ARRAY);
  }
  ~OsMesaCanvas() override {
    glDisableClientState(GL_VERTEX_ARRAY);
    if (texture_) glDeleteTextures(1, &texture_);
  }
  OsMesaCanvas(const OsMesaCanvas&) = delete;
  OsMesaCanvas& operator=(const OsMesaCanvas&) = delete;

  void set_colormap(const std::array<Rgb8, 256>& lut) override {
    std::array<std::uint8_t, 256 * 3> data{};
    for (std::size_t i = 0; i < 256; ++i) {
      data[3 * i] = lut[i].r;
      data[3 * i + 1] = lut[i].g;
      data[3 * i + 2] = lut[i].b;
    }
    glBindTexture(GL_TEXTURE_1D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, data.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  }

  void clip(double x0, double y0, double x1, double y1) override {
    glEnable(GL_SCISSOR_TEST);
    const int ix0 = static_cast<int>(std::floor(x0)), ix1 = static_cast<int>(std::ceil(x1));
    const int iy0 = static_cast<int>(std::floor(y0)), iy1 = static_cast<int>(std::ceil(y1));
    glScissor(ix0, h_ - iy1, ix1 - ix0, iy1 - iy0);  // GL rows count from the bottom
  }

  void no_clip() override { glDisable(GL_SCISSOR_TEST); }

  void mirror(bool on, double axis) override {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (on) {
      glTranslated(2 * axis, 0, 0);
      glScaled(-1, 1, 1);
    }
  }

  // Texture coordinate of colour-map value t: texel centres at (i + 0.5)/256 hold entry i, which
  // belongs to t_i = i/255 (see colormap.hpp). The texture matrix applies s = (0.5 + 255 t)/256.
  void map_triangles(std::size_t n_tri, const std::function<void(std::size_t, std::size_t, float*)>& fill) override {
    if (n_tri == 0) return;
    // GL_REPLACE on an RGB texture keeps the primary colour's alpha: make it opaque white.
    glColor4ub(255, 255, 255, 255);
    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, texture_);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5 / 256.0, 0, 0);
    glScaled(255.0 / 256.0, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    batch_.resize(9 * std::min(kBatch, n_tri));
    for (std::size_t first = 0; first < n_tri; first += kBatch) {
      const std::size_t n = std::min(kBatch, n_tri - first);
      fill(first, n, batch_.data());
      glVertexPointer(2, GL_FLOAT, 3 * sizeof(float), batch_.data());
      glTexCoordPointer(1, GL_FLOAT, 3 * sizeof(float), batch_.data() + 2);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(3 * n));
      if (first + n < n_tri) glFlush();
    }
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_1D);
  }

  void triangles(const std::vector<float>& xy, Rgba c) override {
    if (xy.empty()) return;
    glColor4ub(c.r, c.g, c.b, c.a);
    draw_batched(GL_TRIANGLES, xy, 3);
  }

  void hatched_triangles(const std::vector<float>& xy, Rgba c, int period, int width) override {
    if (xy.empty()) return;
    // Bit (x, y) of the 32x32 window-aligned pattern is set on the diagonals (x + y) mod period
    // < width. Rows are 4 bytes, most significant bit first (GL's default unpacking).
    GLubyte pattern[128] = {};
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        if ((x + y) % period < width) pattern[y * 4 + x / 8] |= static_cast<GLubyte>(0x80 >> (x % 8));
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    triangles(xy, c);
    glDisable(GL_POLYGON_STIPPLE);
  }

  void lines(const std::vector<float>& xy, Rgba c, float width) override {
    if (xy.empty()) return;
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glLineWidth(width);
    glColor4ub(c.r, c.g, c.b, c.a);
    draw_batched(GL_LINES, xy, 2);
    glDisable(GL_LINE_SMOOTH);
  }

  void finish() override { glFinish(); }  // OSMesa copies the frame into the bound buffer

 private:
  // Flat x, y vertices of primitives of `verts` vertices each, drawn kBatch primitives at a time
  // with a flush between batches (as the textured triangles above).
  static void draw_batched(GLenum mode, const std::vector<float>& xy, std::size_t verts) {
    const std::size_t floats = 2 * verts, n_prim = xy.size() / floats;
    for (std::size_t first = 0; first < n_prim; first += kBatch) {
      const std::size_t n = std::min(kBatch, n_prim - first);
      glVertexPointer(2, GL_FLOAT, 0, xy.data() + floats * first);
      glDrawArrays(mode, 0, static_cast<GLsizei>(verts * n));
      if (first + n < n_prim) glFlush();
    }
  }
  int h_;
  unsigned texture_ = 0;
  std::vector<float> batch_;
};

class OsMesaDevice final : public GlDevice {
 public:
  OsMesaDevice() {
    // Compatibility profile: immediate client arrays, glLineWidth > 1 and polygon stipple.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context (libosmesa6)");
  }
  ~OsMesaDevice() override { OSMesaDestroyContext(ctx_); }
  OsMesaDevice(const OsMesaDevice&) = delete;
  OsMesaDevice& operator=(const OsMesaDevice&) = delete;

  std::unique_ptr<GlCanvas> begin(std::uint8_t* buffer, int w, int h) override {
    if (!OSMesaMakeCurrent(ctx_, buffer, GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(w) + "x" + std::to_string(h) + " buffer");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 = top, the image convention
    return std::make_unique<OsMesaCanvas>(w, h);
  }

 private:
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

}  // namespace vca::render::detail

extern "C" __attribute__((visibility("default"))) vca::render::detail::GlDevice* vca_render_gl_create_device() {
  return new vca::render::detail::OsMesaDevice();
}
