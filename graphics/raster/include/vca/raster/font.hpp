#pragma once
// Text: TrueType glyphs rasterised by stb_truetype (Debian's compiled libstb, kept private) at
// sub-pixel pen positions with kerning, alpha-blended onto an Image.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <vca/raster/image.hpp>

namespace vca::raster {

/// Debian's fonts-dejavu-core (scripts/install-deps).
inline constexpr const char* kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDejaVuSansBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

enum class Align { Left, Center, Right };

/// Font sizes are pixel heights px = ascent + descent (stbtt_ScaleForPixelHeight).
class Font {
 public:
  /// Loads a .ttf file; throws std::runtime_error naming the file if it is missing or invalid.
  explicit Font(const std::string& path);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Ascent above and descent below the baseline for a font of pixel height @p px [px, > 0].
  double ascent(double px) const;
  double descent(double px) const;
  /// Advance width of UTF-8 @p text including kerning [px].
  double width(std::string_view text, double px) const;

  /// Draw UTF-8 @p text with its baseline at y; x is the left end, centre or right end.
  void draw(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
            Align align = Align::Left) const;
  /// Draw rotated 90 degrees counter-clockwise (reading upwards). (x, y) is the point on the
  /// baseline where the text starts (Left), is centred (Center) or ends (Right).
  void draw_up(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
               Align align = Align::Center) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Decode UTF-8 into code points (invalid or truncated sequences become U+FFFD).
std::vector<int> decode_utf8(std::string_view s);

}  // namespace vca::raster
