#pragma once
// Text for the images: TrueType glyphs rasterised by stb_truetype (Debian's compiled libstb),
// alpha-blended onto the image on the CPU after the OpenGL pass.
#include <string>
#include <string_view>
#include <vector>

#include <stb/stb_truetype.h>

#include <vca/render/image.hpp>

namespace vca::render::detail {

enum class Align { Left, Center, Right };

class Font {
 public:
  /// Loads a .ttf file; throws std::runtime_error naming the file if it is missing or invalid.
  explicit Font(const std::string& path);
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Ascent above and descent below the baseline for a font of pixel height @p px [px, > 0].
  double ascent(double px) const;
  double descent(double px) const;
  /// Advance width of UTF-8 @p text [px].
  double width(std::string_view text, double px) const;

  /// Draw UTF-8 @p text with its baseline at y; x is the left end, centre or right end.
  void draw(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
            Align align = Align::Left) const;
  /// Draw rotated 90 degrees counter-clockwise (reading upwards). (x, y) is the point on the
  /// baseline where the text starts (Left), is centred (Center) or ends (Right).
  void draw_up(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
               Align align = Align::Center) const;

 private:
  /// Glyphs rasterised into a horizontal alpha canvas; origin (ox, oy) is the pen start on
  /// the baseline inside the canvas.
  struct Canvas {
    int w = 0, h = 0;
    double ox = 0, oy = 0;
    std::vector<unsigned char> alpha;
  };
  Canvas rasterise(std::string_view text, double px, double frac_x) const;

  std::string path_;
  std::vector<unsigned char> data_;
  stbtt_fontinfo info_{};
};

/// Decode UTF-8 into code points (invalid bytes become U+FFFD).
std::vector<int> decode_utf8(std::string_view s);

}  // namespace vca::render::detail
